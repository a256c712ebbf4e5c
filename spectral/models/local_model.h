// The local illumination models per material (spectral/models/README.md, "Local models"):
//   L = L_ambient + Σ_j f(r_j)·{L_diffus,j + L_rspek,j}
// (OpenGL: C = C_e + C_a + Σ_j f(r_j)·s(a_j)·{C_La,j + C_Ld,j + C_Ls,j}).
// This file gives, per model, the terms the callers combine: the constant part, the bracket for
// one light (before its factor f(r)·s, light_sources.h), and OpenGL's per-light ambient part.
// The caller (ray tracer, raster, radiosity) decides which lights are visible. Every formula
// lives in the one-concept headers included here:
//   lambert       L_diffus                                   lambert.h
//   phong         L_diffus + k_s·(L·R)^m·I                   phong.h
//   blinn-phong   L_diffus + k_s·(N·H)^m·I                   blinn_phong.h
//   blinn         L_diffus + k_s·D·G·F/(N·A)·I               torrance_sparrow.h, microfacet.h, fresnel.h
//   opengl        C_Ld + C_Ls (+ C_La, unshadowed)           opengl.h
#pragma once
#include "../core/sampled_spectrum.h"
#include "../scene/scene.h"
#include "ambient.h"
#include "blinn_phong.h"
#include "lambert.h"
#include "light_sources.h"
#include "opengl.h"
#include "phong.h"
#include "shading_context.h"
#include "surface_coefficients.h"
#include "torrance_sparrow.h"

namespace spectral {

inline const char* localModelName(LocalModel m) {
  switch (m) {
    case LocalModel::Lambert: return "lambert";
    case LocalModel::Phong: return "phong";
    case LocalModel::BlinnPhong: return "blinn-phong";
    case LocalModel::Blinn: return "blinn";
    case LocalModel::OpenGL: return "opengl";
  }
  return "?";
}

// Every model of LocalModel is evaluated by localLightTerm.
inline bool localModelSupported(LocalModel) { return true; }

// The incident medium's index for the Fresnel term of `blinn` (the scene's space is air/vacuum).
inline constexpr float kAmbientMediumIndex = 1.0f;

// L_ambient (lecture) = k_a·E_a, or OpenGL's C_e + C_a with C_amb = E_a; the emission is added
// for every model (L_e of the material).
template <int N>
SampledSpectrum<N> localConstantTerm(const SurfaceCoefficients<N>& c, const SampledSpectrum<N>& Ea) {
  return c.emission + ambient(c.ka, Ea);
}

// {L_diffus + L_rspek} (OpenGL: {C_Ld + C_Ls}) for one light at ctx.L, before its factor. Zero
// when the light is behind the surface (N·L ≤ 0): neither diffuse nor specular light reaches the
// viewer's side.
template <int N>
SampledSpectrum<N> localLightTerm(LocalModel model, const SurfaceCoefficients<N>& c, const ShadingContext& ctx,
                                  const LightSpectra<N>& light) {
  const float cosTheta = ctx.NdotL();
  if (!(cosTheta > 0.0f)) return SampledSpectrum<N>(0.0f);
  const SampledSpectrum<N>& I = light.I;
  switch (model) {
    case LocalModel::Lambert: return lambert(c.kd, cosTheta, I);
    case LocalModel::Phong: return lambert(c.kd, cosTheta, I) + phongSpecular(c.ks, ctx.LdotR(), c.m, I);
    case LocalModel::BlinnPhong: return lambert(c.kd, cosTheta, I) + blinnPhongSpecular(c.ks, ctx.NdotH(), c.m, I);
    case LocalModel::Blinn: {
      SampledSpectrum<N> L = lambert(c.kd, cosTheta, I);
      if (torranceSparrowGeometry(ctx, c.distribution, c.roughness) > 0.0f) {
        const SampledSpectrum<N> F = facetFresnel(ctx.A.dot(ctx.H), kAmbientMediumIndex, c.n, c.k, c.conductor);
        L += torranceSparrowSpecular(c.ks, ctx, c.distribution, c.roughness, F, I);
      }
      return L;
    }
    case LocalModel::OpenGL: return openglLightDirect(c, ctx, light);
  }
  return SampledSpectrum<N>(0.0f);
}

// The same with one spectrum I_Lq for the light (OpenGL colours C_Ldiff = C_Lspek = I, C_Lamb = 0).
template <int N>
SampledSpectrum<N> localLightTerm(LocalModel model, const SurfaceCoefficients<N>& c, const ShadingContext& ctx,
                                  const SampledSpectrum<N>& I) {
  LightSpectra<N> l;
  l.I = l.glDiffuse = l.glSpecular = I;
  return localLightTerm(model, c, ctx, l);
}

// The per-light part that needs no visibility: OpenGL's C_La,j = k_a·C_Lamb,j; 0 for the others.
template <int N>
SampledSpectrum<N> localLightAmbient(LocalModel model, const SurfaceCoefficients<N>& c, const LightSpectra<N>& light) {
  if (model != LocalModel::OpenGL) return SampledSpectrum<N>(0.0f);
  return openglLightAmbient(c, light);
}

// Whether the model uses the lights' OpenGL colours.
inline bool usesOpenGLColors(LocalModel m) { return m == LocalModel::OpenGL; }

}  // namespace spectral
