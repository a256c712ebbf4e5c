// The samples of the scan-line path: the image is rasterised spp times, pass s = 0 … spp−1,
// each pass one sample per pixel at the same sub-pixel offset in every pixel (a regular sample
// lattice, which scan lines traverse) and with one set of N wavelengths for the whole pass.
//   offset      stratum k = s·step mod spp of the ray tracer's strata (pixel_strata.h:
//               spp = n_x·n_y), at (k mod n_x + j_x)/n_x, (⌊k/n_x⌋ + j_y)/n_y; j = (½, ½) for
//               PixelSampling::Grid (the strata centres, as the ray tracer's grid), one uniform
//               draw per pass for Jitter, and (½, ½) in the pixel for Center. Over the spp passes a
//               pixel gets the ray tracer's sub-pixel positions; the ray tracer visits its strata
//               in an order rotated per pixel by a hash, the raster path in the same order
//               everywhere, so a sample position may carry another sample's wavelengths.
//   wavelengths Even: exactly the ray tracer's set for sample s (u = (s + ½)/spp, the hero in
//               block evenHeroBlock(s, N)), the same in every pixel as there. Visible / Uniform
//               (hero sampling): one draw per pass, heroDraw(s, spp, N, ξ_s, ρ) with ξ_s from
//               the pass's sampler and ρ from the sampler of pass 0xFFFFFFFF: the N·spp
//               wavelengths stratified over the passes as the ray tracer stratifies a pixel's,
//               but shared by all pixels of a pass (the colour noise of a pass is correlated
//               across the image instead of independent per pixel).
// Both are snapped to the fixed-point grid (fixed_point.h) when rasterised: a sample lies within
// 2^-9 pixel of the ray tracer's.
// The pass's sampler is Sampler(seed, 0xFFFFFFFF, 0xFFFFFFFF, s): no pixel has that index.
#pragma once
#include <algorithm>

#include "spectral/core/wavelengths.h"
#include "spectral/render/pixel_strata.h"
#include "spectral/render/renderer.h"
#include "spectral/render/sampler.h"

namespace spectral {

inline Sampler passSampler(const RenderOptions& o, int s) {
  return Sampler(o.seed, 0xFFFFFFFFu, 0xFFFFFFFFu, static_cast<std::uint32_t>(s));
}

// The pass's sample offset in its pixel, in [0, 1)².
inline void passOffset(const RenderOptions& o, int s, float& ox, float& oy) {
  ox = oy = 0.5f;
  if (o.pixelSampling == PixelSampling::Center) return;
  const PixelStrata strata(o.spp);
  const auto k = static_cast<int>((static_cast<std::uint64_t>(s) * strata.step) % static_cast<std::uint64_t>(o.spp));
  float jx = 0.5f, jy = 0.5f;
  if (o.pixelSampling == PixelSampling::Jitter) {
    Sampler sampler = passSampler(o, s);
    sampler.setDimension(kSamplerDimPixel);
    jx = sampler.get1D();
    jy = sampler.get1D();
  }
  ox = (static_cast<float>(k % strata.nx) + jx) / static_cast<float>(strata.nx);
  oy = (static_cast<float>(k / strata.nx) + jy) / static_cast<float>(strata.ny);
}

template <int N>
SampledWavelengths<N> passWavelengths(const RenderOptions& o, int s) {
  Sampler sampler = passSampler(o, s);
  sampler.setDimension(kSamplerDimWavelength);
  const SampleWavelengths<N> draws(o.sampling, o.spp);
  float xi = 0.5f, shift = 0.0f;
  if (draws.hero()) {
    xi = sampler.get1D();
    // The shift ρ, one for the whole image (its pixels share every pass): the passes' sampler
    // for a pass index no pass has.
    Sampler image = passSampler(o, -1);
    image.setDimension(kSamplerDimWavelength);
    shift = image.get1D();
  }
  return draws.wavelengths(s, draws.draw(s, xi, shift));
}

}  // namespace spectral
