// libspectral_oiio.so: OpenImageIO behind the interface of oiio_module.h.
#include "oiio_module.h"

#include <OpenImageIO/imageio.h>

extern "C" {

__attribute__((visibility("default"))) void spectral_oiio_write8(const char* path, int width, int height,
                                                                  const std::uint8_t* rgb, int jpegQuality,
                                                                  std::string* error) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    *error = "no image writer for this extension (" + OIIO::geterror() + ")";
    return;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("Compression", "jpeg:" + std::to_string(jpegQuality));
  spec.attribute("CompressionQuality", jpegQuality);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgb) || !out->close()) *error = out->geterror();
}

__attribute__((visibility("default"))) void spectral_oiio_read(const char* path, bool pixels, spectral::ModuleImage* image,
                                                                std::string* error) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = OIIO::geterror();
    return;
  }
  const OIIO::ImageSpec& spec = in->spec();
  image->width = spec.width;
  image->height = spec.height;
  image->channels = spec.nchannels;
  image->depth = spec.depth;
  image->colorSpace = spec.get_string_attribute("oiio:ColorSpace");
  image->isFloat = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF ||
                   spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  if (pixels) {
    image->data.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image->data.data())) *error = in->geterror();
  }
  in->close();
}

}  // extern "C"
