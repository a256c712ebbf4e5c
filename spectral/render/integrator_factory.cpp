#include "integrator_factory.h"

#include "global_integrators.h"
#include "local_integrator.h"
#include "reduced_integrator.h"
#include "scene_analysis.h"

namespace spectral {

namespace {

template <int N>
std::unique_ptr<Integrator<N>> makeFullIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip) {
  if (auto g = makeGlobalIntegrator<N>(scene, geometry, skip)) return g;  // whitted, hall, transmission
  return std::make_unique<LocalIntegrator<N>>(scene, geometry, skip);
}

}  // namespace

template <int N>
std::unique_ptr<Integrator<N>> makeIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip) {
  if (skip.reduceWavelengths) {
    if (auto red = spectralReduction(scene)) {
      auto reduced = std::make_unique<Scene>(std::move(red->scene));
      auto inner = makeFullIntegrator<1>(*reduced, geometry, skip);
      return std::make_unique<ReducedIntegrator<N>>(std::move(reduced), std::move(red->shape), std::move(inner));
    }
  }
  return makeFullIntegrator<N>(scene, geometry, skip);
}

template std::unique_ptr<Integrator<4>> makeIntegrator<4>(const Scene&, const EmbreeScene&, const SkipOptions&);
template std::unique_ptr<Integrator<8>> makeIntegrator<8>(const Scene&, const EmbreeScene&, const SkipOptions&);
template std::unique_ptr<Integrator<16>> makeIntegrator<16>(const Scene&, const EmbreeScene&, const SkipOptions&);

}  // namespace spectral
