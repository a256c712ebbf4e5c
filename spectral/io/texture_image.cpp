#include "../core/text.h"
#include "texture_image.h"

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "../core/input_file.h"

namespace spectral {

float srgbToLinear(float v) {
  // IEC 61966-2-1:1999, the inverse of the encoding: linear below 0.04045, else a 2.4 power.
  if (v <= 0.04045f) return v / 12.92f;
  return std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {
}  // namespace

RgbImage readRgbImage(const std::string& path) {
  try {
    checkInputFile(path, kMaxTextureFileBytes);
  } catch (const InputFileError& e) {
    throw std::runtime_error(fmt::format("{}: cannot read the image: {}", path, e.what()));
  }
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot read the image: {}", path, OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.depth > 1)
    throw std::runtime_error(fmt::format("{}: expected a 2-D image with at least one channel ({} × {}, {} channels)", path,
                                         spec.width, spec.height, spec.nchannels));
  if (static_cast<long long>(spec.width) * spec.height > (1LL << 28))
    throw std::runtime_error(fmt::format("{}: {} × {} pixels is more than a texture may have (2^28)", path, spec.width,
                                         spec.height));
  const int nc = spec.nchannels;
  std::vector<float> data(static_cast<size_t>(spec.width) * spec.height * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, data.data()))
    throw std::runtime_error(fmt::format("{}: cannot read the image: {}", path, in->geterror()));
  const std::string cs = lower(spec.get_string_attribute("oiio:ColorSpace"));
  const bool isFloat = spec.format.basetype == OIIO::TypeDesc::FLOAT || spec.format.basetype == OIIO::TypeDesc::HALF ||
                       spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  const bool linearTag = cs == "linear" || cs.find("lin") == 0 || cs == "scene_linear";
  const bool srgbTag = cs == "srgb" || cs == "srgb_rec709_scene" || cs.find("srgb") != std::string::npos;
  const bool decode = srgbTag || (!isFloat && !linearTag);
  in->close();

  RgbImage img;
  img.width = spec.width;
  img.height = spec.height;
  img.wasEncoded = decode;
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  for (size_t p = 0; p < static_cast<size_t>(img.width) * img.height; ++p) {
    const float* s = &data[p * nc];
    for (int c = 0; c < 3; ++c) {
      const float v = nc >= 3 ? s[c] : s[0];  // grey (and grey + alpha): replicate
      img.rgb[p * 3 + c] = decode ? srgbToLinear(std::clamp(v, 0.0f, 1.0f)) : v;
    }
  }
  return img;
}

}  // namespace spectral
