// What reaches a point P from light j (spectral/models/README.md, "Light sources"): the one
// interface every integrator (ray tracer, raster, radiosity) uses for every light type.
//
// A light gives lightSampleCount() samples per shading point (lights/light.h): 1 for point-like
// lights, the stratified grid for area lights, 0 for ambient light (which has no direction: see
// ambient.h). Each sample is a direction L towards the light, a distance r and one factor that
// scales the light's spectra there:
//   directional   1                              (f(∞) = 1)
//   point         f(r)
//   spot          f(r)·cos^c_s(δ) for δ < α, else 0     (spot.h)
//   goniometric   f(r)·T(γ, C)                   (goniometric.h)
//   area          cos θ_Q·ΔA / (π·r²)            (area_emitter.h; the spectrum is M(λ))
// with f(r) = 1/(c0·r² + c1·r + c2) (lights/attenuation.h). What reaches P is then
// factor·I_Lq(λ) from the direction L, if nothing blocks the segment (the integrator's shadow ray).
#pragma once
#include <algorithm>

#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "light_spectra.h"
#include "lights/light.h"

namespace spectral {

// The spectra the light brings at the sampled wavelengths: I_Lq(λ) (for an area light M(λ), for
// an ambient light E_a(λ)), and the OpenGL model's per-light colours when asked for.
template <int N>
LightSpectra<N> lightSpectra(const Light& l, const SampledWavelengths<N>& w, bool withOpenGL) {
  LightSpectra<N> s;
  s.I = l.intensity.sample(w);
  if (withOpenGL) {
    s.glAmbient = l.opengl.ambient.sample(w);
    s.glDiffuse = l.opengl.diffuse ? l.opengl.diffuse->sample(w) : s.I;
    s.glSpecular = l.opengl.specular ? l.opengl.specular->sample(w) : s.I;
  }
  return s;
}

// The largest value any of the light's spectra takes over the visible range: with a sample's
// factor it bounds what the light can bring to P (the cut-off test of the integrators).
inline float lightPeak(const Light& l) {
  float p = l.intensity.maxValue();
  p = std::max(p, l.opengl.ambient.maxValue());
  if (l.opengl.diffuse) p = std::max(p, l.opengl.diffuse->maxValue());
  if (l.opengl.specular) p = std::max(p, l.opengl.specular->maxValue());
  return p;
}

}  // namespace spectral
