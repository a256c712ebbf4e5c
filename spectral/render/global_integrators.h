// The integrators of the global models and of transmission, chosen by the scene's
// render.algorithm: "whitted" (whitted_integrator.h), "hall" (hall_integrator.h), and "local"
// with transmitting materials (local_transparency_integrator.h). integrator_factory.cpp asks
// here first; nullptr means the plain local integrator serves the scene.
#pragma once
#include <memory>

#include "../core/wavelength_counts.h"
#include "../scene/scene.h"
#include "embree_scene.h"
#include "integrator.h"
#include "skip_options.h"

namespace spectral {

// Throws std::invalid_argument for a scene the chosen model cannot render (Hall without an
// index of refraction where R_f is needed).
template <int N>
std::unique_ptr<Integrator<N>> makeGlobalIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip);

// Whether any material transmits (k_t ≠ 0).
bool sceneTransmits(const Scene& scene);

#define SPECTRAL_DETAIL_DECLARE_GLOBAL(a, n) \
  extern template std::unique_ptr<Integrator<n>> makeGlobalIntegrator<n>(const Scene&, const EmbreeScene&, const SkipOptions&);
SPECTRAL_FOR_SHADING_COUNTS(SPECTRAL_DETAIL_DECLARE_GLOBAL, _)
#undef SPECTRAL_DETAIL_DECLARE_GLOBAL

}  // namespace spectral
