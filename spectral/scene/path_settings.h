// render.path: the settings of the path tracer ("algorithm": "path"; spectral/render/
// path_integrator.h, FORMAT.md "render.path"). Parsed by path_settings_keys.cpp.
#pragma once

namespace spectral {

enum class PathPreset { Default, Reference };

struct PathSettings {
  PathPreset preset = PathPreset::Default;
  // Russian roulette from this bounce on (0: from the first): a path that has made this many
  // bounces continues with probability q = min(1, max_λ β(λ)) and its weight is divided by q
  // (unbiased). Default 3; the reference preset 5.
  int rouletteDepth = 3;
};

// What "preset": "reference" sets where the render block does not give the key itself: a
// converged render of the Cornell box class of scenes (FORMAT.md says why each value).
inline constexpr int kPathReferenceSpp = 4096;
inline constexpr int kPathReferenceMaxDepth = 64;
inline constexpr int kPathReferenceWavelengths = 16;
inline constexpr int kPathReferenceRouletteDepth = 5;

}  // namespace spectral
