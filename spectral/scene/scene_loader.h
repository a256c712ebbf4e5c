// The JSON scene file (documented in FORMAT.md beside this header) → the in-memory Scene.
#pragma once
#include <string>
#include <string_view>

#include "scene.h"
#include "scene_error.h"

namespace spectral {

// Limits that keep a typo from allocating the machine away.
inline constexpr int kMaxImageSide = 32768;
inline constexpr long long kMaxImagePixels = 1LL << 28;
inline constexpr int kMaxSpp = 1 << 20;
inline constexpr int kMaxRenderDepth = 256;
// Arrays and objects nested deeper than this are an error (the deepest part of a scene needs 7).
inline constexpr size_t kMaxJsonDepth = 64;
// Camera position and look_at: rays from farther away are outside what Embree intersects.
inline constexpr float kMaxCameraCoordinate = 1e18f;
// Render threads a command line may ask for (TBB arenas far beyond the core count fail).
inline constexpr int kMaxThreads = 1024;

// Reads, parses and validates a scene file (a regular file of at most kMaxInputFileBytes,
// spectral/core/input_file.h). Every problem throws SceneError (file, line, column,
// JSON path, what was expected); relative paths inside ("file" keys) start at the file's folder.
Scene loadScene(const std::string& path);

// The same for text already in memory; `path` names it in messages and anchors relative paths.
Scene parseScene(std::string_view text, const std::string& path);

}  // namespace spectral
