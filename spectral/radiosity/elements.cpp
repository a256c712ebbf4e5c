#include "elements.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "spectral/raster/tessellation.h"
#include "spectral/scene/json_locator.h"
#include "spectral/scene/physical_sources.h"
#include "spectral/scene/scene_error.h"

namespace spectral::radiosity {
namespace {

using V3 = Imath::V3f;

struct Builder {
  ElementMesh m;
  float minArea = 0.0f;

  int vertex(const V3& p) {
    m.positions.push_back(p);
    return static_cast<int>(m.positions.size()) - 1;
  }
  void triangle(int a, int b, int c, int shape, int light, int sides, bool occluder, const BinSpectrum& rho,
                const std::array<BinSpectrum, 2>& emit) {
    const V3 &pa = m.positions[static_cast<size_t>(a)], &pb = m.positions[static_cast<size_t>(b)],
             &pc = m.positions[static_cast<size_t>(c)];
    const V3 cr = (pb - pa).cross(pc - pa);
    const float area = 0.5f * cr.length();
    if (!(area > minArea) || !std::isfinite(area)) return;
    Element e;
    e.v = {a, b, c};
    e.normal = cr.normalized();
    e.centroid = (pa + pb + pc) / 3.0f;
    e.area = area;
    e.diameter = std::max({(pb - pa).length(), (pc - pb).length(), (pa - pc).length()});
    e.shape = shape;
    e.light = light;
    e.sides = sides;
    e.occluder = occluder;
    m.elements.push_back(e);
    m.rho.push_back(rho);
    m.emit.push_back(emit);
    if (m.elements.size() > kMaxElements)
      throw std::invalid_argument(fmt::format("radiosity: more than {} elements; raise render.radiosity.max_edge or lower elements",
                                              kMaxElements));
  }
  // A parallelogram corner + s·e1 + t·e2 as an n1 × n2 grid, two triangles per cell.
  void grid(const V3& corner, const V3& e1, const V3& e2, int n1, int n2, int shape, int light, int sides, bool occluder,
            const BinSpectrum& rho, const std::array<BinSpectrum, 2>& emit) {
    std::vector<int> ids(static_cast<size_t>((n1 + 1) * (n2 + 1)));
    for (int j = 0; j <= n2; ++j)
      for (int i = 0; i <= n1; ++i)
        ids[static_cast<size_t>(j * (n1 + 1) + i)] =
            vertex(corner + (static_cast<float>(i) / n1) * e1 + (static_cast<float>(j) / n2) * e2);
    for (int j = 0; j < n2; ++j)
      for (int i = 0; i < n1; ++i) {
        const int a = ids[static_cast<size_t>(j * (n1 + 1) + i)], b = ids[static_cast<size_t>(j * (n1 + 1) + i + 1)],
                  c = ids[static_cast<size_t>((j + 1) * (n1 + 1) + i + 1)], d = ids[static_cast<size_t>((j + 1) * (n1 + 1) + i)];
        triangle(a, b, c, shape, light, sides, occluder, rho, emit);
        triangle(a, c, d, shape, light, sides, occluder, rho, emit);
      }
  }
};

int cells(float length, float h) {
  if (!(h > 0.0f)) return 1;
  return std::clamp(static_cast<int>(std::ceil(length / h - 1e-4f)), 1, 4096);
}

}  // namespace

void checkPhysicalMaterials(const Scene& scene) {
  std::vector<bool> used(scene.materials.size(), false);
  for (const Shape& s : scene.shapes) used[static_cast<size_t>(s.material)] = true;
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    if (!used[i]) continue;
    const Material& m = scene.materials[i];
    const float peak = m.kd.maxValue();
    if (peak <= 1.0f) continue;
    const std::string pointer = "/materials/" + m.name + "/kd";
    const std::string message = fmt::format(
        "material '{}': k_d is the diffuse reflectance ρ(λ) for render.algorithm \"{}\" and must be ≤ 1 at every wavelength; "
        "found a maximum of {}",
        m.name, globalAlgorithmName(scene.render.algorithm), peak);
    TextPosition at;
    std::ifstream in(scene.path, std::ios::binary);
    if (in) {
      std::stringstream ss;
      ss << in.rdbuf();
      const std::string text = ss.str();
      try {
        at = JsonLocator(text).locate(pointer).position;
      } catch (const std::exception&) {
      }
    }
    throw SceneError(scene.path.empty() ? "scene" : scene.path, at.line, at.column, pointer, message);
  }
}

namespace {
ElementMesh buildWith(const Scene& scene, const RadiositySettings& settings, float forcedEdge);
}  // namespace

ElementMesh buildElements(const Scene& scene, const RadiositySettings& settings) {
  checkPhysicalMaterials(scene);
  ElementMesh m = buildWith(scene, settings, 0.0f);
  // A target count: the first h counts the triangles of a subdivided mesh only roughly (their
  // longest edge is a diagonal); h is corrected by √(count / target) up to three times, until
  // the count is within 0.75–1.33 × the target (unless max_edge bounds h).
  for (int pass = 0; pass < 3 && settings.elements > 0; ++pass) {
    const double ratio = static_cast<double>(m.elements.size()) / settings.elements;
    if (ratio > 0.75 && ratio < 1.33) break;
    const float h = m.maxEdge * static_cast<float>(std::sqrt(ratio));
    if (settings.maxEdge > 0.0f && h > settings.maxEdge) break;
    m = buildWith(scene, settings, h);
  }
  return m;
}

namespace {
ElementMesh buildWith(const Scene& scene, const RadiositySettings& settings, float forcedEdge) {
  const std::vector<int> standIn = areaLightStandIns(scene);
  std::vector<int> lightOfShape(scene.shapes.size(), -1);
  for (size_t l = 0; l < standIn.size(); ++l)
    if (standIn[l] >= 0) lightOfShape[static_cast<size_t>(standIn[l])] = static_cast<int>(l);

  TessellationOptions topt = scene.render.raster.tessellation;
  topt.quad = 1;
  topt.normals = VertexNormalWeighting::Face;
  const RasterMesh rm = tessellate(scene, topt);

  // The patches' total area and longest edge, for h.
  double totalArea = 0.0;
  float longest = 0.0f, extent = 0.0f;
  for (const Shape& s : scene.shapes)
    if (s.type == ShapeType::Quad) {
      totalArea += s.edge1.cross(s.edge2).length();
      longest = std::max({longest, s.edge1.length(), s.edge2.length()});
    }
  std::vector<float> shapeLongest(scene.shapes.size(), 0.0f);
  for (size_t t = 0; t < rm.triangles.size(); ++t) {
    const auto sh = static_cast<size_t>(rm.triangleShape[t]);
    if (scene.shapes[sh].type == ShapeType::Quad) continue;
    const auto& tri = rm.triangles[t];
    const V3 &a = rm.positions[static_cast<size_t>(tri[0])], &b = rm.positions[static_cast<size_t>(tri[1])],
             &c = rm.positions[static_cast<size_t>(tri[2])];
    totalArea += 0.5 * (b - a).cross(c - a).length();
    const float e = std::max({(b - a).length(), (c - b).length(), (a - c).length()});
    shapeLongest[sh] = std::max(shapeLongest[sh], e);
    longest = std::max(longest, e);
  }
  for (const V3& p : rm.positions) extent = std::max({extent, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  for (const Shape& s : scene.shapes)
    if (s.type == ShapeType::Quad) extent = std::max({extent, std::fabs(s.corner.x), std::fabs(s.corner.y), std::fabs(s.corner.z)});

  float h = settings.maxEdge;
  if (settings.elements > 0 && totalArea > 0.0) {
    const auto fromCount = static_cast<float>(std::sqrt(2.0 * totalArea / settings.elements));
    h = h > 0.0f ? std::min(h, fromCount) : fromCount;
  }
  if (!(h > 0.0f)) h = longest / 8.0f;
  if (forcedEdge > 0.0f) h = forcedEdge;

  Builder b;
  b.m.maxEdge = h;
  b.minArea = 1e-14f * std::max(extent * extent, 1e-30f);

  auto emitOf = [&](int shapeIndex, const V3& frontNormal) {
    std::array<BinSpectrum, 2> e{};
    const int l = lightOfShape[static_cast<size_t>(shapeIndex)];
    if (l >= 0) {
      const Light& light = scene.lights[static_cast<size_t>(l)];
      const AreaLight& a = *light.as<AreaLight>();
      const BinSpectrum M = binMeans(light.intensity);
      const bool front = a.normal().dot(frontNormal) >= 0.0f;
      if (a.twoSided || front) e[0] = M;
      if (a.twoSided || !front) e[1] = M;
      return e;
    }
    const Material& mat = scene.materials[static_cast<size_t>(scene.shapes[static_cast<size_t>(shapeIndex)].material)];
    BinSpectrum L = binMeans(mat.emission);
    for (float& v : L) v *= std::numbers::pi_v<float>;
    e[0] = L;
    return e;
  };
  std::vector<BinSpectrum> rhoOf(scene.materials.size());
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    rhoOf[i] = binMeans(scene.materials[i].kd);
    for (float& v : rhoOf[i]) v = std::clamp(v, 0.0f, 1.0f);
  }

  // Quads.
  for (size_t si = 0; si < scene.shapes.size(); ++si) {
    const Shape& s = scene.shapes[si];
    if (s.type != ShapeType::Quad) continue;
    const V3 n = s.edge1.cross(s.edge2).normalized();
    b.grid(s.corner, s.edge1, s.edge2, cells(s.edge1.length(), h), cells(s.edge2.length(), h), static_cast<int>(si),
           lightOfShape[si], 2, true, rhoOf[static_cast<size_t>(s.material)], emitOf(static_cast<int>(si), n));
  }
  // The tessellation's triangles, subdivided n² each; shared vertices stay shared.
  std::map<std::tuple<int, int, int>, int> edgePoint;  // (lower vertex, upper vertex, step from the lower)
  std::vector<int> corner(rm.positions.size(), -1);
  auto cornerId = [&](int v) {
    int& id = corner[static_cast<size_t>(v)];
    if (id < 0) id = b.vertex(rm.positions[static_cast<size_t>(v)]);
    return id;
  };
  for (size_t t = 0; t < rm.triangles.size(); ++t) {
    const auto si = static_cast<size_t>(rm.triangleShape[t]);
    const Shape& s = scene.shapes[si];
    if (s.type == ShapeType::Quad) continue;
    const int n = std::min(cells(shapeLongest[si], h), 256);
    const auto& tri = rm.triangles[t];
    const int sides = (s.sourceType == ShapeType::Sphere || s.box) ? 1 : 2;
    const V3 fn = rm.faceNormals[t];
    const auto emit = emitOf(static_cast<int>(si), fn);
    const BinSpectrum& rho = rhoOf[static_cast<size_t>(s.material)];
    // Lattice point (i, j), i + j ≤ n: a + (b − a)·i/n + (c − a)·j/n.
    std::vector<int> ids(static_cast<size_t>((n + 1) * (n + 1)), -1);
    auto at = [&](int i, int j) -> int {
      int& id = ids[static_cast<size_t>(j * (n + 1) + i)];
      if (id >= 0) return id;
      const int k = n - i - j;  // weight of a
      // Corners and edges are keyed by the tessellation's vertices so neighbours share them.
      if (i == n) return id = cornerId(tri[1]);
      if (j == n) return id = cornerId(tri[2]);
      if (k == n) return id = cornerId(tri[0]);
      auto onEdge = [&](int va, int vb, int stepFromA) {
        const int lo = std::min(va, vb), hi = std::max(va, vb);
        const int step = va == lo ? stepFromA : n - stepFromA;
        auto [it, fresh] = edgePoint.try_emplace({lo, hi, step}, -1);
        if (fresh) {
          const V3& pl = rm.positions[static_cast<size_t>(lo)];
          const V3& ph = rm.positions[static_cast<size_t>(hi)];
          it->second = b.vertex(pl + (static_cast<float>(step) / n) * (ph - pl));
        }
        return it->second;
      };
      if (j == 0) return id = onEdge(tri[0], tri[1], i);
      if (i == 0) return id = onEdge(tri[0], tri[2], j);
      if (k == 0) return id = onEdge(tri[1], tri[2], j);
      const V3& pa = rm.positions[static_cast<size_t>(tri[0])];
      const V3& pb = rm.positions[static_cast<size_t>(tri[1])];
      const V3& pc = rm.positions[static_cast<size_t>(tri[2])];
      return id = b.vertex(pa + (static_cast<float>(i) / n) * (pb - pa) + (static_cast<float>(j) / n) * (pc - pa));
    };
    for (int j = 0; j < n; ++j)
      for (int i = 0; i + j < n; ++i) {
        b.triangle(at(i, j), at(i + 1, j), at(i, j + 1), static_cast<int>(si), lightOfShape[si], sides, true, rho, emit);
        if (i + j < n - 1)
          b.triangle(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), static_cast<int>(si), lightOfShape[si], sides, true, rho, emit);
      }
  }
  // Area lights without a stand-in: their own emitting elements, blocking nothing.
  const BinSpectrum black{};
  for (size_t l = 0; l < scene.lights.size(); ++l) {
    const AreaLight* a = scene.lights[l].as<AreaLight>();
    if (!a || standIn[l] >= 0) continue;
    const BinSpectrum M = binMeans(scene.lights[l].intensity);
    std::array<BinSpectrum, 2> emit{};
    emit[0] = M;
    if (a->twoSided) emit[1] = M;
    const int sides = a->twoSided ? 2 : 1;
    if (const auto* q = std::get_if<QuadEmitter>(&a->emitter)) {
      b.grid(q->corner, q->edge1, q->edge2, cells(q->edge1.length(), h), cells(q->edge2.length(), h), -1, static_cast<int>(l), sides,
             false, black, emit);
    } else {
      const auto& d = std::get<DiscEmitter>(a->emitter);
      V3 t1, t2;
      orthonormalBasis(d.normal(), t1, t2);
      constexpr int kSegments = 48;
      const int c = b.vertex(d.position);
      std::vector<int> rim;
      for (int k = 0; k < kSegments; ++k) {
        const float phi = 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / kSegments;
        rim.push_back(b.vertex(d.position + d.radius * (std::cos(phi) * t1 + std::sin(phi) * t2)));
      }
      // Counter-clockwise about the normal when t1 × t2 = n.
      const bool ccw = t1.cross(t2).dot(d.normal()) > 0.0f;
      for (int k = 0; k < kSegments; ++k) {
        const int p = rim[static_cast<size_t>(k)], q = rim[static_cast<size_t>((k + 1) % kSegments)];
        if (ccw)
          b.triangle(c, p, q, -1, static_cast<int>(l), sides, false, black, emit);
        else
          b.triangle(c, q, p, -1, static_cast<int>(l), sides, false, black, emit);
      }
    }
  }
  if (b.m.elements.empty())
    throw std::invalid_argument(fmt::format("{}: radiosity: the scene has no surface to solve on", scene.path.empty() ? "scene" : scene.path));
  return std::move(b.m);
}
}  // namespace

}  // namespace spectral::radiosity
