// What a point light brings to a point P (spectral/models/README.md, "Light sources"): the direction L
// towards the light, the distance r to it, and the geometric factor that scales I_Lq(λ) there:
//   isotropic point: f(r);  directional: f(∞) = 1;  spot: f(r)·cos^c_s(δ) for δ < α, else 0;
//   goniometric: f(r)·T(γ, C).
// A single-sample view of light_sources.h (which also samples area lights); kept for callers
// that want one incidence per light. Ambient and area lights have none here.
#pragma once
#include <Imath/ImathVec.h>

#include <optional>

#include "../scene/scene.h"
#include "light_sources.h"

namespace spectral {

struct LightIncidence {
  Imath::V3f L;     // unit, from P towards the light
  float distance;   // r; +∞ for a directional light
  float factor;     // f(r) times the light's directional law; 0: the light does not reach P
};

// nullopt for ambient and area lights and for a point exactly at the light's position.
inline std::optional<LightIncidence> lightIncidence(const Light& light, const Imath::V3f& P) {
  if (light.type == LightType::Ambient || light.type == LightType::Area) return std::nullopt;
  LightSample s;
  if (!sampleLight(light, P, 0, 0.5f, 0.5f, s)) return std::nullopt;
  return LightIncidence{s.L, s.distance, s.factor};
}

}  // namespace spectral
