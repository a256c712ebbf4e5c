// Fuzz target: a CSV spectrum file → readSpectrumCsv (value column 1 and 2, and by header name),
// then the spectrum evaluated across and beyond the visible range. Only std::invalid_argument may
// come out.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_input_file.h"
#include "spectral/color/spectrum_csv.h"

namespace {

void use(const spectral::Spectrum& s) {
  volatile float sink = s.maxValue();
  for (float l = 300.0f; l <= 900.0f; l += 7.5f) sink = sink + s(l);
  (void)sink;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static spectral::fuzz::InputFile file(".csv");
  const std::string& path = file.write(data, size);
  for (int column : {1, 2}) {
    try {
      use(spectral::readSpectrumCsv(path, column, column == 2));
    } catch (const std::invalid_argument&) {
    }
  }
  try {
    use(spectral::readSpectrumCsvColumn(path, "value"));
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
