// One screen triangle shaded by fast Phong in the scan-line renderer (render.algorithm
// "fast-phong"; spectral/models/README.md, "Fast Phong shading"): the light samples frozen at the
// triangle's centroid, the face's choice (fast_phong_face.h: Gouraud by the H-test, fast Phong,
// or exact Phong), and for a fast face the per-sample light term from the forward differences of
// its cosines (fast_phong.h) through the models' cosine forms (localLightTermFromCosines).
//   L = L_e + k_a·E_a + Σ_j f_j·C_La,j + Σ_j f_j·{L_diffus + L_rspek}_j(cos θ_j, cos γ_j)
// with f_j, L_j frozen at the centroid P_c (the light loop of spectral/render/direct_lighting.h
// evaluated there once: the same samples, the same culling of samples behind the face or below
// render.light_cutoff, no shadows).
// A face is shaded exactly (per-pixel Phong) instead when fast Phong's assumptions do not hold
// on it: a model without a cosine form (blinn), textured k_a/k_d (the coefficients vary), a
// transmitting material (its transmission highlight has no expansion here), a
// light sample whose factor f(r)·s varies over the face by more than the tolerance (a spot's
// cone edge, attenuation at close range; checked at the three vertices against the centroid —
// a check, not a bound: a cone edge between the vertices is not seen), or one that lies behind
// the face's plane at some vertex and in front at another.
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "spectral/models/light_sources.h"
#include "spectral/models/local_model.h"
#include "spectral/models/surface_coefficients.h"
#include "spectral/render/direct_lighting.h"
#include "spectral/render/renderer.h"
#include "spectral/render/sampler.h"
#include "fast_phong.h"
#include "fast_phong_face.h"
#include "fast_phong_span.h"

namespace spectral {

// What the caller gives of one screen triangle.
struct FastPhongTriangle {
  std::array<Imath::V2d, 3> screen;   // pixels, as the scan line samples them
  std::array<Imath::V3f, 3> normals;  // shading normals on the viewer's side (unit for an unclipped triangle)
  std::array<Imath::V3f, 3> P;        // world positions
  Imath::V3f Ng;                      // unit geometric normal on the viewer's side
};

// What every face of a pass shares: the scene's spectra at the pass's wavelengths.
template <int N>
struct FastPhongPass {
  std::vector<SurfaceCoefficients<N>> coefficients;  // per scene material (untextured)
  std::vector<LightSpectra<N>> spectra;              // per scene light, with its OpenGL colours
  SampledSpectrum<N> Ea{0.0f};                       // Σ of the ambient lights

  static FastPhongPass make(const Scene& scene, const LightSet& set, const SampledWavelengths<N>& w) {
    FastPhongPass p;
    for (const Material& m : scene.materials) p.coefficients.push_back(SurfaceCoefficients<N>::at(m, w));
    for (const Light& l : scene.lights) p.spectra.push_back(lightSpectra(l, w, true));
    p.Ea = set.ambientLight(scene, w);
    return p;
  }
};

template <int N>
class FastPhongFace {
 public:
  // material: index into Scene::materials; seed/face/pass: the sampler of the extended lights'
  // jitter, fixed per face and pass.
  void prepare(const Scene& scene, const LightSet& set, const FastPhongPass<N>& pass, int material, const FastPhongTriangle& t,
               const Imath::V3f& eye, const FastPhongOptions& options, std::uint64_t seed, std::uint32_t face,
               std::uint32_t passIndex) {
    const Material& mat = scene.materials[static_cast<size_t>(material)];
    lights_.clear();
    model_ = &mat.model;
    decision_ = FaceDecision{};
    const std::optional<SpecularCosine> cosine = localSpecularCosine(mat.model);
    std::array<Imath::V3d, 3> n;
    for (int i = 0; i < 3; ++i) n[i] = Imath::V3d(t.normals[i]);
    const auto field = ScreenNormalField::make(t.screen, n);
    if (!field || !cosine || mat.kaTexture || mat.kdTexture || mat.optics.transmits()) return;  // exact Phong

    c_ = pass.coefficients[static_cast<size_t>(material)];
    const bool gl = usesOpenGLColors(mat.model);
    const Imath::V3f Pc = (t.P[0] + t.P[1] + t.P[2]) / 3.0f;
    double rho = 0.0;
    for (const auto& p : t.P) rho = std::max(rho, static_cast<double>((p - Pc).length()));
    const Imath::V3f Af = (eye - Pc).normalized();
    const Imath::V3d A(Af);
    const double angleA = frozenDirectionAngle(rho, (eye - Pc).length());
    constant_ = localConstantTerm(c_, pass.Ea);

    thread_local std::vector<FaceLight> faceLights;
    faceLights.clear();
    Sampler sampler(seed, face, 0x5fa57u, passIndex);
    sampler.setDimension(kSamplerDimIntegrator);
    const bool unshadowed = hasLightAmbient(mat.model);
    bool exact = false;
    for (int j : set.direct) {
      const Light& light = scene.lights[static_cast<size_t>(j)];
      const int count = set.sampleCount[static_cast<size_t>(j)];
      const bool extended = lightIsExtended(light);
      const LightSpectra<N>& spectra = pass.spectra[static_cast<size_t>(j)];
      const float cutoff = set.cutoff / static_cast<float>(count);
      for (int k = 0; k < count; ++k) {
        float u0 = 0.5f, u1 = 0.5f;
        if (extended) u0 = sampler.get1D(), u1 = sampler.get1D();
        LightSample s;
        const bool atCentroid = sampleLight(light, Pc, k, u0, u1, s);
        if (!atCentroid) s.factor = 0.0f;  // may still reach a vertex (a spot's cone edge): checked below
        // The factor and the side of the face's plane at the vertices.
        float fMax = s.factor, fDev = 0.0f;
        int front = atCentroid && t.Ng.dot(s.L) > 0.0f ? 1 : 0, sides = 1;
        bool normalsLit = false;  // some vertex normal has the light in front (N·L > 0)
        for (size_t v = 0; v < t.P.size(); ++v) {
          LightSample sv;
          const bool ok = sampleLight(light, t.P[v], k, u0, u1, sv);
          const float fv = ok ? sv.factor : 0.0f;
          fMax = std::max(fMax, fv);
          fDev = std::max(fDev, std::abs(fv - s.factor));
          if ((ok && t.Ng.dot(sv.L) > 0.0f ? 1 : 0) != front) sides = 2;
          if (ok && t.normals[v].dot(sv.L) > 0.0f) normalsLit = true;
        }
        // A light behind the face's plane that the vertex normals still see (a terminator): the
        // raster path lights by the shading normal alone (raster_shading.h), which the frozen
        // expansion does not follow there — exact Phong.
        if (!front && normalsLit && fMax > 0.0f) exact = true;
        if (unshadowed && s.factor > 0.0f) constant_ += localLightAmbient(mat.model, c_, spectra) * s.factor;
        if (!(fMax > 0.0f)) continue;
        if (sides == 2 || fDev > options.tolerance * fMax) exact = true;
        if (!atCentroid || !front || s.factor * set.peak[static_cast<size_t>(j)] < cutoff) continue;
        FaceLight fl;
        fl.L = Imath::V3d(s.L);
        fl.angleL = std::isinf(s.distance) ? 0.0 : frozenDirectionAngle(rho, s.distance);
        fl.diffusePeak = (c_.kd * (gl ? spectra.glDiffuse : spectra.I)).maxValue() * fMax;
        fl.specularPeak = (c_.ks * (gl ? spectra.glSpecular : spectra.I)).maxValue() * fMax;
        faceLights.push_back(fl);
        lights_.push_back(makeFastPhongLight<N>(*field, *cosine, fl.L, A, spectra, s.factor));
      }
    }
    decision_ = chooseFaceShading(field, cosine, c_.m, A, angleA, faceLights, options);
    if (exact) decision_.shading = FaceShading::ExactPhong;
  }

  FaceShading shading() const { return decision_.shading; }
  const FaceDecision& decision() const { return decision_; }

  // The state stepped along a scan line (one per thread; the face itself is read-only).
  using Steps = std::vector<ForwardDifferences>;

  // The forward differences from the screen point (sx, sy) on.
  void restart(double sx, double sy, Steps& fd) const {
    fd.resize(2 * lights_.size());
    for (size_t j = 0; j < lights_.size(); ++j) {
      fd[2 * j] = ForwardDifferences::start(lights_[j].diffuse, sx, sy);
      fd[2 * j + 1] = ForwardDifferences::start(lights_[j].specular, sx, sy);
    }
  }
  // L at the current sample (without fog), from the current cosines.
  SampledSpectrum<N> value(const Steps& fd) const {
    SampledSpectrum<N> L = constant_;
    for (size_t j = 0; j < lights_.size(); ++j)
      L += localLightTermFromCosines(*model_, c_, lights_[j].spectra, fd[2 * j].value, fd[2 * j + 1].value) * lights_[j].factor;
    return L;
  }
  // One sample (one pixel) on in +x.
  static void step(Steps& fd) {
    for (ForwardDifferences& d : fd) d.next();
  }

 private:
  const LocalModel* model_ = nullptr;
  SurfaceCoefficients<N> c_;
  SampledSpectrum<N> constant_{0.0f};
  std::vector<FastPhongLight<N>> lights_;
  FaceDecision decision_;
};

}  // namespace spectral
