#include "scene_folder.h"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace spectral::compare {

std::vector<std::filesystem::path> sceneFilesIn(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error(fmt::format("'{}' is not a folder of scene files", dir.string()));
  std::vector<std::filesystem::path> scenes;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  if (scenes.empty()) throw std::runtime_error(fmt::format("no *.json scene files in '{}'", dir.string()));
  return scenes;
}

}  // namespace spectral::compare
