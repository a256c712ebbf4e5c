// Small helpers that write POV-Ray SDL values: vectors, colours, matrices.
#pragma once
#include <Imath/ImathVec.h>
#include <fmt/format.h>
#include <string>

namespace spectral::compare::sdl {

inline std::string vec(const Imath::V3f& v) { return fmt::format("<{:.7g}, {:.7g}, {:.7g}>", v.x, v.y, v.z); }
inline std::string rgb(const Imath::V3d& c) { return fmt::format("rgb <{:.7g}, {:.7g}, {:.7g}>", c.x, c.y, c.z); }
inline std::string rgbt(const Imath::V3d& c, double t) {
  return fmt::format("rgbt <{:.7g}, {:.7g}, {:.7g}, {:.7g}>", c.x, c.y, c.z, t);
}
// POV-Ray's `matrix` for the map c ↦ c.x·a + c.y·b + c.z·n + t (row-vector convention).
inline std::string matrix(const Imath::V3f& a, const Imath::V3f& b, const Imath::V3f& n, const Imath::V3f& t) {
  return fmt::format("matrix <{:.7g}, {:.7g}, {:.7g}, {:.7g}, {:.7g}, {:.7g}, {:.7g}, {:.7g}, {:.7g}, {:.7g}, {:.7g}, {:.7g}>",
                     a.x, a.y, a.z, b.x, b.y, b.z, n.x, n.y, n.z, t.x, t.y, t.z);
}
inline double maxComponent(const Imath::V3d& c) { return std::max(c.x, std::max(c.y, c.z)); }

}  // namespace spectral::compare::sdl
