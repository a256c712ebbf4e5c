// The scene's point, spot, directional and goniometric lights as radiosity sees them: their
// direct irradiance E_d(λ) = Σ_samples factor·I(λ)·cos θ / samples at a point x with normal n
// (spectral/models/light_sources.h), per wavelength bin, the shadow test given by the caller
// (the solver's Visibility, the final gather's EmbreeScene). Ambient and area lights are not
// here: ambient light is ignored, area lights are emitting elements.
#pragma once
#include <vector>

#include "spectral/models/light_sources.h"
#include "spectral/scene/scene.h"
#include "spectral_bins.h"

namespace spectral::radiosity {

class PointLights {
 public:
  explicit PointLights(const Scene& scene) {
    for (const Light& L : scene.lights) {
      if (L.is<AmbientLight>() || L.is<AreaLight>()) continue;
      lights_.push_back(&L);
      intensity_.push_back(binMeans(L.intensity));
    }
  }
  bool empty() const { return lights_.empty(); }

  // visible(x, unit direction, distance) → whether the light is unoccluded.
  template <class Visible>
  BinSpectrum irradiance(const Imath::V3f& x, const Imath::V3f& n, Visible&& visible) const {
    BinSpectrum E{};
    for (size_t k = 0; k < lights_.size(); ++k) {
      const Light& L = *lights_[k];
      if (!lightCanReach(L, x, n)) continue;
      const int samples = lightSampleCount(L);
      for (int s = 0; s < samples; ++s) {
        LightSample ls;
        if (!sampleLight(L, x, s, 0.5f, 0.5f, ls)) continue;
        const float cosT = n.dot(ls.L);
        if (!(cosT > 0.0f) || !(ls.factor > 0.0f)) continue;
        if (!visible(x, ls.L, ls.distance)) continue;
        const float f = ls.factor * cosT / static_cast<float>(samples);
        for (int b = 0; b < kBins; ++b) E[static_cast<size_t>(b)] += f * intensity_[k][static_cast<size_t>(b)];
      }
    }
    return E;
  }

 private:
  std::vector<const Light*> lights_;
  std::vector<BinSpectrum> intensity_;
};

}  // namespace spectral::radiosity
