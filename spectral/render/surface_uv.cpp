#include "surface_uv.h"

#include <Imath/ImathMatrix.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace spectral {

Imath::V2f surfaceUV(const Shape& shape, const Hit& hit) {
  switch (shape.type) {
    case ShapeType::Sphere: {
      // Object space: undo the transform (rotation, uniform scale, translation).
      Imath::V3f d = hit.P - shape.center;
      const Imath::M44f inv = shape.transform.inverse();
      Imath::V3f o;
      inv.multDirMatrix(d, o);
      const float len = o.length();
      o = len > 0.0f ? o / len : Imath::V3f(0, 1, 0);
      constexpr float pi = std::numbers::pi_v<float>;
      float u = 0.5f + std::atan2(o.z, o.x) / (2.0f * pi);
      const float v = std::acos(std::clamp(o.y, -1.0f, 1.0f)) / pi;
      if (u >= 1.0f) u -= 1.0f;
      return {u, v};
    }
    case ShapeType::Plane: {
      const Imath::V3f n = shape.normal;
      Imath::V3f axis(1, 0, 0);
      if (std::fabs(n.dot(axis)) > 0.999f) axis = Imath::V3f(0, 0, 1);
      const Imath::V3f tu = (axis - axis.dot(n) * n).normalized();
      const Imath::V3f tv = tu.cross(n);
      const Imath::V3f d = hit.P - shape.point;
      return {d.dot(tu), d.dot(tv)};
    }
    case ShapeType::Quad: {
      // Solve d = u·e1 + v·e2 in the least-squares sense (exact on the quad's plane).
      const Imath::V3f d = hit.P - shape.corner, e1 = shape.edge1, e2 = shape.edge2;
      const double a = e1.dot(e1), b = e1.dot(e2), c = e2.dot(e2);
      const double p = d.dot(e1), q = d.dot(e2);
      const double det = a * c - b * b;
      if (!(det > 0.0)) return {0.0f, 0.0f};
      return {static_cast<float>((c * p - b * q) / det), static_cast<float>((a * q - b * p) / det)};
    }
    case ShapeType::Mesh: {
      if (shape.uvs.size() != shape.positions.size() || hit.prim < 0 ||
          static_cast<size_t>(hit.prim) >= shape.triangles.size())
        return {0.0f, 0.0f};
      const auto& t = shape.triangles[static_cast<size_t>(hit.prim)];
      const float w = 1.0f - hit.u - hit.v;
      return shape.uvs[t[0]] * w + shape.uvs[t[1]] * hit.u + shape.uvs[t[2]] * hit.v;
    }
  }
  return {0.0f, 0.0f};
}

}  // namespace spectral
