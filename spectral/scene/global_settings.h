// The render settings of the global models and of antialiasing (FORMAT.md, "render"): which
// algorithm renders the scene, the adaptive termination threshold, and the pixel reconstruction
// filter. Parsed by render_algorithm_keys.cpp.
// "path": the spectral Monte-Carlo path tracer of physical light transport (spectral/render/
// path_integrator.h; FORMAT.md, "Physical units").
#pragma once

namespace spectral {

// The algorithm that renders the scene: the ray-traced path (spectral/models/README.md, "Local
// models" and "Global models": local, Whitted, Hall) or the scan-line path (spectral/raster:
// flat, Gouraud, Phong and fast Phong shading). The order is the scene file's list (render_algorithm_keys.cpp).
enum class GlobalAlgorithm { Local, Whitted, Hall, Flat, Gouraud, Phong, FastPhong, Path, Radiosity };

inline const char* globalAlgorithmName(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::Local: return "local";
    case GlobalAlgorithm::Whitted: return "whitted";
    case GlobalAlgorithm::Hall: return "hall";
    case GlobalAlgorithm::Flat: return "flat";
    case GlobalAlgorithm::Gouraud: return "gouraud";
    case GlobalAlgorithm::Phong: return "phong";
    case GlobalAlgorithm::FastPhong: return "fast-phong";
    case GlobalAlgorithm::Path: return "path";
    case GlobalAlgorithm::Radiosity: return "radiosity";
  }
  return "?";
}

// Whether the scan-line rasteriser renders it (spectral/raster/render_frame.h), not the ray tracer.
inline bool isRasterAlgorithm(GlobalAlgorithm a) {
  return a == GlobalAlgorithm::Flat || a == GlobalAlgorithm::Gouraud || a == GlobalAlgorithm::Phong ||
         a == GlobalAlgorithm::FastPhong;
}
// Whether it follows the ray tree beyond the first hit (Whitted, Hall).
inline bool isGlobalAlgorithm(GlobalAlgorithm a) { return a == GlobalAlgorithm::Whitted || a == GlobalAlgorithm::Hall; }

// How the global models follow the wavelengths where a refraction disperses them
// (recursive_tracer.h): keep the hero wavelength and end the others, or trace every wavelength
// on its own path.
enum class DispersionMode { Hero, Split };

// Pixel reconstruction filters (spectral/render/pixel_filter.h has the formulas).
enum class PixelFilterType { Box, Gaussian, Mitchell };

struct PixelFilterSpec {
  PixelFilterType type = PixelFilterType::Box;
  float radius = 0.5f;  // support half-width in pixels (box 0.5: the pixel itself)
  float sigma = 0.5f;   // Gaussian standard deviation, pixels
  float b = 1.0f / 3.0f, c = 1.0f / 3.0f;  // Mitchell–Netravali B, C

  static PixelFilterSpec box(float r = 0.5f) { return {PixelFilterType::Box, r, 0.5f, 1.0f / 3.0f, 1.0f / 3.0f}; }
  static PixelFilterSpec gaussian(float r = 1.5f, float s = 0.5f) { return {PixelFilterType::Gaussian, r, s, 1.0f / 3.0f, 1.0f / 3.0f}; }
  static PixelFilterSpec mitchell(float r = 2.0f, float B = 1.0f / 3.0f, float C = 1.0f / 3.0f) {
    return {PixelFilterType::Mitchell, r, 0.5f, B, C};
  }
};

// Default of render.threshold: a branch of the ray tree whose weight is below this is not
// traced (spectral/render/recursive_tracer.h states the weight and what the bound means).
inline constexpr float kDefaultPathThreshold = 1e-3f;

}  // namespace spectral
