// The specular transmission highlight L_tspek,j = k_t(λ)·cos^p(φ_j)·I_Lq,j as a term of the light
// loop (direct_lighting.h), cos φ_j = T(λ)·V_j, T the refracted viewing direction at each
// wavelength (no highlight on total reflection), V_j = L_j the direction towards the light on the
// far side (spectral/models/README.md, "Transmission highlight"). The loop's context has the
// normal turned to the far side. One copy for both paths: the ray tracer's local algorithm
// (local_transparency_integrator.cpp, with shadow rays) and the scan-line path
// (spectral/raster/raster_shading.h, every light visible).
#pragma once
#include "../core/sampled_spectrum.h"
#include "../models/light_sources.h"
#include "../models/refraction.h"
#include "../models/shading_context.h"
#include "../models/transmission_highlight.h"

namespace spectral {

template <int N>
struct TransmissionHighlightTerm {
  const SampledSpectrum<N>& kt;
  float p;
  const SampledSpectrum<N>& eta;  // n_view/n_far per wavelength
  SampledSpectrum<N> direct(const ShadingContext& lc, const LightSpectra<N>& l) const {
    const Imath::V3f Nv = -lc.N;
    SampledSpectrum<N> cosPhi(0.0f);
    Imath::V3f T(0.0f);
    for (int i = 0; i < N; ++i)
      cosPhi[i] = i > 0 && eta[i] == eta[i - 1] ? cosPhi[i - 1] : refract(lc.A, Nv, eta[i], T) ? T.dot(lc.L) : 0.0f;
    return transmissionHighlight(kt, cosPhi, p, l.I);
  }
  SampledSpectrum<N> unshadowed(const LightSpectra<N>&) const { return SampledSpectrum<N>(0.0f); }
  bool hasUnshadowed() const { return false; }
  bool wantsOpenGLColors() const { return false; }
};

}  // namespace spectral
