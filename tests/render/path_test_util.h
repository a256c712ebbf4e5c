// The path tracer's tests (path_*_test.cpp): the furnace enclosure, rendering with the per-pixel
// standard errors, and pooled statistics over an image.
#pragma once
#include <cmath>
#include <memory>
#include <vector>

#include "spectral/io/film.h"
#include "spectral/render/path_pixel_error.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene.h"
#include "tests/support/scene_builder.h"

namespace spectral::test {

// The closed cube [−1, 1]³ of six quads facing inwards, all of material 0 (reflectance kd,
// emission Le from the front, i.e. into the cube), seen from its centre by a w × h camera.
inline Scene furnace(const Spectrum& kd, const Spectrum& Le, int w = 8, int h = 8, int maxDepth = 200) {
  Scene s;
  s.camera = build::camera({0.1f, -0.05f, 0.0f}, {0.3f, 0.2f, 1.0f}, w, h, 90.0f);
  Material m = build::lambert(kd, "wall");
  m.emission = Le;
  s.materials = {m};
  const float a = -1.0f, b = 2.0f;
  // edge1 × edge2 points into the cube on every face.
  s.shapes = {build::quad({a, a, a}, {b, 0, 0}, {0, b, 0}, 0, "z-"),   // +z
              build::quad({a, a, 1}, {0, b, 0}, {b, 0, 0}, 0, "z+"),   // −z
              build::quad({a, a, a}, {0, b, 0}, {0, 0, b}, 0, "x-"),   // +x
              build::quad({1, a, a}, {0, 0, b}, {0, b, 0}, 0, "x+"),   // −x
              build::quad({a, a, a}, {0, 0, b}, {b, 0, 0}, 0, "y-"),   // +y
              build::quad({a, 1, a}, {b, 0, 0}, {0, 0, b}, 0, "y+")};  // −y
  s.render.algorithm = GlobalAlgorithm::Path;
  s.render.maxDepth = maxDepth;
  return s;
}

struct PathRender {
  Film film;
  std::unique_ptr<PixelErrorFilm> errors;
  RayCounters rays;
};

inline PathRender renderWithErrors(const Scene& s, int spp, std::uint64_t seed, int wavelengths = 8, int threads = 0) {
  RenderOptions o = RenderOptions::fromScene(s.render);
  o.spp = spp;
  o.seed = seed;
  o.wavelengths = wavelengths;
  o.threads = threads;
  o.progress = false;
  o.pixelErrors = true;
  Renderer r(s, o);
  Film f = r.render();
  auto errors = std::make_unique<PixelErrorFilm>(f);  // from the film's second moments
  return {std::move(f), std::move(errors), r.stats().rays};
}

// The image's mean of channel c and the standard error of that mean, √(Σ σ_p²)/P.
struct PooledMean {
  double mean = 0.0, sigma = 0.0;
};
inline PooledMean pooled(const PathRender& r, int c) {
  double sum = 0.0, var = 0.0;
  const int w = r.film.width(), h = r.film.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      sum += r.film.pixelXyz(x, y)[c];
      const double s = r.errors->standardError(x, y)[c];
      var += s * s;
    }
  const double P = static_cast<double>(w) * h;
  return {sum / P, std::sqrt(var) / P};
}

// ∫ S(λ)·cmf(λ) dλ of the spectrum f(λ) tabulated at 1 nm: what the film converges to.
template <class F>
Imath::V3d expectedXyz(F f, Observer o = Observer::CIE1931_2deg) {
  std::vector<float> l, v;
  for (int i = 360; i <= 830; ++i) {
    l.push_back(static_cast<float>(i));
    v.push_back(static_cast<float>(f(static_cast<float>(i))));
  }
  return CmfLookup(o).integral(Spectrum::table(l, v));
}

}  // namespace spectral::test
