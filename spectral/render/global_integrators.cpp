#include "global_integrators.h"

#include "hall_integrator.h"
#include "local_transparency_integrator.h"
#include "path_integrator.h"
#include "whitted_integrator.h"

namespace spectral {

bool sceneTransmits(const Scene& scene) {
  for (const Material& m : scene.materials)
    if (m.optics.transmits()) return true;
  return false;
}

template <int N>
std::unique_ptr<Integrator<N>> makeGlobalIntegrator(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip) {
  switch (scene.render.algorithm) {
    case GlobalAlgorithm::Whitted: return std::make_unique<WhittedIntegrator<N>>(scene, geometry, skip);
    case GlobalAlgorithm::Hall: return std::make_unique<HallIntegrator<N>>(scene, geometry, skip);
    case GlobalAlgorithm::Path: return std::make_unique<PathIntegrator<N>>(scene, geometry);  // path_integrator.h
    default: break;  // local (the raster algorithms never reach the ray tracer's integrators)
  }
  if (sceneTransmits(scene)) return std::make_unique<LocalTransparencyIntegrator<N>>(scene, geometry, skip);
  return nullptr;
}

#define SPECTRAL_DETAIL_INSTANTIATE_GLOBAL(a, n) \
  template std::unique_ptr<Integrator<n>> makeGlobalIntegrator<n>(const Scene&, const EmbreeScene&, const SkipOptions&);
SPECTRAL_FOR_SHADING_COUNTS(SPECTRAL_DETAIL_INSTANTIATE_GLOBAL, _)

}  // namespace spectral
