#include "path_emitters.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../models/area_emitter.h"
#include "../scene/physical_sources.h"

namespace spectral {
namespace {

float triangleArea(const Shape& s, size_t t) {
  const auto& tri = s.triangles[t];
  return 0.5f * (s.positions[tri[1]] - s.positions[tri[0]]).cross(s.positions[tri[2]] - s.positions[tri[0]]).length();
}

// The triangle's front normal as the intersector reports it (embree_scene.cpp): the winding,
// turned to agree with the interpolated vertex normals when the mesh has them.
Imath::V3f triangleFront(const Shape& s, size_t t, float b0, float b1, float b2) {
  const auto& tri = s.triangles[t];
  Imath::V3f ng = (s.positions[tri[1]] - s.positions[tri[0]]).cross(s.positions[tri[2]] - s.positions[tri[0]]);
  const float len = ng.length();
  ng = len > 0.0f ? ng / len : Imath::V3f(0, 0, 1);
  if (!s.normals.empty()) {
    const Imath::V3f n = b0 * s.normals[tri[0]] + b1 * s.normals[tri[1]] + b2 * s.normals[tri[2]];
    if (n.length() > 0.0f && std::isfinite(n.length()) && n.dot(ng) < 0.0f) ng = -ng;
  }
  return ng;
}

}  // namespace

PathEmitters::PathEmitters(const Scene& scene) : scene_(scene), byShape_(scene.shapes.size(), -1) {
  const std::vector<int> standIn = areaLightStandIns(scene);
  std::vector<bool> isStandIn(scene.shapes.size(), false);
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const AreaLight* a = scene.lights[i].as<AreaLight>();
    if (!a) continue;
    PathEmitter e;
    e.kind = PathEmitter::Kind::AreaLight;
    e.light = static_cast<int>(i);
    e.shape = standIn[i];
    e.spectrum = &scene.lights[i].intensity;
    e.scale = std::numbers::inv_pi_v<float>;
    e.twoSided = a->twoSided;
    e.area = a->area();
    if (!(e.area > 0.0f) || !std::isfinite(e.area)) continue;  // a degenerate light has no radiance to give
    if (e.shape >= 0) {
      isStandIn[static_cast<size_t>(e.shape)] = true;
      byShape_[static_cast<size_t>(e.shape)] = static_cast<int>(emitters_.size());
    }
    emitters_.push_back(std::move(e));
  }
  for (size_t k = 0; k < scene.shapes.size(); ++k) {
    const Shape& s = scene.shapes[k];
    const Material& m = scene.materials[static_cast<size_t>(s.material)];
    if (isStandIn[k] || !(m.emission.maxValue() > 0.0f)) continue;
    PathEmitter e;
    e.shape = static_cast<int>(k);
    e.spectrum = &m.emission;
    switch (s.type) {
      case ShapeType::Quad:
        e.kind = PathEmitter::Kind::Quad;
        e.area = s.edge1.cross(s.edge2).length();
        break;
      case ShapeType::Sphere:
        e.kind = PathEmitter::Kind::Sphere;
        e.area = 4.0f * std::numbers::pi_v<float> * s.radius * s.radius;
        break;
      case ShapeType::Plane: e.kind = PathEmitter::Kind::Plane; break;
      case ShapeType::Mesh: {
        e.kind = PathEmitter::Kind::Mesh;
        double sum = 0.0;
        std::vector<double> acc;
        for (size_t t = 0; t < s.triangles.size(); ++t) acc.push_back(sum += triangleArea(s, t));
        e.area = static_cast<float>(sum);
        for (double a : acc) e.cdf.push_back(sum > 0.0 ? static_cast<float>(a / sum) : 0.0f);
        break;
      }
    }
    if (!std::isfinite(e.area)) e.area = 0.0f;
    byShape_[k] = static_cast<int>(emitters_.size());
    emitters_.push_back(std::move(e));
  }
}

Imath::V3f PathEmitters::frontNormal(int e, const Imath::V3f& Ng) const {
  const PathEmitter& em = emitters_[static_cast<size_t>(e)];
  if (em.kind == PathEmitter::Kind::AreaLight) return scene_.lights[static_cast<size_t>(em.light)].as<AreaLight>()->normal();
  return Ng;
}

void PathEmitters::sample(int e, float u0, float u1, float u2, Imath::V3f& Q, Imath::V3f& n) const {
  const PathEmitter& em = emitters_[static_cast<size_t>(e)];
  switch (em.kind) {
    case PathEmitter::Kind::AreaLight: {
      const AreaLight& a = *scene_.lights[static_cast<size_t>(em.light)].as<AreaLight>();
      Q = a.withEmitter([&](const auto& x) { return x.point(u0, u1); });  // both maps keep area
      n = a.normal();
      return;
    }
    case PathEmitter::Kind::Quad: {
      const Shape& s = scene_.shapes[static_cast<size_t>(em.shape)];
      Q = s.corner + u0 * s.edge1 + u1 * s.edge2;
      n = s.edge1.cross(s.edge2).normalized();
      return;
    }
    case PathEmitter::Kind::Sphere: {
      const Shape& s = scene_.shapes[static_cast<size_t>(em.shape)];
      const float z = 1.0f - 2.0f * u0;
      const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
      const float phi = 2.0f * std::numbers::pi_v<float> * u1;
      n = Imath::V3f(r * std::cos(phi), r * std::sin(phi), z);
      Q = s.center + s.radius * n;
      return;
    }
    case PathEmitter::Kind::Mesh: {
      const Shape& s = scene_.shapes[static_cast<size_t>(em.shape)];
      const auto it = std::upper_bound(em.cdf.begin(), em.cdf.end(), u2);
      const size_t t = std::min(static_cast<size_t>(it - em.cdf.begin()), em.cdf.size() - 1);
      const float su = std::sqrt(u0);
      const float b0 = 1.0f - su, b1 = u1 * su, b2 = 1.0f - b0 - b1;
      const auto& tri = s.triangles[t];
      Q = b0 * s.positions[tri[0]] + b1 * s.positions[tri[1]] + b2 * s.positions[tri[2]];
      n = triangleFront(s, t, b0, b1, b2);
      return;
    }
    case PathEmitter::Kind::Plane: break;
  }
  Q = Imath::V3f(0.0f);
  n = Imath::V3f(0, 0, 1);
}

}  // namespace spectral
