#include "display_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "atomic_write.h"
#include "film.h"
#include "image_plugin.h"

namespace spectral {

namespace {
// A 32-bit integer hash (the "lowbias32" finaliser published by C. Wellons, 2018) to a uniform
// float in [0, 1).
float hashToUnit(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return static_cast<float>(x >> 8) * (1.0f / 16777216.0f);
}
}  // namespace

std::vector<std::uint8_t> quantize8(const ImageBuffer& img, bool dither) {
  if (img.channels != 3) throw std::invalid_argument(fmt::format("quantize8: expected 3 channels, got {}", img.channels));
  std::vector<std::uint8_t> out(img.data.size());
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const size_t i = img.index(x, y, c);
        float v = img.data[i];
        if (!std::isfinite(v)) v = v > 0.0f ? 1.0f : 0.0f;  // +inf is white, NaN and −inf black
        v = std::clamp(v, 0.0f, 1.0f) * 255.0f;
        if (dither) {
          const std::uint32_t seed = static_cast<std::uint32_t>(i) * 2u;
          v += hashToUnit(seed) + hashToUnit(seed + 1u) - 1.0f;  // triangular on (−1, 1)
        }
        out[i] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
  return out;
}

void writeImage8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb8,
                 int jpegQuality, AtomicWriteSet* set) {
  if (width <= 0 || height <= 0 || rgb8.size() != static_cast<size_t>(width) * height * 3)
    throw std::invalid_argument(fmt::format("cannot write '{}': expected a non-empty {}x{} RGB image", path, width, height));
  const ImagePlugin& oiio = imagePlugin();
  writeAtomically(path, [&](const std::string& tmp) {
    std::string error;
    oiio.write8(tmp.c_str(), width, height, rgb8.data(), jpegQuality, &error);
    if (!error.empty()) throw std::runtime_error(error);
  }, set);
}

void writeDisplayImage(const std::string& path, const ImageBuffer& xyz, const ColorPipeline& pipeline,
                       AtomicWriteSet* set) {
  ImageBuffer disp = xyz;
  pipeline.toDisplay(disp);
  writeImage8(path, disp.width, disp.height, quantize8(disp, pipeline.options().dither), pipeline.options().jpegQuality,
              set);
}

void writeDisplayImage(const std::string& path, const Film& film, const ColorPipeline& pipeline) {
  writeDisplayImage(path, film.xyzImage(), pipeline);
}

}  // namespace spectral
