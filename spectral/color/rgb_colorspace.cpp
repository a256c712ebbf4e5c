#include "rgb_colorspace.h"

#include <fmt/format.h>
#include <stdexcept>

namespace spectral {

Imath::V3d mul(const Imath::M33d& m, const Imath::V3d& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

Imath::V3d RgbColorSpace::toXyz(const Imath::V3d& rgb) const { return mul(rgbToXyz, rgb); }
Imath::V3d RgbColorSpace::fromXyz(const Imath::V3d& xyz) const { return mul(xyzToRgb, xyz); }

static Imath::V3d xyToXyz(Chromaticity c) { return {c.x / c.y, 1.0, (1.0 - c.x - c.y) / c.y}; }

RgbColorSpace makeColorSpace(std::string name, std::string ocioName, Chromaticity r, Chromaticity g,
                             Chromaticity b, Chromaticity white, std::string whiteName) {
  RgbColorSpace cs{std::move(name), std::move(ocioName), r, g, b, white, std::move(whiteName), {}, {}};
  const Imath::V3d pr = xyToXyz(r), pg = xyToXyz(g), pb = xyToXyz(b), w = xyToXyz(white);
  Imath::M33d p(pr.x, pg.x, pb.x, pr.y, pg.y, pb.y, pr.z, pg.z, pb.z);
  const Imath::V3d s = mul(p.inverse(), w);
  for (int row = 0; row < 3; ++row) {
    p[row][0] *= s.x;
    p[row][1] *= s.y;
    p[row][2] *= s.z;
  }
  cs.rgbToXyz = p;
  cs.xyzToRgb = p.inverse();
  return cs;
}

namespace {
// Primaries: ITU-R BT.709-6, ITU-R BT.2020-2, SMPTE EG 432-1 (P3-D65), SMPTE ST 2065-1 (AP0) and
// S-2014-004 (ACEScg, AP1). White: D65 (0.3127, 0.3290); ACES white (0.32168, 0.33767).
const std::vector<RgbColorSpace>& spaces() {
  static const std::vector<RgbColorSpace> all = [] {
    const Chromaticity d65{0.3127, 0.3290}, aces{0.32168, 0.33767};
    std::vector<RgbColorSpace> v;
    v.push_back(makeColorSpace("lin_rec709", "Linear Rec.709 (sRGB)", {0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06},
                               d65, "D65"));
    v.push_back(makeColorSpace("lin_rec2020", "Linear Rec.2020", {0.708, 0.292}, {0.170, 0.797},
                               {0.131, 0.046}, d65, "D65"));
    v.push_back(makeColorSpace("lin_p3d65", "Linear P3-D65", {0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060},
                               d65, "D65"));
    v.push_back(makeColorSpace("acescg", "ACEScg", {0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, aces,
                               "ACES"));
    v.push_back(makeColorSpace("aces2065_1", "ACES2065-1", {0.7347, 0.2653}, {0.0, 1.0}, {0.0001, -0.0770},
                               aces, "ACES"));
    return v;
  }();
  return all;
}
}  // namespace

const RgbColorSpace* findColorSpace(std::string_view name) {
  for (const auto& cs : spaces())
    if (cs.name == name) return &cs;
  return nullptr;
}

const RgbColorSpace* findColorSpaceOrAlias(std::string_view name) {
  if (const RgbColorSpace* cs = findColorSpace(name)) return cs;
  for (const auto& cs : spaces())
    if (cs.ocioName == name) return &cs;
  if (name == "srgb" || name == "rec709" || name == "linear_srgb") return &spaces()[0];
  return nullptr;
}

const RgbColorSpace& colorSpace(std::string_view name) {
  if (const auto* cs = findColorSpace(name)) return *cs;
  std::string list;
  for (const auto& n : colorSpaceNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument(fmt::format("unknown colour space '{}' (known: {})", name, list));
}

std::vector<std::string> colorSpaceNames() {
  std::vector<std::string> n;
  for (const auto& cs : spaces()) n.push_back(cs.name);
  return n;
}

}  // namespace spectral
