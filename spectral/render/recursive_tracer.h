// The ray tree of the global models (spectral/models/README.md, "The ray tree"): what Whitted's and Hall's
// integrators share. Each hit's shading is the subclass's (whitted_integrator.h,
// hall_integrator.h, local_transparency_integrator.h); this class owns the tree: media, Beer's
// absorption along every segment, refraction with n(λ), dispersion, depth and adaptive
// termination, the skips, and fog on the camera ray.
//
// Media. Every branch carries a MediumStack (medium_stack.h). At a hit, n_view is the index of the
// medium the ray is in and n_far that of the medium beyond the surface: entering a transmitting
// object (the ray meets its front), n_far = n(object); leaving it, the index of what encloses it.
// Each segment inside a medium of absorption a(λ) is attenuated by e^(−a(λ)·l) (beer.h).
//
// Dispersion. A refraction bends each wavelength by its own n(λ). Where eta(λ) = n_view/n_far
// differs between the branch's wavelengths, the refracted branch cannot carry them together;
// render.dispersion chooses how they part (only the refracted branch parts: the reflected
// branch, whose direction does not depend on λ, and the direct light at the same point keep
// every wavelength; a branch that carries one wavelength never parts again):
//  - "split" (default): the branch splits into N branches, one per wavelength, each refracted
//    with its own n(λ_i) and carrying that wavelength alone (weight 1 at λ_i, 0 elsewhere). No
//    noise beyond the non-dispersive case; the cost is N times the rays of the tree below the
//    interface, each shaded at its one wavelength (measured, BM_DispersionNoise: 2.0× the time
//    of a constant-n glass at N = 8, the same noise; 2.5× when each was shaded at all N).
//  - "hero": the branch keeps its hero wavelength (index 0) and ends the others
//    (SampledWavelengths::terminateSecondary: their pdf becomes 0, the hero's is divided by N);
//    the refracted ray follows the hero's direction and its radiance enters the parent with the
//    weight pdf/pdf' = N for the hero and 0 for the others. Unbiased (every hero is distributed as
//    every wavelength is; in the even mode the renderer rotates the lanes so that the heroes of
//    a pixel cover the range, renderer.cpp), and no extra rays. The price is noise: behind a
//    dispersive interface each sample brings one wavelength instead of N stratified ones, and the
//    spectral quadrature of N stratified wavelengths is far better than that of one. Measured
//    (bench_global_models BM_DispersionNoise: Whitted, N = 8, 4 spp, pixels behind an N-BK7
//    sphere, pixel centres): ~180 times the standard deviation behind a constant-n glass, i.e.
//    ~3·10⁴ times the samples for the same noise. For previews of the expected image only.
// The default is "split" because it is the cheaper of the two for a given noise by four orders
// of magnitude, and because it makes the dispersion skip a saving of rays, not only of noise.
// Interfaces whose eta is the same at every wavelength keep all N wavelengths on one path.
// A branch that carries one wavelength (after either mode) is traced by the same model compiled
// for N = 1 (setOneLane): it shades that wavelength alone instead of N lanes of which N − 1 are
// weighted 0 (SkipOptions::oneLane; the same image: lane-wise arithmetic, the threshold scaled by
// N so that W is the same number).
//
// Adaptive termination. Each branch has a weight β(λ): the product of the coefficients along the
// path from the camera (k_s, k_t, R_f, T_f, the dispersion weight, and Beer's attenuation of the
// segments traced so far). A secondary ray is traced only if its weight
//   W = (1/N)·Σ_i β_i(λ_i)·c_i(λ_i)        (c the coefficient it would be multiplied by)
// is above render.threshold (default 10⁻³): the ray's radiance reaches the film scaled by at
// most W on the average over the sampled wavelengths, so a branch whose radiance is at most
// L_max changes the pixel's mean radiance by at most W·L_max; for a scene whose radiances stay
// within the display's white (L ≤ 1) a cut branch changes the pixel by less than the threshold,
// a quarter of an 8-bit step (1/255) by default. Hall's filter factors F^d are not known before
// the ray is traced and are left out of W (so W bounds the true weight from above). A zero
// weight is never traced (that is the transmission skip: no refraction ray where k_t = 0).
// Depth: the camera ray's hit has depth 0; a secondary ray is traced only while its depth is
// ≤ render.max_depth (max_depth 0: no secondary rays).
//
// Skips (SkipOptions, counted in RayCounters): `transmission` off traces a (zero-weight)
// refraction ray from every surface that does not transmit; `dispersion` off parts the
// wavelengths at every refraction, dispersive or not. Both leave the expected image unchanged.
// RayCounters::heroSplits counts the interfaces where a branch's wavelengths parted (either mode).
#pragma once
#include <Imath/ImathVec.h>

#include <array>
#include <memory>
#include <vector>

#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "../models/surface_coefficients.h"
#include "../scene/scene.h"
#include "../core/wavelength_counts.h"
#include "direct_lighting.h"
#include "embree_scene.h"
#include "medium_stack.h"
#include "ray.h"
#include "sampler.h"
#include "scene_integrator.h"

namespace spectral {

template <int N>
class RecursiveTracer : public SceneIntegrator<N> {
 public:
  // One branch of the ray tree.
  struct Branch {
    int depth = 0;                  // of the hit this branch's ray will make
    MediumStack media;              // the media the ray travels in
    SampledWavelengths<N> wl;       // pdf 0 for the wavelengths a dispersive refraction ended
    SampledSpectrum<N> beta{1.0f};  // path weight from the camera (with the hero's factor N)
    int lane = -1;                  // the one wavelength the branch carries (after dispersion), -1: all
  };
  // What arrives along a traced ray: radiance (Beer's attenuation of the segment applied), the
  // segment's length (∞ when the ray hits nothing) and the medium it ran through (-1: none).
  struct Arrival {
    SampledSpectrum<N> L{0.0f};
    float distance = 0.0f;
    int medium = -1;
  };
  // A vertex of transmittedChain(): where the chain met a surface and how it went on.
  struct ChainVertex {
    Imath::V3f P{0, 0, 0};       // the hit
    Imath::V3f dirOut{0, 0, 0};  // unit direction leaving it (refracted, or reflected on total reflection)
    bool tir = false;   // total internal reflection here
    int shape = -1;
    bool entering = false;
  };

  SampledSpectrum<N> Li(const Ray& ray, const SampledWavelengths<N>& w, Sampler& sampler,
                        RayCounters& counters) const override;
  SampledSpectrum<N> LiFrom(const Ray& ray, const Hit* first, const SampledWavelengths<N>& w, Sampler& sampler,
                            RayCounters& counters) const override;
  bool startsFromHit() const override { return true; }
  bool missIsBlack() const override { return !this->hasFog(); }  // the background is black

  // Radiance arriving along ray for branch b (the tree below it traced recursively).
  Arrival trace(const Ray& ray, const Branch& b, Sampler& sampler, RayCounters& counters) const;
  // The same from the ray's closest hit, found already (nullptr: the ray meets nothing).
  Arrival traceFrom(const Ray& ray, const Hit* hit, const Branch& b, Sampler& sampler, RayCounters& counters) const;

  // The transmitted branch of the tree alone at wavelength `lane`: from the ray, through every
  // transmitting surface it meets, refracted with that wavelength's n (total internal reflection
  // reflects it), with the same media and interface code as trace(). Stops at an opaque surface,
  // when nothing is hit, or after maxVertices. For tests (a prism's deviation, total reflection).
  std::vector<ChainVertex> transmittedChain(const Ray& ray, const SampledWavelengths<N>& w, int lane,
                                            int maxVertices) const;

 protected:
  // Scene and geometry must outlive the tracer.
  RecursiveTracer(const Scene& scene, const EmbreeScene& geometry, const SkipOptions& skip);

  // The radiance leaving the hit towards the ray's origin (before the segment's absorption).
  virtual SampledSpectrum<N> shadeHit(const Ray& ray, const Hit& hit, const Branch& b, Sampler& sampler,
                                      RayCounters& counters) const = 0;

  // The surface point and its two sides as the models see them.
  struct Interface {
    int material = -1;
    const Material* mat = nullptr;
    Imath::V3f P, Ng, Ns, A;      // normals turned to the viewer's side (A's side)
    bool entering = false;        // the ray meets the front: transmitted light enters the object
    SampledSpectrum<N> nView{1.0f}, nFar{1.0f};  // indices on A's side and beyond the surface
    MediumStack farMedia;         // the media of a ray transmitted through the surface
    float offset = 0.0f;          // ray offset from the surface (EmbreeScene::rayOffset)
    float cosEta() const { return Ns.dot(A); }  // cos η, the viewing ray's incidence
  };
  Interface interfaceAt(const Ray& ray, const Hit& hit, const Branch& b) const;

  // A refracted (transmitted) ray at the interface for branch b: its ray, the child branch (media
  // beyond, and the wavelength it carries after dispersion) and the weight, per wavelength, its
  // radiance enters the parent with (1; after a hero split N at the hero and 0 elsewhere; after
  // a per-wavelength split 1 at its own wavelength and 0 elsewhere). tir: no transmitted ray for
  // the wavelength(s) of the weight (total internal reflection).
  struct Refraction {
    bool tir = true;
    bool split = false;  // the branch's wavelengths parted here
    Ray ray;
    Branch child;
    SampledSpectrum<N> splitWeight{1.0f};
  };
  // The refracted rays at the interface: one (all wavelengths together, the branch's single
  // wavelength, or the hero) or N (render.dispersion "split"). Returns how many were written.
  int refractions(const Interface& s, const Branch& b, std::array<Refraction, N>& out) const;

  // The reflected ray along R (same media).
  Ray reflectedRay(const Interface& s) const;
  // The ray continuing straight through the surface (transparency without refraction).
  Ray continuedRay(const Interface& s, const Ray& incoming) const;

  // Traces ray for child branch `child` if its weight W (see above) with coefficient c is above
  // the threshold and the depth allows (else counts the cut and returns false). forced: trace a
  // zero-weight ray anyway (the transmission skip turned off).
  bool spawn(const Ray& ray, Branch child, const SampledSpectrum<N>& c, bool forced, bool transmitted, Sampler& sampler,
             RayCounters& counters, Arrival& out) const;

  // The material's coefficients at the hit (textured k_a, k_d looked up at its (u, v)).
  SurfaceCoefficients<N> coefficientsAt(const Hit& hit, const Material& m, const SampledWavelengths<N>& wl) const;

  // What a global model does first at a hit: the interface, the material's coefficients there
  // (the shading point counted), and the radiance every model starts from, emission + k_a·E_a.
  struct Shading {
    Interface s;
    SurfaceCoefficients<N> c;
    SampledSpectrum<N> L;
  };
  Shading beginShading(const Ray& ray, const Hit& hit, const Branch& b, RayCounters& counters) const;

  // Transparency without refraction (transparency.h) for a material whose mode is not None:
  // I_1 the surface's own radiance, I_2 traced along the ray continued straight through the
  // surface (same media: such a material has no interior), with weight k_t.
  SampledSpectrum<N> transparency(const Interface& s, const Ray& incoming, const Branch& b, const SampledSpectrum<N>& I1,
                                  Sampler& sampler, RayCounters& counters) const;

  // n(λ) of a medium (a material index, -1 the scene's space) at the branch's wavelengths.
  SampledSpectrum<N> indexOf(int medium, const SampledWavelengths<N>& wl) const;
  // Spectra of the material of a medium (1 or 0 for the scene's space).
  SampledSpectrum<N> absorptionOf(int medium, const SampledWavelengths<N>& wl) const;
  SampledSpectrum<N> filterROf(int medium, const SampledWavelengths<N>& wl) const;
  SampledSpectrum<N> filterTOf(int medium, const SampledWavelengths<N>& wl) const;

  // Direct light of the lights on the viewer's side (`far` false) or beyond the surface (`far`
  // true: shadow rays leave from the far side, for transmitted highlights) with a light term.
  template <class Term>
  SampledSpectrum<N> directLight(const Interface& s, bool far, const SampledWavelengths<N>& wl, Sampler& sampler,
                                 RayCounters& counters, const Term& term) const {
    if (lights_.direct.empty()) return SampledSpectrum<N>(0.0f);
    const LightingPoint p{s.P, far ? -s.Ng : s.Ng, far ? ShadingContext::make(-s.Ns, s.A) : ShadingContext::make(s.Ns, s.A)};
    return sumDirectLighting<N>(scene_, lights_, geometry_, p, wl, sampler, counters, skip_, term);
  }

  // The subclass's constructor hands its own model at N = 1 (N > 1, SkipOptions::oneLane on):
  // it traces every branch that carries one wavelength.
  void setOneLane(std::unique_ptr<RecursiveTracer<1>> tracer);

  using SceneIntegrator<N>::scene_;
  using SceneIntegrator<N>::geometry_;
  using SceneIntegrator<N>::skip_;
  using SceneIntegrator<N>::lights_;
  int maxDepth_ = 5;
  float threshold_ = 1e-3f;
  DispersionMode dispersion_ = DispersionMode::Split;

 private:
  template <int>
  friend class RecursiveTracer;
  // Branch b (b.lane ≥ 0) traced at its one wavelength by oneLane_; the radiance at b.lane, 0 elsewhere.
  Arrival traceOneLane(const Ray& ray, const Branch& b, Sampler& sampler, RayCounters& counters) const;
  std::unique_ptr<const RecursiveTracer<1>> oneLane_;
};

SPECTRAL_DECLARE_SHADING(RecursiveTracer)

}  // namespace spectral
