// Fuzz target: the image metrics on arbitrary image pairs. The input is decoded as
//   byte 0: width of A − 1 (mod 24), byte 1: height of A − 1, byte 2/3: the same for B,
//   byte 4: the exposure in quarter stops (signed), byte 5: bit 0 set = B has A's size,
//   then floats (4 bytes each, any bit pattern: NaN, ∞, denormals) filling A then B; missing
//   bytes are zeros.
// compareImages may only throw std::invalid_argument (sizes differ); what it returns is judged
// against an agreement and written as JSON, as the compare tool does.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "compare/lib/image_metrics.h"

namespace {

using spectral::compare::RgbImage;

struct Reader {
  const uint8_t* data;
  size_t size, pos = 0;
  uint8_t byte() { return pos < size ? data[pos++] : 0; }
  float value() {
    uint8_t b[4] = {byte(), byte(), byte(), byte()};
    float f;
    std::memcpy(&f, b, 4);
    return f;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader in{data, size};
  const int wa = in.byte() % 24 + 1, ha = in.byte() % 24 + 1;
  int wb = in.byte() % 24 + 1, hb = in.byte() % 24 + 1;
  const double exposure = static_cast<int8_t>(in.byte()) / 4.0;
  if (in.byte() & 1) wb = wa, hb = ha;
  RgbImage a(wa, ha), b(wb, hb);
  for (float& v : a.rgb) v = in.value();
  for (float& v : b.rgb) v = in.value();
  spectral::compare::CompareOptions o;
  o.exposure = exposure;
  try {
    const auto c = spectral::compare::compareImages(a, b, o);
    spectral::compare::Agreement agree;
    agree.maxMeanDeltaE = 1.0;
    agree.minSsim = 0.9;
    agree.minPsnr = 30.0;
    const auto verdict = spectral::compare::judge(c, agree);
    volatile size_t sink = spectral::compare::comparisonJson(c, agree, verdict).size();
    (void)sink;
  } catch (const std::invalid_argument&) {
    if (wa == wb && ha == hb) throw;  // equal sizes must compare
  }
  return 0;
}
