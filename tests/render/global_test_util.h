// Scenes built in code for the global models' tests: closed meshes (boxes, prisms) with outward
// normals, spheres, emissive quads, and direct calls of an integrator along a given ray.
#pragma once
#include <Imath/ImathVec.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "spectral/render/embree_scene.h"
#include "spectral/render/global_integrators.h"
#include "spectral/render/hall_integrator.h"
#include "spectral/render/whitted_integrator.h"
#include "spectral/scene/scene.h"

namespace gt {

using spectral::Vec3;

inline spectral::Scene baseScene(int w = 16, int h = 12) {
  spectral::Scene s;
  s.path = "global-test";
  s.camera.position = {0, 0, -5};
  s.camera.lookAt = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.width = w;
  s.camera.height = h;
  s.render.threshold = 0.0f;  // every branch of non-zero weight, for comparisons with closed forms
  return s;
}

inline int addMaterial(spectral::Scene& s, spectral::Material m) {
  s.materials.push_back(std::move(m));
  return static_cast<int>(s.materials.size()) - 1;
}

inline spectral::Material glass(float n, float kt = 1.0f, float ks = 0.0f) {
  spectral::Material m;
  m.name = "glass";
  m.model = spectral::LocalModel::Lambert;
  m.ks = spectral::Spectrum::constant(ks);
  m.ior = spectral::Ior::constant(n);
  m.hasIor = true;
  m.optics.setKt(spectral::Spectrum::constant(kt));
  return m;
}

inline spectral::Material emitter(const spectral::Spectrum& e) {
  spectral::Material m;
  m.name = "emitter";
  m.model = spectral::LocalModel::Lambert;
  m.emission = e;
  return m;
}

inline void addSphere(spectral::Scene& s, Vec3 c, float r, int material) {
  spectral::Shape sh;
  sh.type = spectral::ShapeType::Sphere;
  sh.center = c;
  sh.radius = r;
  sh.material = material;
  sh.name = "sphere";
  s.shapes.push_back(sh);
}

// A quad corner + u·e1 + v·e2 facing e1 × e2.
inline void addQuad(spectral::Scene& s, Vec3 corner, Vec3 e1, Vec3 e2, int material) {
  spectral::Shape sh;
  sh.type = spectral::ShapeType::Quad;
  sh.corner = corner;
  sh.edge1 = e1;
  sh.edge2 = e2;
  sh.material = material;
  sh.name = "quad";
  s.shapes.push_back(sh);
}

// A closed mesh from a convex polygon (counter-clockwise seen from +z, in the x-y plane)
// extruded from z0 to z1: side faces and both caps, all wound outwards.
inline void addPrism(spectral::Scene& s, const std::vector<std::array<float, 2>>& poly, float z0, float z1, int material) {
  spectral::Shape sh;
  sh.type = spectral::ShapeType::Mesh;
  sh.material = material;
  sh.name = "prism";
  const int n = static_cast<int>(poly.size());
  for (const auto& p : poly) sh.positions.push_back({p[0], p[1], z0});
  for (const auto& p : poly) sh.positions.push_back({p[0], p[1], z1});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    // side quad (i, j) from z0 to z1, outward for a counter-clockwise polygon
    sh.triangles.push_back({i, j, n + j});
    sh.triangles.push_back({i, n + j, n + i});
  }
  for (int i = 1; i + 1 < n; ++i) {
    sh.triangles.push_back({0, i + 1, i});              // cap at z0, facing −z
    sh.triangles.push_back({n, n + i, n + i + 1});      // cap at z1, facing +z
  }
  s.shapes.push_back(sh);
}

// An axis-aligned box [lo, hi] as a closed mesh with outward normals.
inline void addBox(spectral::Scene& s, Vec3 lo, Vec3 hi, int material) {
  addPrism(s, {{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}}, lo.z, hi.z, material);
}

inline spectral::Ray ray(Vec3 o, Vec3 d) {
  spectral::Ray r;
  r.origin = o;
  r.dir = d.normalized();
  return r;
}

// Li of one ray with a fresh sampler.
template <int N>
spectral::SampledSpectrum<N> li(const spectral::Integrator<N>& integ, const spectral::Ray& r,
                                const spectral::SampledWavelengths<N>& w, spectral::RayCounters* counters = nullptr) {
  spectral::Sampler smp(1, 0, 0, 0);
  spectral::RayCounters c;
  const auto L = integ.Li(r, w, smp, c);
  if (counters) *counters += c;
  return L;
}

}  // namespace gt
