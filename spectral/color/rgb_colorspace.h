// Linear RGB colour spaces defined by primaries and a white point (chromaticities xy).
#pragma once
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>
#include <string>
#include <string_view>
#include <vector>

namespace spectral {

struct Chromaticity {
  double x, y;
};

struct RgbColorSpace {
  std::string name;      // canonical id, e.g. "lin_rec709"
  std::string ocioName;  // the colour space's name in the shipped OCIO config
  Chromaticity r, g, b, white;
  std::string whiteName;  // illuminant whose spectrum defines the white ("D65", "ACES")
  // Row-vector convention is avoided: these act on column vectors, rgb = toRgb * xyz.
  Imath::M33d rgbToXyz, xyzToRgb;

  Imath::V3d toXyz(const Imath::V3d& rgb) const;
  Imath::V3d fromXyz(const Imath::V3d& xyz) const;
};

// Builds the normalised primary matrix (SMPTE RP 177): columns are the primaries' XYZ scaled so
// that RGB (1,1,1) maps to the white with Y = 1.
RgbColorSpace makeColorSpace(std::string name, std::string ocioName, Chromaticity r, Chromaticity g,
                             Chromaticity b, Chromaticity white, std::string whiteName);

// lin_rec709 (sRGB primaries, D65), lin_rec2020, lin_p3d65, acescg (AP1), aces2065_1 (AP0): the
// ids colorSpaceNames() lists, and the only names colorSpace and findColorSpace accept, so that the
// names a message offers are exactly the names accepted (the scene file, the command line).
const RgbColorSpace& colorSpace(std::string_view name);  // throws std::invalid_argument
const RgbColorSpace* findColorSpace(std::string_view name);
std::vector<std::string> colorSpaceNames();
// Also by OCIO name ("Linear Rec.709 (sRGB)") or alias (srgb, rec709, linear_srgb): for matching
// the colour spaces of an OCIO config to ours (spectral/io/color_pipeline.cpp).
const RgbColorSpace* findColorSpaceOrAlias(std::string_view name);

// 3×3 helpers on column vectors.
Imath::V3d mul(const Imath::M33d& m, const Imath::V3d& v);

}  // namespace spectral
