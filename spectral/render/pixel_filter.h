// Pixel reconstruction filters: each sample at film position (x, y) adds to every pixel whose
// centre (i + ½, j + ½) lies within the filter's radius, with weight f(i + ½ − x, j + ½ − y);
// a pixel's value is Σ f·L / Σ f (film.h). The filters are separable, f(dx, dy) = g(dx)·g(dy), and
// normalised, ∫∫ f = 1 over their support |dx|, |dy| < r:
//   box       g(x) = 1/(2r)
//   Gaussian  g(x) = (e^(−x²/(2σ²)) − e^(−r²/(2σ²)))/Z, the tail subtracted so that g(±r) = 0,
//             Z = σ·√(2π)·erf(r/(σ√2)) − 2r·e^(−r²/(2σ²))
//   Mitchell  g(x) = k(2x/r)·2/r with Mitchell and Netravali's cubic (SIGGRAPH 1988)
//             6k(t) = (12 − 9B − 6C)|t|³ + (−18 + 12B + 6C)|t|² + (6 − 2B)            for |t| < 1,
//                     (−B − 6C)|t|³ + (6B + 30C)|t|² + (−12B − 48C)|t| + (8B + 24C)   for 1 ≤ |t| < 2,
//             whose integral over [−2, 2] is 1 for every B, C; B = C = 1/3 is their recommendation.
// Defaults (global_settings.h): box r = ½ (the pixel itself), Gaussian r = 1.5, σ = ½, Mitchell
// r = 2.
#pragma once
#include "../scene/global_settings.h"

namespace spectral {

class PixelFilter {
 public:
  // Throws std::invalid_argument for a non-positive radius or σ.
  explicit PixelFilter(const PixelFilterSpec& spec);

  float radius() const { return spec_.radius; }
  const PixelFilterSpec& spec() const { return spec_; }
  // g(x), 0 for |x| ≥ r.
  float eval1D(float x) const;
  float eval(float dx, float dy) const { return eval1D(dx) * eval1D(dy); }
  // Whether every sample falls to its own pixel alone (a box of radius ≤ ½).
  bool singlePixel() const { return spec_.type == PixelFilterType::Box && spec_.radius <= 0.5f; }

 private:
  PixelFilterSpec spec_;
  float gaussNorm_ = 1.0f, gaussTail_ = 0.0f;
};

}  // namespace spectral
