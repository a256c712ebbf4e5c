// The vectors of spectral/models/README.md ("Vectors at a surface point") at one shading point: N, A, R, and
// per light L and H. Every local model takes its cosines from here, so the raster and radiosity
// paths build the same context and get the same answer as the ray tracer.
#pragma once
#include <Imath/ImathVec.h>

#include <algorithm>

#include "../core/vector_length.h"

namespace spectral {

// Reflection of a unit vector v (pointing away from the surface) about the unit normal n:
// R = 2·(n·v)·n − v.
inline Imath::V3f reflect(const Imath::V3f& v, const Imath::V3f& n) { return 2.0f * n.dot(v) * n - v; }

// H = (L + A)/|L + A|. For L = −A the half vector is undefined: the zero vector is returned, so
// that every cosine taken with it is 0.
inline Imath::V3f halfVector(const Imath::V3f& L, const Imath::V3f& A) {
  const Imath::V3f h = L + A;
  const float len = vectorLength(h);
  return len > 0.0f ? h / len : Imath::V3f(0.0f);
}

struct ShadingContext {
  Imath::V3f N{0, 0, 1};  // unit normal, on the viewer's side of the surface
  Imath::V3f A{0, 0, 1};  // unit, towards the viewer
  Imath::V3f R{0, 0, 1};  // reflection of A about N
  Imath::V3f L{0, 0, 1};  // unit, towards the current light

  // N and A must be unit vectors; L is set with withLight().
  static ShadingContext make(const Imath::V3f& N, const Imath::V3f& A) {
    ShadingContext c;
    c.N = N;
    c.A = A;
    c.R = reflect(A, N);
    return c;
  }
  ShadingContext withLight(const Imath::V3f& toLight) const {
    ShadingContext c = *this;
    c.L = toLight;
    return c;
  }
  // The half vector of L and A, computed when a model asks for it (Phong's models do not: a
  // square root and a division saved per light sample).
  Imath::V3f H() const { return halfVector(L, A); }

  float NdotL() const { return N.dot(L); }  // cos θ of Lambert's law (may be negative)
  float NdotA() const { return N.dot(A); }
  float LdotR() const { return L.dot(R); }  // cos γ of Phong 1975
  float NdotH() const { return N.dot(H()); }  // cos γ' of Blinn 1977
};

}  // namespace spectral
