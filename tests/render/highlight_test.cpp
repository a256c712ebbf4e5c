// Phong (L·R)^m and Blinn–Phong (N·H)^m highlights on a plane: the peak sits where the plane
// mirrors the light into the camera (L·R = 1 and N·H = 1 there), its value is k_s·I_Lq, and every
// pixel matches k_s·cos^m·I evaluated in double from its hit point.
#include <gtest/gtest.h>

#include <cmath>

#include "local_test_util.h"

using namespace spectral;
using namespace spectral::test;

namespace {

struct V {
  double x, y, z;
};
V sub(const V& a, const V& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V unit(const V& a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
V toV(const Imath::V3f& v) { return {v.x, v.y, v.z}; }

void checkHighlight(const LocalModel& model) {
  constexpr int W = 81, H = 81;
  Scene s = build::planeFromAbove(Spectrum::constant(0.0f), W, H, 4.0f, 50.0f);
  s.materials[0].model = model;
  s.materials[0].ks = Spectrum::table({400, 700}, {0.3f, 0.8f});
  s.materials[0].m = 300;
  const Vec3 lightPos{1.5f, 2.0f, 0.5f};
  s.lights = {build::pointLight(lightPos, Spectrum::constant(3.0f))};
  const EmbreeScene geo(s);
  const LocalIntegrator<4> integ(s, geo);
  const auto w = SampledWavelengths<4>::sampleUniform(0.2f);

  // The mirror point: the camera mirrored below the plane, joined to the light.
  const V C = toV(s.camera.position), Lp = toV(lightPos);
  const double t = C.y / (C.y + Lp.y);
  const V M{C.x + t * (Lp.x - C.x), 0.0, C.z + t * (Lp.z - C.z)};

  int bestX = -1, bestY = -1, nearX = -1, nearY = -1;
  double best = -1.0, nearest = 1e30;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      Hit hit;
      const auto L = pixelRadiance(s, geo, integ, x, y, w, &hit);
      ASSERT_EQ(hit.shape, 0);
      const V P = toV(hit.P);
      const V A = unit(sub(C, P)), Ld = unit(sub(Lp, P)), N{0, 1, 0};
      double c = 0.0;
      if (std::holds_alternative<PhongModel>(model)) {
        const V R{2 * dot(N, A) * N.x - A.x, 2 * dot(N, A) * N.y - A.y, 2 * dot(N, A) * N.z - A.z};
        c = dot(Ld, R);
      } else {
        c = dot(N, unit(V{Ld.x + A.x, Ld.y + A.y, Ld.z + A.z}));
      }
      const double expected0 = s.materials[0].ks(w.lambda[0]) * std::pow(std::max(c, 0.0), 300.0) * 3.0;
      // cos^300 amplifies the float rounding of cos (~1e-7) 300-fold: 1e-4 relative, plus an
      // absolute floor where the highlight has faded to nothing.
      EXPECT_NEAR(L[0], expected0, 1e-4 * expected0 + 1e-9) << "pixel " << x << "," << y;
      if (L[0] > best) best = L[0], bestX = x, bestY = y;
      const double d = dot(sub(P, M), sub(P, M));
      if (d < nearest) nearest = d, nearX = x, nearY = y;
    }
  // The brightest pixel is the one whose centre ray lands nearest the mirror point (or next to it).
  EXPECT_LE(std::abs(bestX - nearX), 1);
  EXPECT_LE(std::abs(bestY - nearY), 1);

  // Exactly at the mirror point the highlight is k_s·I at every wavelength.
  Ray r;
  r.origin = s.camera.position;
  r.dir = Imath::V3f(static_cast<float>(M.x - C.x), static_cast<float>(M.y - C.y), static_cast<float>(M.z - C.z)).normalized();
  Sampler smp(1, 0, 0, 0);
  RayCounters rc;
  const auto peak = integ.Li(r, w, smp, rc);
  for (int i = 0; i < 4; ++i) {
    const double ks = s.materials[0].ks(w.lambda[i]);
    EXPECT_NEAR(peak[i], ks * 3.0, 1e-4 * ks * 3.0);  // cos = 1 − O(1e-7), to the 300th power
  }
  EXPECT_GE(peak[0] * (1.0 + 1e-4), best);  // no pixel outshines the mirror point
  EXPECT_GT(best, 0.5 * peak[0]);           // and the pixel grid comes close to it
}

}  // namespace

TEST(Highlight, PhongPeakAtTheMirrorPoint) { checkHighlight(PhongModel{}); }
TEST(Highlight, BlinnPhongPeakAtTheMirrorPoint) { checkHighlight(BlinnPhongModel{}); }
