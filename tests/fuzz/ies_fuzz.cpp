// Fuzz target: IES LM-63 text → parseIes, then the unfolded table. Only std::runtime_error may
// come out. (parseIes takes the text itself, so no file is written.)
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "spectral/io/ies_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const spectral::IesFile ies =
        spectral::parseIes(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.ies");
    const spectral::GoniometricTable table = ies.table();
    (void)table;
  } catch (const std::runtime_error&) {
  }
  return 0;
}
