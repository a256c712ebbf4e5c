#include "physical_sources.h"

#include <algorithm>
#include <array>

namespace spectral {
namespace {

using Corners = std::array<Vec3, 4>;

bool sameCorners(const Corners& a, const Corners& b, float tolerance) {
  // Every corner of a has a corner of b within the tolerance, and the match is one-to-one.
  std::array<bool, 4> used{};
  for (const Vec3& p : a) {
    bool found = false;
    for (int j = 0; j < 4 && !found; ++j)
      if (!used[j] && (p - b[j]).length() <= tolerance) used[j] = found = true;
    if (!found) return false;
  }
  return true;
}

// The four corners of a quad shape, or of a mesh of two triangles over four vertices.
bool shapeCorners(const Shape& s, Corners& c) {
  if (s.type == ShapeType::Quad) {
    c = {s.corner, s.corner + s.edge1, s.corner + s.edge1 + s.edge2, s.corner + s.edge2};
    return true;
  }
  if (s.type == ShapeType::Mesh && s.positions.size() == 4 && s.triangles.size() == 2) {
    std::copy(s.positions.begin(), s.positions.end(), c.begin());
    return true;
  }
  return false;
}

}  // namespace

std::vector<int> areaLightStandIns(const Scene& scene) {
  std::vector<int> standIn(scene.lights.size(), -1);
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const AreaLight* a = scene.lights[i].as<AreaLight>();
    const QuadEmitter* q = a ? std::get_if<QuadEmitter>(&a->emitter) : nullptr;
    if (!q) continue;
    const Corners light = {q->corner, q->corner + q->edge1, q->corner + q->edge1 + q->edge2, q->corner + q->edge2};
    const float tolerance = 1e-4f * (q->edge1 + q->edge2).length();
    for (size_t k = 0; k < scene.shapes.size(); ++k) {
      Corners c;
      if (shapeCorners(scene.shapes[k], c) && sameCorners(c, light, tolerance)) {
        standIn[i] = static_cast<int>(k);
        break;
      }
    }
  }
  return standIn;
}

}  // namespace spectral
