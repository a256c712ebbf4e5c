// Fuzz target: scene text → parseScene. The loader may only throw SceneError; any other exception,
// a crash, a sanitizer report or a hang is a finding. The text is named as if it lay in refscenes/,
// so relative "file" keys reach the real data files of refscenes/data (CSV, PNG).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "spectral/scene/scene_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = std::string(SPECTRAL_SOURCE_DIR) + "/refscenes/fuzz_input.json";
  try {
    const spectral::Scene scene = spectral::parseScene(std::string_view(reinterpret_cast<const char*>(data), size), path);
    (void)scene;
  } catch (const spectral::SceneError&) {
  }
  return 0;
}
