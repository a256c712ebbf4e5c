// Where the samples of a pixel lie and which wavelengths they carry, shared by the ray tracer
// (renderer.cpp) and the scan-line path (spectral/raster), so that both sample the same
// sub-pixel grid and the same even wavelength grid.
#pragma once
#include <algorithm>
#include <cstdint>
#include <numeric>

#include "../core/wavelengths.h"

namespace spectral {

// The pixel's strata: spp = nx·ny, nx the largest divisor of spp not above √spp.
struct PixelStrata {
  int nx = 1, ny = 1;
  std::uint64_t step = 1;  // sample s takes stratum (s·step + rotation) mod spp
  explicit PixelStrata(int spp) {
    for (int d = 1; static_cast<long long>(d) * d <= spp; ++d)
      if (spp % d == 0) nx = d;
    ny = spp / nx;
    // A step coprime with spp near spp/φ, so that consecutive samples (whose hero wavelengths are
    // neighbours in the wavelength strata) land in strata far apart.
    for (std::uint64_t c = static_cast<std::uint64_t>(0.618034 * spp); c > 1; --c)
      if (std::gcd(c, static_cast<std::uint64_t>(spp)) == 1) {
        step = c;
        break;
      }
  }
};

// The even grid: sample s of S carries the N wavelengths at (s + ½)/(S·N) + i/N of the range
// (all N·S of a pixel form one midpoint grid). Which of them is the hero (index 0), the one the
// global models follow alone behind a dispersive interface, is a rotation of the lanes that
// leaves the set unchanged: the hero of sample s lies in block k(s) of the N blocks [k/N, (k+1)/N).
// The samples s ≡ c (mod N) sit in the block k with c_k = c, at offsets (c + ½)/(S·N) + m/S in it:
// evenly spaced, shifted from the block's midpoints by δ_k = (c_k + ½ − N/2)/(S·N). The order
// c = (N/2 − 1, N/2, N/2 − 2, N/2 + 1, ...) gives neighbouring blocks opposite shifts, which
// cancel to first order (the shifted rules' errors are δ_k·Σ f'), so the heroes of a pixel form a
// quadrature of the range nearly as good as a midpoint rule of S points. k(s) inverts c.
inline int evenHeroBlock(int s, int n) {
  if (n < 2) return 0;
  const int c = s % n, half = n / 2;
  return c < half ? 2 * (half - 1 - c) : 2 * (c - half) + 1;
}

// Hero sampling (Visible, Uniform): sample s of S carries the N rotated draws u_s + i/N mod 1
// (wavelengths.h), from
//   u_s = (c_s + ξ_s)/(S·N) + ρ mod 1,   c_s = N·s + ⌊s·g/S⌋,   g = gcd(N, S),
// ξ_s the sample's own uniform draw and ρ one uniform shift for all of a pixel's samples. The
// lanes of sample s lie in the cells c_s + i·S (mod S·N) of width 1/(S·N), shifted by ρ; and
// the c_s are distinct mod S (s = q·S/g + t: N·s ≡ N·t (mod S) runs over the multiples of g as
// t runs over 0 … S/g − 1, and ⌊s·g/S⌋ = q adds 0 … g − 1), so the N·S wavelengths of a pixel
// take the N·S cells once each: one jittered stratification of the whole range, where
// u_s = (s + ξ_s)/S alone left N lanes in each cell of width 1/S. The heroes keep one per
// stratum of width 1/S (⌊c_s/N⌋ = s), and ρ (a Cranley–Patterson rotation) makes each hero
// uniform on [0, 1) by itself, as a path that follows the hero alone (dispersion) needs. One
// sample (S = 1) takes u = ξ, uniform already.
inline float heroDraw(int s, int spp, int n, float xi, float shift) {
  if (spp <= 1) return xi;
  const auto S = static_cast<std::uint64_t>(spp), N = static_cast<std::uint64_t>(n > 0 ? n : 1);
  const std::uint64_t g = std::gcd(S, N), si = static_cast<std::uint64_t>(s);
  const std::uint64_t cell = N * si + si * g / S;
  double u = (static_cast<double>(cell) + static_cast<double>(xi)) / static_cast<double>(S * N) + static_cast<double>(shift);
  if (u >= 1.0) u -= 1.0;
  return std::min(static_cast<float>(u), 0x1.fffffep-1f);  // < 1 after rounding to float
}

// The wavelengths of a pixel's S samples, for the ray tracer and the scan-line passes alike:
// sample s draws u in [0, 1) (draw), and its N wavelengths follow from u (wavelengths).
template <int N>
class SampleWavelengths {
 public:
  SampleWavelengths(WavelengthSampling mode, int spp) : mode_(mode), spp_(spp), invSpp_(1.0f / static_cast<float>(spp)) {}
  // Whether the draws are random (Visible, Uniform: xi and the shift are used) or Even.
  bool hero() const { return mode_ != WavelengthSampling::Even; }
  // Even: the midpoint of stratum s, (s + ½)/S (xi and shift unused); hero sampling: heroDraw.
  float draw(int s, float xi, float shift) const {
    if (!hero()) return std::min((static_cast<float>(s) + 0.5f) * invSpp_, 0x1.fffffep-1f);
    return heroDraw(s, spp_, N, xi, shift);
  }
  // Even: the hero in block evenHeroBlock(s, N) of the even grid; otherwise the rotated draws of
  // the sampling density (wavelengths.h).
  SampledWavelengths<N> wavelengths(int s, float u) const {
    if (!hero()) return SampledWavelengths<N>::sampleUniform((u + static_cast<float>(evenHeroBlock(s, N))) / static_cast<float>(N));
    return SampledWavelengths<N>::make(mode_, u);
  }

 private:
  WavelengthSampling mode_;
  int spp_;
  float invSpp_;
};

}  // namespace spectral
