// The integrator the renderer uses for a scene: one place that chooses (the global models add
// their choice here), and that applies the wavelength reduction of scene_analysis.h.
#pragma once
#include <memory>

#include "../scene/scene.h"
#include "embree_scene.h"
#include "integrator.h"
#include "skip_options.h"

namespace spectral {

// Throws std::invalid_argument for a scene no integrator can render. Scene and geometry must
// outlive the integrator.
template <int N>
std::unique_ptr<Integrator<N>> makeIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip);

extern template std::unique_ptr<Integrator<4>> makeIntegrator<4>(const Scene&, const EmbreeScene&, const SkipOptions&);
extern template std::unique_ptr<Integrator<8>> makeIntegrator<8>(const Scene&, const EmbreeScene&, const SkipOptions&);
extern template std::unique_ptr<Integrator<16>> makeIntegrator<16>(const Scene&, const EmbreeScene&, const SkipOptions&);

}  // namespace spectral
