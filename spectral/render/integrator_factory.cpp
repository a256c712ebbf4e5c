#include "integrator_factory.h"

#include "global_integrators.h"
#include "local_integrator.h"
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
IntegratorChoice<N> chooseIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip) {
  IntegratorChoice<N> c;
  if (skip.reduceWavelengths) {
    if (auto red = spectralReduction(scene)) {
      auto reduced = std::make_unique<Scene>(std::move(red->scene));
      auto inner = makeFullIntegrator<1>(*reduced, geometry, skip);
      c.reduced = std::make_unique<ReducedIntegrator<N>>(std::move(reduced), std::move(red->shape), std::move(inner));
      return c;
    }
  }
  c.full = makeFullIntegrator<N>(scene, geometry, skip);
  if (skip.reduceWavelengths) {
    if (auto surf = surfaceReduction(scene)) {
      auto reduced = std::make_unique<Scene>(std::move(surf->scene));
      auto inner = makeFullIntegrator<1>(*reduced, geometry, skip);
      c.surface = std::make_unique<ReducedIntegrator<N>>(std::move(reduced), std::move(surf->shape), std::move(inner));
      c.flatShape = std::move(surf->flatShape);
      c.surfaceFog = std::move(surf->fog);
    }
  }
  return c;
}

#define SPECTRAL_DETAIL_INSTANTIATE_CHOICE(a, n) \
  template IntegratorChoice<n> chooseIntegrator<n>(const Scene&, const EmbreeScene&, const SkipOptions&);
SPECTRAL_FOR_COUNTS(SPECTRAL_DETAIL_INSTANTIATE_CHOICE, _)

}  // namespace spectral
