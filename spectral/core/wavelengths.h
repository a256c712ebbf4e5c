// The sampled wavelengths that travel with every radiance value.
#pragma once
#include <array>
#include <cmath>

namespace spectral {

// The visible range the whole toolkit integrates over.
inline constexpr float kLambdaMin = 360.0f;
inline constexpr float kLambdaMax = 830.0f;
inline constexpr float kLambdaRange = kLambdaMax - kLambdaMin;

// The wavelength counts the renderer is compiled for: kSupportedWavelengthCounts, wavelength_counts.h.

// Importance density over the visible range: p(λ) ∝ 1/cosh²(B·(λ − 538 nm)), the form proposed by
// Radziszewski, Boryczko and Alda (2009) for sampling where the CIE observer is sensitive, here
// normalised over exactly [kLambdaMin, kLambdaMax].
namespace visible_pdf {
inline constexpr double kB = 0.0072;
inline constexpr double kCenter = 538.0;
inline double tanhLo() { return std::tanh(kB * (kLambdaMin - kCenter)); }
inline double tanhHi() { return std::tanh(kB * (kLambdaMax - kCenter)); }
inline float pdf(float lambda) {
  if (lambda < kLambdaMin || lambda > kLambdaMax) return 0.0f;
  const double a = kB / (tanhHi() - tanhLo());
  const double c = std::cosh(kB * (lambda - kCenter));
  return static_cast<float>(a / (c * c));
}
inline float sample(float u) {
  const double lo = tanhLo(), hi = tanhHi();
  const double t = lo + (hi - lo) * static_cast<double>(u);
  const double l = kCenter + std::atanh(t) / kB;
  return static_cast<float>(std::fmin(std::fmax(l, kLambdaMin), kLambdaMax));
}
}  // namespace visible_pdf

enum class WavelengthSampling {
  Uniform,   // hero wavelength, uniform density
  Visible,   // hero wavelength, importance-sampled by visible_pdf
  Even,      // deterministic, evenly spaced (reference renders)
};

template <int N>
struct SampledWavelengths {
  std::array<float, N> lambda{};
  std::array<float, N> pdf{};

  static constexpr int size() { return N; }

  // Hero-wavelength stratification: one draw u in [0,1); wavelength i sits at u + i/N (mod 1)
  // in the sampling domain, so the N values are evenly rotated through the range.
  static SampledWavelengths sampleUniform(float u) {
    SampledWavelengths w;
    for (int i = 0; i < N; ++i) {
      float ui = u + static_cast<float>(i) / N;
      if (ui >= 1.0f) ui -= 1.0f;
      w.lambda[i] = kLambdaMin + ui * kLambdaRange;
      w.pdf[i] = 1.0f / kLambdaRange;
    }
    return w;
  }
  static SampledWavelengths sampleVisible(float u) {
    SampledWavelengths w;
    for (int i = 0; i < N; ++i) {
      float ui = u + static_cast<float>(i) / N;
      if (ui >= 1.0f) ui -= 1.0f;
      w.lambda[i] = visible_pdf::sample(ui);
      w.pdf[i] = visible_pdf::pdf(w.lambda[i]);
    }
    return w;
  }
  // Deterministic evenly spaced set: with offset = (s + 0.5)/S over S samples per pixel, all N·S
  // wavelengths of a pixel form one regular midpoint grid over the visible range.
  static SampledWavelengths even(float offset) { return sampleUniform(offset / N); }

  static SampledWavelengths make(WavelengthSampling mode, float u) {
    switch (mode) {
      case WavelengthSampling::Visible: return sampleVisible(u);
      case WavelengthSampling::Even: return even(u);
      case WavelengthSampling::Uniform: break;
    }
    return sampleUniform(u);
  }

  // Keeps only the hero wavelength (for paths that split by wavelength, e.g. dispersion); its
  // pdf is divided by N so the film's 1/N average stays unbiased.
  void terminateSecondary() {
    if (secondaryTerminated()) return;
    for (int i = 1; i < N; ++i) pdf[i] = 0.0f;
    pdf[0] /= N;
  }
  bool secondaryTerminated() const {
    for (int i = 1; i < N; ++i)
      if (pdf[i] != 0.0f) return false;
    return true;
  }
};

}  // namespace spectral
