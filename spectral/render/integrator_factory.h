// The integrator the renderer uses for a scene: one place that chooses (the global models add
// their choice in global_integrators.h), and that applies the wavelength reduction of
// scene_analysis.h.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "../core/wavelength_counts.h"
#include "../scene/scene.h"
#include "embree_scene.h"
#include "integrator.h"
#include "reduced_integrator.h"
#include "skip_options.h"

namespace spectral {

// Exactly one of the two is set: `reduced` for a spectrally separable scene (shaded at one
// wavelength, its samples L₁·S(λ)), `full` otherwise. The renderer asks which, instead of
// guessing from the integrator's type. With `full`, `surface` may be set too (the per-surface
// reduction, scene_analysis.h): a sample whose camera ray first meets a shape with
// flatShape[shape] is shaded by it (L₁, exact colour), the others by `full`.
template <int N>
struct IntegratorChoice {
  std::unique_ptr<Integrator<N>> full;
  std::unique_ptr<ReducedIntegrator<N>> reduced;
  std::unique_ptr<ReducedIntegrator<N>> surface;
  std::vector<char> flatShape;
  std::optional<Fog> surfaceFog;  // SurfaceReduction::fog: blended by the renderer on surface's samples

  const Integrator<N>& integrator() const {
    if (reduced) return *reduced;
    return *full;
  }
};

// Throws std::invalid_argument for a scene no integrator can render. Scene and geometry must
// outlive the integrator.
template <int N>
IntegratorChoice<N> chooseIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip);

#define SPECTRAL_DETAIL_DECLARE_CHOICE(a, n) \
  extern template IntegratorChoice<n> chooseIntegrator<n>(const Scene&, const EmbreeScene&, const SkipOptions&);
SPECTRAL_FOR_COUNTS(SPECTRAL_DETAIL_DECLARE_CHOICE, _)
#undef SPECTRAL_DETAIL_DECLARE_CHOICE

}  // namespace spectral
