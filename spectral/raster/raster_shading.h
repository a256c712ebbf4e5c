// What the scan-line path evaluates at a surface point, on the one model layer
// (spectral/models): the material's coefficients at the sampled wavelengths (textures at the
// point's uv), the local model's constant term and the light loop of direct_lighting.h with
// every light visible (the raster path has no shadows):
//   L = L_e + k_a·E_a + Σ_j Σ_samples factor·{L_diffus,j + L_rspek,j}  (+ OpenGL's C_La,j),
// the ray tracer's local integrator (local_integrator.h) without its shadow rays' V. Fog
// (fog.h) by the Euclidean eye distance l = |P − E|. Where it is evaluated is the shading
// mode's choice (raster_renderer.h): per face (flat), per vertex (Gouraud), per sample (Phong).
// Surfaces are two-sided: the caller turns the normal to the viewer's side (the geometric
// normal's side decides, as in the ray tracer). A light counts where N·L > 0 for the shading
// normal alone — the lecture's formula and OpenGL's: the ray tracer's second test, that the
// light is also in front of the face itself (N_g·L > 0), exists to agree with its shadow rays,
// and the raster path traces none; at the terminator of a tessellated sphere it would darken
// whole triangles that the vertex normals light.
// A transmitting material (k_t ≠ 0) adds the specular transmission highlight of every light on
// its far side (transmission_highlight_term.h, the ray tracer's local algorithm's term), with
// n_view/n_far by the side the eye sees: the front (the side the face normal points to) is
// entered from the air, n_view/n_far = 1/n(λ); the back is left, n(λ)/1 — as the ray tracer's
// local algorithm, which never pushes a medium for transparency, decides.
#pragma once
#include <Imath/ImathVec.h>

#include "spectral/models/fog.h"
#include "spectral/models/shading_context.h"
#include "spectral/models/surface_coefficients.h"
#include "spectral/render/direct_lighting.h"
#include "spectral/render/local_term.h"
#include "spectral/render/transmission_highlight_term.h"

namespace spectral {

template <int N>
class RasterShader {
 public:
  // The scene must outlive the shader.
  RasterShader(const Scene& scene, const Imath::V3f& eye)
      : scene_(scene), lights_(LightSet::make(scene)), eye_(eye), fogActive_(scene.fog && fogIsActive(*scene.fog)) {}

  // Ns unit and on the viewer's side; uv the point's texture coordinates; front: the eye sees the
  // side the face normal points to (only a transmitting material's highlight depends on it).
  SampledSpectrum<N> shade(const Material& mat, const Imath::V3f& P, const Imath::V3f& Ns, const Imath::V2f& uv, const SampledWavelengths<N>& w, Sampler& sampler,
                           RayCounters& counters, bool front = true) const {
    ++counters.shadingPoints;
    counters.shadedWavelengths += N;
    const SurfaceCoefficients<N> c = (mat.kaTexture || mat.kdTexture) ? SurfaceCoefficients<N>::at(mat, w, uv.x, uv.y)
                                                                      : SurfaceCoefficients<N>::at(mat, w);
    const Imath::V3f A = (eye_ - P).normalized();
    const LightingPoint p{P, Ns, ShadingContext::make(Ns, A)};
    SampledSpectrum<N> L = localConstantTerm(c, lights_.ambientLight(scene_, w));
    if (!lights_.direct.empty())
      L += sumDirectLightingWith<N>(scene_, lights_, AlwaysVisible{}, p, w, sampler, counters, skip_, LocalTerm<N>{mat.model, c});
    if (mat.optics.transmits() && !lights_.direct.empty()) {
      const SampledSpectrum<N> kt = mat.optics.kt.sample(w);
      const SampledSpectrum<N> n = mat.hasIor ? mat.ior.sampleN(w) : SampledSpectrum<N>(1.0f);
      const SampledSpectrum<N> eta = front ? SampledSpectrum<N>(1.0f) / n : n;
      const LightingPoint far{P, -Ns, ShadingContext::make(-Ns, A)};
      L += sumDirectLightingWith<N>(scene_, lights_, AlwaysVisible{}, far, w, sampler, counters, skip_,
                                    TransmissionHighlightTerm<N>{kt, mat.optics.p, eta});
    }
    return L;
  }

  // Fog over the eye distance l (+∞ where no surface is drawn); L unchanged without fog.
  SampledSpectrum<N> fog(const SampledSpectrum<N>& L, float l, const SampledWavelengths<N>& w, RayCounters& counters) const {
    if (!fogActive_) return L;
    ++counters.fogBlends;
    return applyFog(L, scene_.fog->color.sample(w), fogWeight(*scene_.fog, l));
  }
  bool fogActive() const { return fogActive_; }
  const Imath::V3f& eye() const { return eye_; }

 private:
  const Scene& scene_;
  LightSet lights_;
  SkipOptions skip_;
  Imath::V3f eye_;
  bool fogActive_;
};

}  // namespace spectral
