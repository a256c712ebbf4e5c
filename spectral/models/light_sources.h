// What reaches a point P from light j (spectral/models/README.md, "Light sources"): the one interface every
// integrator (ray tracer, raster, radiosity) uses for every light type.
//
// A light gives lightSampleCount() samples per shading point: 1 for point-like lights, the
// stratified grid for area lights, 0 for ambient light (which has no direction: see ambient.h).
// Each sample is a direction L towards the light, a distance r and one factor that scales the
// light's spectra there:
//   directional   1                              (f(∞) = 1)
//   point         f(r)
//   spot          f(r)·cos^c_s(δ) for δ < α, else 0     (spot.h)
//   goniometric   f(r)·T(γ, C)                   (goniometric.h)
//   area          cos θ_Q·ΔA / (π·r²)            (area_light.h; the spectrum is M(λ))
// with f(r) = 1/(c0·r² + c1·r + c2) (Light::attenuationAt). What reaches P is then
// factor·I_Lq(λ) from the direction L, if nothing blocks the segment (the integrator's shadow ray).
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "../scene/scene.h"
#include "area_light.h"
#include "goniometric.h"
#include "spot.h"

namespace spectral {

struct LightSample {
  Imath::V3f L{0, 0, 1};  // unit, from P towards the light (sample)
  float distance = 0.0f;  // r; +∞ for a directional light
  float factor = 0.0f;    // scales the light's spectra at P; 0: nothing of it reaches P this way
};

inline bool isAmbient(const Light& l) { return l.type == LightType::Ambient; }

inline int lightSampleCount(const Light& l) {
  if (l.type == LightType::Ambient) return 0;
  if (l.type == LightType::Area) return areaLightGrid(l.samples).count();
  return 1;
}

// Sample k (0 ≤ k < lightSampleCount) of the light for the point P; (u0, u1) ∈ [0, 1)² jitter an
// area light's sample inside its stratum and are ignored otherwise. Returns false when the
// light has no direction towards P (ambient, P at the light's position); a sample that exists but
// carries nothing (outside a spot's cone, behind an area light) returns true with factor 0.
inline bool sampleLight(const Light& l, const Imath::V3f& P, int k, float u0, float u1, LightSample& s) {
  switch (l.type) {
    case LightType::Ambient: return false;
    case LightType::Directional: {
      const float len = l.direction.length();
      if (!(len > 0.0f)) return false;
      s.L = -l.direction / len;
      s.distance = std::numeric_limits<float>::infinity();
      s.factor = 1.0f;
      return true;
    }
    case LightType::Point:
    case LightType::Spot:
    case LightType::Goniometric: {
      const Imath::V3f d = l.position - P;
      const float r = d.length();
      if (!(r > 0.0f) || !std::isfinite(r)) return false;
      s.L = d / r;
      s.distance = r;
      s.factor = l.attenuationAt(r);
      if (l.type == LightType::Spot) {
        const float axisLen = l.direction.length();
        const float cosDelta = axisLen > 0.0f ? (-s.L).dot(l.direction / axisLen) : -1.0f;
        s.factor *= spotFactor(cosDelta, cosOfDegrees(l.spotAngleDeg), l.spotExponent);
      } else if (l.type == LightType::Goniometric) {
        if (!l.goniometric) {
          s.factor = 0.0f;
          return true;
        }
        float gamma = 0.0f, c = 0.0f;
        goniometricAngles(-s.L, l.direction, l.reference, gamma, c);
        s.factor *= goniometricValue(*l.goniometric, gamma, c);
      }
      return true;
    }
    case LightType::Area: {
      const AreaLightGrid g = areaLightGrid(l.samples);
      const Imath::V3f Q = areaLightPoint(l, g, k, u0, u1);
      const Imath::V3f d = Q - P;
      const float r2 = d.length2();
      if (!(r2 > 0.0f) || !std::isfinite(r2)) return false;
      const float r = std::sqrt(r2);
      s.L = d / r;
      s.distance = r;
      float cosQ = -s.L.dot(areaLightNormal(l));
      if (l.twoSided) cosQ = std::fabs(cosQ);
      const float dA = areaLightArea(l) / static_cast<float>(g.count());
      s.factor = cosQ > 0.0f ? cosQ * dA / (std::numbers::pi_v<float> * r2) : 0.0f;
      return true;
    }
  }
  return false;
}

// Whether the light can reach P at all, for a surface with unit normal N on the side the light
// must arrive from (a cheap test before any sample; samples still test N·L themselves).
inline bool lightCanReach(const Light& l, const Imath::V3f& P, const Imath::V3f& N) {
  if (l.type == LightType::Area) return areaLightCanReach(l, P, N);
  return l.type != LightType::Ambient;
}

// The spectra a light brings at the sampled wavelengths: I_Lq(λ) (for an area light M(λ), for
// an ambient light E_a(λ)), and the OpenGL model's per-light colours when asked for.
template <int N>
struct LightSpectra {
  SampledSpectrum<N> I, glAmbient, glDiffuse, glSpecular;

  static LightSpectra at(const Light& l, const SampledWavelengths<N>& w, bool withOpenGL) {
    LightSpectra s;
    s.I = l.intensity.sample(w);
    if (withOpenGL) {
      s.glAmbient = l.glAmbient.sample(w);
      s.glDiffuse = l.glDiffuse ? l.glDiffuse->sample(w) : s.I;
      s.glSpecular = l.glSpecular ? l.glSpecular->sample(w) : s.I;
    }
    return s;
  }
};

// The largest value any of the light's spectra takes over the visible range: with a sample's
// factor it bounds what the light can bring to P (the cut-off test of the integrators).
inline float lightPeak(const Light& l) {
  float p = l.intensity.maxValue();
  p = std::max(p, l.glAmbient.maxValue());
  if (l.glDiffuse) p = std::max(p, l.glDiffuse->maxValue());
  if (l.glSpecular) p = std::max(p, l.glSpecular->maxValue());
  return p;
}

}  // namespace spectral
