// A light of the scene (spectral/models/README.md, "Light sources"): its name, its spectrum, the
// OpenGL model's per-light colours, and the parameters of its type, one of the types below.
//
// Each light type is one struct in one header of this folder (with its .cpp for the scene-file
// keys, parser and `spectral info` text): its parameters, how many samples it gives a shading
// point, each sample's direction, distance and factor, and whether it can reach a point at all.
// Every place that must handle every type visits `LightParams`, so adding a type to the variant
// makes the compiler name each place that does not handle it yet (the steps: README.md there,
// "How to add a light type").
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "../../core/spectrum.h"
#include "ambient_light.h"
#include "area_light.h"
#include "directional_light.h"
#include "goniometric_light.h"
#include "point_light.h"
#include "spot_light.h"

namespace spectral {

using LightParams = std::variant<AmbientLight, PointLight, DirectionalLight, SpotLight, GoniometricLight, AreaLight>;

// The OpenGL model's per-light colours C_Lamb, C_Ldiff, C_Lspek (defaults: 0, I, I). Only
// materials with the `opengl` model use them; every other model sees I_Lq alone.
struct OpenGLLightColors {
  Spectrum ambient = Spectrum::constant(0.0f);
  std::optional<Spectrum> diffuse, specular;
};

struct Light {
  std::string name;                               // from the scene file, or "lights[i]"
  Spectrum intensity = Spectrum::constant(0.0f);  // I_Lq(λ); E_a(λ) for ambient, M(λ) for area
  OpenGLLightColors opengl;
  LightParams params;

  template <class T>
  bool is() const { return std::holds_alternative<T>(params); }
  template <class T>
  const T* as() const { return std::get_if<T>(&params); }
  template <class T>
  T* as() { return std::get_if<T>(&params); }
  template <class F>
  decltype(auto) visit(F&& f) const { return std::visit(std::forward<F>(f), params); }
};

// The scene-file name of the light's type ("point", "area", ...).
inline const char* lightTypeName(const Light& l) {
  return l.visit([](const auto& t) { return std::decay_t<decltype(t)>::kType; });
}

// Samples per shading point: 0 for ambient light (no direction: see ambient.h), 1 for point-like
// lights, the stratified grid for area lights.
inline int lightSampleCount(const Light& l) {
  return l.visit([](const auto& t) { return t.sampleCount(); });
}

// Sample k (0 ≤ k < lightSampleCount) of the light for the point P; (u0, u1) ∈ [0, 1)² jitter an
// extended light's sample inside its stratum and are ignored otherwise. False when the light has
// no direction towards P (ambient, P at the light's position); a sample that exists but carries
// nothing (outside a spot's cone, behind an area light) returns true with factor 0. What reaches
// P is then factor·I_Lq(λ) from the direction L, if nothing blocks the segment.
inline bool sampleLight(const Light& l, const Imath::V3f& P, int k, float u0, float u1, LightSample& s) {
  return l.visit([&](const auto& t) { return t.sample(P, k, u0, u1, s); });
}

// Whether the light can reach P at all, for a surface with unit normal N on the side the light
// must arrive from (a cheap test before any sample; samples still test N·L themselves).
inline bool lightCanReach(const Light& l, const Imath::V3f& P, const Imath::V3f& N) {
  return l.visit([&](const auto& t) { return t.canReach(P, N); });
}

// Whether the light has an extent: its samples are jittered in their strata (two sampler
// dimensions each), and its shadow segments stop just short of it (it has no geometry).
inline bool lightIsExtended(const Light& l) {
  return l.visit([](const auto& t) { return std::decay_t<decltype(t)>::kExtended; });
}

// Whether what it brings to a point falls with the point's distance (the cut-off can drop it).
inline bool lightFadesWithDistance(const Light& l) {
  return l.visit([](const auto& t) { return t.fadesWithDistance(); });
}

// The type's parameters for `spectral info` (", α = 30°, c_s = 2"; "" when there is nothing to say).
inline std::string describeLight(const Light& l) {
  return l.visit([](const auto& t) { return t.describe(); });
}

}  // namespace spectral
