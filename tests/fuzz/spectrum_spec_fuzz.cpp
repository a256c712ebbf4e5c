// Fuzz target: the one-string forms of `spectral color` and `spectral ior` → parseSpectrumSpec
// (each rgb kind) and parseIorSpec / suggestIorName, then the results evaluated across the visible
// range. Only std::invalid_argument may come out. The string is taken as it is, so a fuzz input
// can also name a file (a CSV path form); relative paths are taken from the working directory.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "spectral/color/ior_catalog.h"
#include "spectral/color/spectrum_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view spec(reinterpret_cast<const char*>(data), size);
  volatile double sink = 0.0;
  for (auto kind : {spectral::RgbSpectrumKind::Reflectance, spectral::RgbSpectrumKind::Unbounded,
                    spectral::RgbSpectrumKind::Illuminant}) {
    try {
      const spectral::Spectrum s = spectral::parseSpectrumSpec(spec, kind);
      for (float l = 360.0f; l <= 830.0f; l += 10.0f) sink = sink + s(l);
      sink = sink + s.describe().size();
    } catch (const std::invalid_argument&) {
    }
  }
  try {
    const spectral::Ior ior = spectral::parseIorSpec(spec);
    for (double l = 360.0; l <= 830.0; l += 10.0) sink = sink + ior.n(l) + ior.k(l);
    sink = sink + ior.describe().size();
  } catch (const std::invalid_argument&) {
  }
  sink = sink + spectral::suggestIorName(spec).size();
  (void)sink;
  return 0;
}
