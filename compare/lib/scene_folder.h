// The scene files of a folder, as `compare suite` and `compare bench DIR` take them.
#pragma once
#include <filesystem>
#include <vector>

namespace spectral::compare {

// The regular *.json files directly in `dir`, sorted by name. Throws std::runtime_error when
// `dir` is not a folder or holds none.
std::vector<std::filesystem::path> sceneFilesIn(const std::filesystem::path& dir);

}  // namespace spectral::compare
