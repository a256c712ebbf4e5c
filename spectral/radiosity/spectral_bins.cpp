#include "spectral_bins.h"

#include <algorithm>

namespace spectral::radiosity {

float binEdge(int b) {
  if (b <= 2) return 360.0f + 20.0f * static_cast<float>(b);
  if (b <= 27) return 400.0f + 12.0f * static_cast<float>(b - 2);
  return 700.0f + 26.0f * static_cast<float>(b - 27);
}

int binOf(float lambda) {
  for (int b = 0; b < kBins - 1; ++b)
    if (lambda < binEdge(b + 1)) return b;
  return kBins - 1;
}

BinSpectrum binMeans(const Spectrum& s) {
  BinSpectrum out{};
  for (int b = 0; b < kBins; ++b) {
    const float lo = binEdge(b), hi = binEdge(b + 1);
    const int steps = static_cast<int>(hi - lo);  // 1 nm steps
    double sum = 0.5 * (s(lo) + s(hi));
    for (int k = 1; k < steps; ++k) sum += s(lo + static_cast<float>(k));
    out[static_cast<size_t>(b)] = static_cast<float>(sum / steps);
  }
  return out;
}

double binIntegral(const BinSpectrum& v) {
  double sum = 0.0;
  for (int b = 0; b < kBins; ++b) sum += static_cast<double>(v[static_cast<size_t>(b)]) * binWidth(b);
  return sum;
}

}  // namespace spectral::radiosity
