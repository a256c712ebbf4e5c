// The integrators of the global models and of transmission (issue 3), chosen by the scene's
// render.algorithm: "whitted" (whitted_integrator.h), "hall" (hall_integrator.h), and "local"
// with transmitting materials (local_transparency_integrator.h). integrator_factory.cpp asks
// here first; nullptr means the plain local integrator serves the scene.
#pragma once
#include <memory>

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

extern template std::unique_ptr<Integrator<1>> makeGlobalIntegrator<1>(const Scene&, const EmbreeScene&, const SkipOptions&);
extern template std::unique_ptr<Integrator<4>> makeGlobalIntegrator<4>(const Scene&, const EmbreeScene&, const SkipOptions&);
extern template std::unique_ptr<Integrator<8>> makeGlobalIntegrator<8>(const Scene&, const EmbreeScene&, const SkipOptions&);
extern template std::unique_ptr<Integrator<16>> makeGlobalIntegrator<16>(const Scene&, const EmbreeScene&, const SkipOptions&);

}  // namespace spectral
