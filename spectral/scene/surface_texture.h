// A material coefficient that varies over a surface (spectral/models/README.md, "Surface textures"): an image texture
// whose RGB texels are lifted once, at load, to smooth reflectance spectra (the sigmoid
// polynomials of spectral/color/rgb_to_spectrum.h), or a procedural checker of two spectra.
// Both are addressed by the surface's (u, v) coordinates (spectral/render/surface_uv.h); the
// evaluation is spectral/models/texture_lookup.h.
#pragma once
#include <string>
#include <vector>

#include "../core/spectrum.h"

namespace spectral {

struct SurfaceTexture {
  enum class Kind { Image, Checker };
  enum class Filter { Nearest, Bilinear };

  Kind kind = Kind::Checker;
  // (u, v) → texture coordinates: (u·scaleU, v·scaleV). Image: one copy of the image per unit
  // (repeated); checker: one square per unit, so `scale` checks per unit of u and of v.
  float scaleU = 1.0f, scaleV = 1.0f;

  // Image: texel (x, y), y = 0 the image's top row, at (s, t) = ((x + ½)/width, 1 − (y + ½)/height).
  int width = 0, height = 0;
  std::vector<SigmoidPolynomial> texels;  // reflectance S(c0·λ² + c1·λ + c2) per texel
  Filter filter = Filter::Bilinear;
  std::string path;        // the image file
  std::string colorSpace;  // the RGB space the texels were lifted from

  // Checker: `a` where floor(s) + floor(t) is even, `b` where it is odd.
  Spectrum a, b;

  const SigmoidPolynomial& texel(int x, int y) const { return texels[static_cast<size_t>(y) * width + x]; }
};

}  // namespace spectral
