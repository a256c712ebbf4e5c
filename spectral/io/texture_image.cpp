#include "../core/text.h"
#include "texture_image.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "../core/input_file.h"
#include "image_plugin.h"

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
  // The spec first, so that an absurd size is refused before its pixels are allocated.
  const ImagePlugin& oiio = imagePlugin();
  ModuleImage spec;
  std::string error;
  oiio.read(path.c_str(), false, &spec, &error);
  if (!error.empty()) throw std::runtime_error(fmt::format("{}: cannot read the image: {}", path, error));
  if (spec.width < 1 || spec.height < 1 || spec.channels < 1 || spec.depth > 1)
    throw std::runtime_error(fmt::format("{}: expected a 2-D image with at least one channel ({} × {}, {} channels)", path,
                                         spec.width, spec.height, spec.channels));
  if (static_cast<long long>(spec.width) * spec.height > (1LL << 28))
    throw std::runtime_error(fmt::format("{}: {} × {} pixels is more than a texture may have (2^28)", path, spec.width,
                                         spec.height));
  ModuleImage file;
  oiio.read(path.c_str(), true, &file, &error);
  if (!error.empty()) throw std::runtime_error(fmt::format("{}: cannot read the image: {}", path, error));
  if (file.width != spec.width || file.height != spec.height || file.channels != spec.channels)
    throw std::runtime_error(fmt::format("{}: the image changed while it was read", path));
  const int nc = file.channels;
  const std::vector<float>& data = file.data;
  const std::string cs = lower(file.colorSpace);
  const bool isFloat = file.isFloat;
  const bool linearTag = cs == "linear" || cs.find("lin") == 0 || cs == "scene_linear";
  const bool srgbTag = cs == "srgb" || cs == "srgb_rec709_scene" || cs.find("srgb") != std::string::npos;
  const bool decode = srgbTag || (!isFloat && !linearTag);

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
