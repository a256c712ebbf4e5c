// The wavelength skip of scene_analysis.h: a spectrally separable scene is shaded at one
// wavelength (by an Integrator<1> over the reduced scene, where every emitted spectrum is its
// constant c), and the radiance L₁ is spread over the N sampled wavelengths as L₁·S(λ_i).
#pragma once
#include <memory>
#include <utility>

#include "../core/spectrum.h"
#include "../scene/scene.h"
#include "integrator.h"

namespace spectral {

template <int N>
class ReducedIntegrator : public Integrator<N> {
 public:
  // `inner` must render `reduced` (which this object keeps alive).
  ReducedIntegrator(std::unique_ptr<Scene> reduced, Spectrum shape, std::unique_ptr<Integrator<1>> inner)
      : reduced_(std::move(reduced)), shape_(std::move(shape)), inner_(std::move(inner)) {}

  SampledSpectrum<N> Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler,
                        RayCounters& counters) const override {
    return shape_.sample(w) * L1(ray, w, sampler, counters);
  }

  // The radiance L₁ of the reduced scene along the ray: the whole sample is L₁·S(λ). The
  // renderer gives the film its exact colour L₁·∫S·cmf dλ (CmfLookup::integral), so a separable
  // scene has no colour noise from the wavelength sampling.
  float L1(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler, RayCounters& counters) const {
    return inner_->Li(ray, hero(w), sampler, counters)[0];
  }
  // The same with the ray's closest hit already found (Integrator::LiFrom).
  float L1From(const Ray& ray, const Hit* first, const SampledWavelengths<N>& w, Sampler& sampler,
               RayCounters& counters) const {
    return inner_->LiFrom(ray, first, hero(w), sampler, counters)[0];
  }
  bool startsFromHit() const override { return inner_->startsFromHit(); }
  const Spectrum& shape() const { return shape_; }

  const Scene& reducedScene() const { return *reduced_; }

 private:
  // The one wavelength the reduced scene is shaded at: the hero λ₀ with its pdf.
  static SampledWavelengths<1> hero(const SampledWavelengths<N>& w) {
    SampledWavelengths<1> w1;
    w1.lambda[0] = w.lambda[0];
    w1.pdf[0] = w.pdf[0];
    return w1;
  }

  std::unique_ptr<Scene> reduced_;
  Spectrum shape_;
  std::unique_ptr<Integrator<1>> inner_;
};

}  // namespace spectral
