// Scenes built in code for the tests and benchmarks: one place that knows how to make a camera,
// a material of each local model, a light of each type and the basic shapes, so that test and
// bench files state only what is particular to them. (Scene files are the users' way; these
// builders are for closed-form tests that need exact in-memory values.) Every vector is stored as
// given: the lights normalise their directions themselves, and the tests of that rely on it.
#pragma once
#include <Imath/ImathVec.h>

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "spectral/scene/scene.h"

namespace spectral::build {

// A camera at `position` looking at `lookAt` (up +y unless given), w × h pixels, vertical fov.
inline Camera camera(Vec3 position, Vec3 lookAt, int w, int h, float fovDeg = 40.0f, Vec3 up = {0, 1, 0}) {
  Camera c;
  c.position = position;
  c.lookAt = lookAt;
  c.up = up;
  c.fovDeg = fovDeg;
  c.width = w;
  c.height = h;
  return c;
}

// ---- materials ----
inline Material material(std::string name, LocalModel model, const Spectrum& kd, const Spectrum& ks = Spectrum::constant(0.0f),
                         float m = 1.0f) {
  Material mat;
  mat.name = std::move(name);
  mat.model = model;
  mat.kd = kd;
  mat.ks = ks;
  mat.m = m;
  return mat;
}
inline Material lambert(const Spectrum& kd, std::string name = "lambert") {
  return material(std::move(name), LambertModel{}, kd);
}
inline Material phong(const Spectrum& kd, const Spectrum& ks, float m, std::string name = "phong") {
  return material(std::move(name), PhongModel{}, kd, ks, m);
}
inline Material emitter(const Spectrum& e, std::string name = "emitter") {
  Material mat = lambert(Spectrum::constant(0.0f), std::move(name));
  mat.emission = e;
  return mat;
}
// A transmitting Lambert material without diffuse colour: index n, k_t, k_s (the global models).
inline Material glass(float n, float kt = 1.0f, float ks = 0.0f, std::string name = "glass") {
  Material mat = material(std::move(name), LambertModel{}, Spectrum::constant(0.0f), Spectrum::constant(ks));
  mat.ior = Ior::constant(n);
  mat.hasIor = true;
  mat.optics.setKt(Spectrum::constant(kt));
  return mat;
}

// ---- lights ----
inline Light light(LightParams params, const Spectrum& intensity, std::string name = "light") {
  Light l;
  l.name = std::move(name);
  l.intensity = intensity;
  l.params = std::move(params);
  return l;
}
inline Light ambientLight(const Spectrum& Ea, std::string name = "ambient") { return light(AmbientLight{}, Ea, std::move(name)); }
inline Light pointLight(Vec3 position, const Spectrum& I, std::array<float, 3> attenuation = {0, 0, 1},
                        std::string name = "point") {
  PointLight p;
  p.position = position;
  p.attenuation.c = attenuation;
  return light(p, I, std::move(name));
}
// `direction`: the direction the light travels.
inline Light directionalLight(Vec3 direction, const Spectrum& I, std::string name = "directional") {
  DirectionalLight d;
  d.direction = direction;
  return light(d, I, std::move(name));
}
inline Light spotLight(Vec3 position, Vec3 direction, float angleDeg, float exponent, const Spectrum& I,
                       std::array<float, 3> attenuation = {0, 0, 1}, std::string name = "spot") {
  SpotLight s;
  s.position = position;
  s.direction = direction;
  s.angleDeg = angleDeg;
  s.exponent = exponent;
  s.attenuation.c = attenuation;
  return light(s, I, std::move(name));
}
inline Light goniometricLight(Vec3 position, Vec3 direction, Vec3 reference, std::shared_ptr<const GoniometricTable> table,
                              const Spectrum& I = Spectrum::constant(1.0f), std::array<float, 3> attenuation = {0, 0, 1},
                              std::string name = "goniometric") {
  GoniometricLight g;
  g.position = position;
  g.direction = direction;
  g.reference = reference;
  g.table = std::move(table);
  g.attenuation.c = attenuation;
  return light(g, I, std::move(name));
}
// An area light of exitance M, `samples` points per shading point.
inline Light areaLight(std::variant<QuadEmitter, DiscEmitter> emitter, const Spectrum& M, int samples, bool twoSided,
                       std::string name) {
  AreaLight a;
  a.emitter = emitter;
  a.samples = samples;
  a.twoSided = twoSided;
  return light(a, M, std::move(name));
}
// A quad corner + u·edge1 + v·edge2 emitting towards edge1 × edge2 (both ways if two-sided).
inline Light quadAreaLight(Vec3 corner, Vec3 edge1, Vec3 edge2, const Spectrum& M, int samples, bool twoSided = false,
                           std::string name = "area") {
  return areaLight(QuadEmitter{corner, edge1, edge2}, M, samples, twoSided, std::move(name));
}
// A disc emitting towards `normal`.
inline Light discAreaLight(Vec3 center, Vec3 normal, float radius, const Spectrum& M, int samples, bool twoSided = false,
                           std::string name = "area") {
  return areaLight(DiscEmitter{center, normal, radius}, M, samples, twoSided, std::move(name));
}

// ---- shapes ----
inline Shape sphere(Vec3 center, float radius, int material, std::string name = "sphere") {
  Shape s;
  s.type = s.sourceType = ShapeType::Sphere;
  s.center = center;
  s.radius = radius;
  s.material = material;
  s.name = std::move(name);
  return s;
}
inline Shape plane(Vec3 point, Vec3 normal, int material, std::string name = "plane") {
  Shape s;
  s.type = s.sourceType = ShapeType::Plane;
  s.point = point;
  s.normal = normal;  // as given: the loader gives a unit normal, EmbreeScene normalises it too
  s.material = material;
  s.name = std::move(name);
  return s;
}
// corner + u·edge1 + v·edge2, facing edge1 × edge2.
inline Shape quad(Vec3 corner, Vec3 edge1, Vec3 edge2, int material, std::string name = "quad") {
  Shape s;
  s.type = s.sourceType = ShapeType::Quad;
  s.corner = corner;
  s.edge1 = edge1;
  s.edge2 = edge2;
  s.material = material;
  s.name = std::move(name);
  return s;
}

// A closed mesh from a convex polygon (counter-clockwise seen from +z, in the x-y plane)
// extruded from z0 to z1: side faces and both caps, all wound outwards.
inline Shape prism(const std::vector<std::array<float, 2>>& poly, float z0, float z1, int material, std::string name = "prism") {
  Shape s;
  s.type = s.sourceType = ShapeType::Mesh;
  s.material = material;
  s.name = std::move(name);
  const int n = static_cast<int>(poly.size());
  for (const auto& p : poly) s.positions.push_back({p[0], p[1], z0});
  for (const auto& p : poly) s.positions.push_back({p[0], p[1], z1});
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    // side quad (i, j) from z0 to z1, outward for a counter-clockwise polygon
    s.triangles.push_back({i, j, n + j});
    s.triangles.push_back({i, n + j, n + i});
  }
  for (int i = 1; i + 1 < n; ++i) {
    s.triangles.push_back({0, i + 1, i});          // cap at z0, facing −z
    s.triangles.push_back({n, n + i, n + i + 1});  // cap at z1, facing +z
  }
  return s;
}
// An axis-aligned box [lo, hi] as a closed mesh with outward normals.
inline Shape box(Vec3 lo, Vec3 hi, int material, std::string name = "box") {
  return prism({{lo.x, lo.y}, {hi.x, lo.y}, {hi.x, hi.y}, {lo.x, hi.y}}, lo.z, hi.z, material, std::move(name));
}

// Six quads facing into the cube [0, a]³ (bottom, top, back, front, left, right), of material m:
// the radiosity tests' furnaces and boxes.
inline void addInwardCube(Scene& s, int m, float a = 1.0f) {
  s.shapes.push_back(quad({0, 0, 0}, {0, 0, a}, {a, 0, 0}, m, "bottom"));
  s.shapes.push_back(quad({0, a, 0}, {a, 0, 0}, {0, 0, a}, m, "top"));
  s.shapes.push_back(quad({0, 0, 0}, {a, 0, 0}, {0, a, 0}, m, "back"));
  s.shapes.push_back(quad({0, 0, a}, {0, a, 0}, {a, 0, 0}, m, "front"));
  s.shapes.push_back(quad({0, 0, 0}, {0, a, 0}, {0, 0, a}, m, "left"));
  s.shapes.push_back(quad({a, 0, 0}, {0, 0, a}, {0, a, 0}, m, "right"));
}

// Adds a material and returns its index.
inline int addMaterial(Scene& s, Material m) {
  s.materials.push_back(std::move(m));
  return static_cast<int>(s.materials.size()) - 1;
}

// The plane y = 0 with a Lambert material of k_d (index 0), seen from (0, height, 0) straight
// down (up = +z) by a w × h camera; no lights.
inline Scene planeFromAbove(const Spectrum& kd, int w = 16, int h = 16, float height = 4.0f, float fovDeg = 60.0f) {
  Scene s;
  s.camera = camera({0, height, 0}, {0, 0, 0}, w, h, fovDeg, {0, 0, 1});
  s.materials = {lambert(kd, "plane")};
  s.shapes = {plane({0, 0, 0}, {0, 1, 0}, 0)};
  return s;
}

// The example scene of the scene-file documentation, built in code: a Phong sphere (a red
// table spectrum) on a diffuse plane, an ambient light and a 3200 K point light (scaled by
// `pointScale`), w × h, camera at (0, 1, −5) looking at (0, 1, 0). `floorModel` and the floor's
// k_a vary between the tests and benchmarks that use it.
inline Scene sphereOnPlane(int w, int h, float pointScale = 1.0f, LocalModel floorModel = LambertModel{},
                           float floorKa = 0.8f) {
  Scene s;
  s.camera = camera({0, 1, -5}, {0, 1, 0}, w, h, 40.0f);
  Material red = phong(Spectrum::table({400, 600, 700}, {0.1f, 0.2f, 0.5f}), Spectrum::constant(0.3f), 40, "red");
  red.ka = red.kd;
  Material floor = material("floor", floorModel, Spectrum::constant(0.8f));
  floor.ka = Spectrum::constant(floorKa);
  s.materials = {red, floor};
  s.lights = {ambientLight(Spectrum::constant(0.05f)), pointLight({2, 4, -3}, Spectrum::blackbody(3200).scaled(pointScale))};
  s.shapes = {sphere({0, 1, 0}, 1, 0), plane({0, 0, 0}, {0, 1, 0}, 1)};
  return s;
}

}  // namespace spectral::build
