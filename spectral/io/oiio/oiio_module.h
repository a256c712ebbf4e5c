// The OpenImageIO module (libspectral_oiio.so): the two things the renderer asks of OpenImageIO —
// writing an 8-bit display image and reading a texture — in a library of its own, loaded with
// dlopen the first time a run needs one (image_plugin.h). OpenImageIO pulls in some 240 shared
// libraries; a render that writes no PNG and reads no texture does not load them (issue "run time
// against error", start-up). This header is the module's whole interface, C linkage over types
// both sides compile from this header.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace spectral {

struct ModuleImage {
  int width = 0, height = 0, channels = 0, depth = 1;
  std::vector<float> data;  // width × height × channels, row 0 the top row (filled by read only)
  std::string colorSpace;   // OpenImageIO's "oiio:ColorSpace", as the file declares it
  bool isFloat = false;     // float, half or double samples in the file
};

}  // namespace spectral

extern "C" {
// Each returns an empty string on success, else the error (the caller names the file).
// Writes width × height 8-bit RGB; the format comes from the extension of `path`.
typedef void (*SpectralOiioWrite8)(const char* path, int width, int height, const std::uint8_t* rgb, int jpegQuality,
                                   std::string* error);
// Reads the spec (and, when `pixels`, every channel of the first subimage as float).
typedef void (*SpectralOiioRead)(const char* path, bool pixels, spectral::ModuleImage* image, std::string* error);
}

#define SPECTRAL_OIIO_WRITE8 "spectral_oiio_write8"
#define SPECTRAL_OIIO_READ "spectral_oiio_read"
