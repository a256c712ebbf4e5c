// A textured coefficient (spectral/scene/surface_texture.h) at surface coordinates (u, v) and the
// sampled wavelengths. Image texels are reflectance spectra (lifted at load); bilinear filtering
// blends the four nearest texels' spectral values, which is the filtering of the spectra
// themselves (a blend of sigmoid coefficients would not be). Coordinates repeat.
#pragma once
#include <cmath>

#include "../core/sampled_spectrum.h"
#include "../core/wavelengths.h"
#include "../scene/surface_texture.h"

namespace spectral {

template <int N>
SampledSpectrum<N> texelSpectrum(const SigmoidPolynomial& p, const SampledWavelengths<N>& w) {
  SampledSpectrum<N> s;
  for (int i = 0; i < N; ++i) s[i] = p.eval(w.lambda[i]);
  return s;
}

// floor(x) mod n for any finite x.
inline int wrapIndex(double x, int n) {
  long long i = static_cast<long long>(std::floor(x)) % n;
  if (i < 0) i += n;
  return static_cast<int>(i);
}

template <int N>
SampledSpectrum<N> textureValue(const SurfaceTexture& t, float u, float v, const SampledWavelengths<N>& w) {
  double s = static_cast<double>(u) * t.scaleU, q = static_cast<double>(v) * t.scaleV;
  if (!std::isfinite(s)) s = 0.0;
  if (!std::isfinite(q)) q = 0.0;
  if (t.kind == SurfaceTexture::Kind::Checker) {
    const long long parity = static_cast<long long>(std::floor(s)) + static_cast<long long>(std::floor(q));
    return ((parity % 2) == 0 ? t.a : t.b).sample(w);
  }
  if (t.width < 1 || t.height < 1) return SampledSpectrum<N>(0.0f);
  s -= std::floor(s);
  q -= std::floor(q);
  // Texel centres at ((x + ½)/W, 1 − (y + ½)/H): row 0 is the top of the image (t = 1).
  const double fx = s * t.width - 0.5, fy = (1.0 - q) * t.height - 0.5;
  if (t.filter == SurfaceTexture::Filter::Nearest)
    return texelSpectrum(t.texel(wrapIndex(fx + 0.5, t.width), wrapIndex(fy + 0.5, t.height)), w);
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const float ax = static_cast<float>(fx - x0), ay = static_cast<float>(fy - y0);
  const int xa = wrapIndex(x0, t.width), xb = wrapIndex(x0 + 1.0, t.width);
  const int ya = wrapIndex(y0, t.height), yb = wrapIndex(y0 + 1.0, t.height);
  return texelSpectrum(t.texel(xa, ya), w) * ((1.0f - ax) * (1.0f - ay)) +
         texelSpectrum(t.texel(xb, ya), w) * (ax * (1.0f - ay)) + texelSpectrum(t.texel(xa, yb), w) * ((1.0f - ax) * ay) +
         texelSpectrum(t.texel(xb, yb), w) * (ax * ay);
}

}  // namespace spectral
