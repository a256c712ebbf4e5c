// Image files read as linear RGB for textures (through OpenImageIO, in the image module: image_plugin.h).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace spectral {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // 3 per pixel, row 0 = the image's top row, linear values
  bool wasEncoded = false;  // the file held sRGB-encoded values, decoded here
  const float* pixel(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

// Reads the first subimage of any format OpenImageIO reads. Values are made linear: files
// OpenImageIO reports as sRGB, and 8- or 16-bit integer files that declare no colour space,
// are decoded with the sRGB transfer function (IEC 61966-2-1); float files (EXR, HDR) are taken
// as linear. Grey images are replicated to three channels, a fourth (alpha) channel is dropped.
// The file must be a regular file of at most kMaxTextureFileBytes. Throws std::runtime_error
// naming the file.
inline constexpr std::uintmax_t kMaxTextureFileBytes = std::uintmax_t{1} << 30;  // 1 GiB
RgbImage readRgbImage(const std::string& path);

// The IEC 61966-2-1 sRGB decoding function (encoded value in [0, 1] → linear).
float srgbToLinear(float v);

}  // namespace spectral
