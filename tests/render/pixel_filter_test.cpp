// Reconstruction filters: each integrates to 1 over its support (midpoint rule over 4000 × 4000
// cells: error below 10⁻⁵ for these smooth, bounded kernels — the box's jumps sit on cell
// edges), Mitchell–Netravali has its published values, a constant image stays constant through
// every filter (at the borders too), and a filter that reaches into neighbouring tiles gives the
// same image on one thread and on two.
#include "spectral/render/pixel_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "global_test_util.h"
#include "spectral/render/renderer.h"

using namespace spectral;

namespace {

double integral2D(const PixelFilter& f) {
  const int n = 4000;
  const double r = f.radius(), h = 2 * r / n;
  // Separable: ∫∫ g(x)g(y) = (∫g)²; evaluate the 2-D sum on a coarser grid as well.
  double s1 = 0;
  for (int i = 0; i < n; ++i) s1 += f.eval1D(static_cast<float>(-r + (i + 0.5) * h)) * h;
  double s2 = 0;
  const int m = 400;
  const double k = 2 * r / m;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      s2 += f.eval(static_cast<float>(-r + (i + 0.5) * k), static_cast<float>(-r + (j + 0.5) * k)) * k * k;
  EXPECT_NEAR(s2, s1 * s1, 1e-3);  // 400² cells: the coarse 2-D sum agrees with the fine product
  return s1 * s1;
}

}  // namespace

TEST(PixelFilter, WeightsIntegrateToOne) {
  for (const PixelFilterSpec& s : {PixelFilterSpec::box(), PixelFilterSpec::box(1.5f), PixelFilterSpec::gaussian(),
                                   PixelFilterSpec::gaussian(2.0f, 0.8f), PixelFilterSpec::mitchell(),
                                   PixelFilterSpec::mitchell(1.5f, 0.0f, 0.5f)}) {
    const PixelFilter f(s);
    EXPECT_NEAR(integral2D(f), 1.0, 1e-5) << static_cast<int>(s.type) << " r " << s.radius;
    EXPECT_EQ(f.eval1D(s.radius), 0.0f);
    EXPECT_EQ(f.eval1D(-s.radius - 0.1f), 0.0f);
  }
}

TEST(PixelFilter, MitchellNetravaliValues) {
  // B = C = 1/3 at radius 2 (t = x): k(0) = (6 − 2/3)/6 = 8/9, k(1) = (12 − 9B − 6C − 18 + 12B + 6C
  // + 6 − 2B)/6 = B/6 = 1/18, and the negative lobe k(1.5) = (−7/3·3.375 + 12·2.25 − 20·1.5 + 32/3)/6.
  const PixelFilter f(PixelFilterSpec::mitchell());
  EXPECT_NEAR(f.eval1D(0.0f), 8.0 / 9.0, 1e-6);
  EXPECT_NEAR(f.eval1D(1.0f), 1.0 / 18.0, 1e-6);
  EXPECT_NEAR(f.eval1D(1.5f), (-7.0 / 3.0 * 3.375 + 27.0 - 30.0 + 32.0 / 3.0) / 6.0, 1e-6);
  EXPECT_LT(f.eval1D(1.5f), 0.0f);
  // The Gaussian at 0 is its normalised peak, and falls to 0 at the radius.
  const PixelFilter g(PixelFilterSpec::gaussian());
  EXPECT_GT(g.eval1D(0.0f), g.eval1D(0.5f));
  EXPECT_NEAR(g.eval1D(1.4999f), 0.0f, 1e-4f);
}

TEST(PixelFilter, RejectsBadSpecs) {
  EXPECT_THROW(PixelFilter(PixelFilterSpec::box(0.0f)), std::invalid_argument);
  EXPECT_THROW(PixelFilter(PixelFilterSpec::gaussian(1.5f, 0.0f)), std::invalid_argument);
}

namespace {

Scene constantScene() {
  Scene s = gt::baseScene(24, 16);
  const int em = build::addMaterial(s, build::emitter(Spectrum::constant(1.0f)));
  s.shapes.push_back(build::quad({-100, -100, 3}, {0, 200, 0}, {200, 0, 0}, em));  // fills the view
  return s;
}

RenderOptions filtered(const PixelFilterSpec& f, int threads) {
  RenderOptions o;
  o.wavelengths = 8;
  o.spp = 5;  // not a square: 1 × 5 strata
  o.threads = threads;
  o.filter = f;
  o.progress = false;
  o.tileSize = 7;
  return o;
}

}  // namespace

TEST(PixelFilter, ConstantImageStaysConstant) {
  const Scene s = constantScene();
  for (const PixelFilterSpec& f : {PixelFilterSpec::box(), PixelFilterSpec::box(1.0f), PixelFilterSpec::gaussian(),
                                   PixelFilterSpec::mitchell()}) {
    RenderOptions o = filtered(f, 2);
    // One sample per pixel on the even grid: every sample carries the same wavelengths and hence
    // the same XYZ (with several, each pixel would mix its neighbours' wavelength sets in other
    // proportions: the same radiance, but a different quadrature of the CMFs).
    o.spp = 1;
    o.sampling = WavelengthSampling::Even;
    Renderer r(s, o);
    const Film film = r.render();
    const Imath::V3d ref = film.pixelXyz(12, 8);
    EXPECT_NEAR(ref.y, 1.0, 2e-2);  // Y of radiance 1 by an 8-point quadrature of ȳ: within 2%
    for (int y = 0; y < film.height(); ++y)
      for (int x = 0; x < film.width(); ++x) {
        const Imath::V3d v = film.pixelXyz(x, y);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(v[a], ref[a], 1e-5 * ref[a]) << x << "," << y << " filter " << static_cast<int>(f.type);
      }
  }
}

TEST(PixelFilter, SplattingAcrossTilesIsIndependentOfThreads) {
  // An image with edges: the pane scene of the transparency test would do; here the constant
  // emitter with a sphere in front of it, jittered samples, Mitchell (reaching 2 pixels).
  Scene s = constantScene();
  Material d = build::lambert(Spectrum::constant(0.0f), "grey");
  d.ka = Spectrum::constant(0.5f);
  s.shapes.push_back(build::sphere({0.3f, 0.2f, 0.0f}, 1.0f, build::addMaterial(s, d)));
  s.lights = {build::ambientLight(Spectrum::constant(0.4f))};
  Renderer one(s, filtered(PixelFilterSpec::mitchell(), 1)), two(s, filtered(PixelFilterSpec::mitchell(), 2));
  const Film a = one.render(), b = two.render();
  bool differsFromBox = false;
  Renderer box(s, filtered(PixelFilterSpec::box(), 2));
  const Film c = box.render();
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      EXPECT_EQ(a.pixelXyz(x, y), b.pixelXyz(x, y)) << x << "," << y;
      differsFromBox = differsFromBox || (a.pixelXyz(x, y) - c.pixelXyz(x, y)).length() > 1e-3;
    }
  EXPECT_TRUE(differsFromBox);  // the filter did something at the sphere's edge
}
