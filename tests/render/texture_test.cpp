// Textured k_d on the ray-traced path: a checker on a plane alternates its two spectra square by
// square in world units; an image texture on a quad shows each texel's lifted spectrum where
// (u, v) falls in it (nearest filter), and bilinear filtering blends neighbouring texels' spectra.
#include <gtest/gtest.h>

#include <cmath>

#include "local_test_util.h"
#include "spectral/models/texture_lookup.h"
#include "spectral/render/surface_uv.h"

using namespace spectral;
using namespace spectral::test;

namespace {
Light overhead() { return build::directionalLight({0, -1, 0}, Spectrum::constant(1.0f)); }
}  // namespace

TEST(Texture, CheckerOnAPlaneAlternates) {
  Scene s = build::planeFromAbove(Spectrum::constant(0.0f), 32, 32, 4.0f, 60.0f);
  auto chk = std::make_shared<SurfaceTexture>();
  chk->kind = SurfaceTexture::Kind::Checker;
  chk->a = Spectrum::constant(0.2f);
  chk->b = Spectrum::table({400, 700}, {0.9f, 0.1f});
  chk->scaleU = chk->scaleV = 2.0f;  // squares of 0.5 world units
  s.materials[0].kdTexture = chk;
  s.lights = {overhead()};
  const EmbreeScene geo(s);
  const LocalIntegrator<4> integ(s, geo);
  const auto w = SampledWavelengths<4>::sampleUniform(0.3f);
  int as = 0, bs = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      Hit hit;
      const auto L = pixelRadiance(s, geo, integ, x, y, w, &hit);
      // Plane u runs along world x, v along x × N = +z for N = +y (surface_uv.h).
      const double u = hit.P.x, v = hit.P.z;
      const double fu = u * 2 - std::floor(u * 2), fv = v * 2 - std::floor(v * 2);
      if (fu < 1e-3 || fu > 1 - 1e-3 || fv < 1e-3 || fv > 1 - 1e-3) continue;  // on a square's edge
      const bool even = ((static_cast<long long>(std::floor(u * 2)) + static_cast<long long>(std::floor(v * 2))) % 2) == 0;
      const Spectrum& expect = even ? chk->a : chk->b;
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(L[i], expect(w.lambda[i]), 1e-6) << x << "," << y;
      (even ? as : bs)++;
    }
  EXPECT_GT(as, 100);
  EXPECT_GT(bs, 100);
}

TEST(Texture, ImageOnAQuadShowsItsTexels) {
  // A 4 × 2 image texture of known texels, directly in memory (the loader's lift is tested in
  // tests/scene); a quad (0,0,0) + u·(2,0,0) + v·(0,0,1), seen from above.
  auto tex = std::make_shared<SurfaceTexture>();
  tex->kind = SurfaceTexture::Kind::Image;
  tex->width = 4;
  tex->height = 2;
  tex->filter = SurfaceTexture::Filter::Nearest;
  for (int i = 0; i < 8; ++i) {  // eight different smooth spectra
    const float c1 = 0.004f * (static_cast<float>(i) - 3.5f);
    tex->texels.push_back(SigmoidPolynomial{0.0f, c1, -1.0f + 0.3f * static_cast<float>(i) - 550.0f * c1});
  }
  Scene s = build::planeFromAbove(Spectrum::constant(0.0f), 48, 48, 3.0f, 60.0f);
  Material m = build::lambert(Spectrum::constant(0.0f), "img");
  m.kdTexture = tex;
  s.shapes.push_back(build::quad({-1.0f, 0.01f, -0.5f}, {2, 0, 0}, {0, 0, 1}, build::addMaterial(s, m)));
  s.lights = {overhead()};
  const EmbreeScene geo(s);
  const LocalIntegrator<4> integ(s, geo);
  const auto w = SampledWavelengths<4>::sampleUniform(0.7f);
  int checked = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      Hit hit;
      const auto L = pixelRadiance(s, geo, integ, x, y, w, &hit);
      if (hit.shape != 1) continue;
      const double u = (hit.P.x + 1.0) / 2.0, v = (hit.P.z + 0.5) / 1.0;
      const double tx = u * 4, ty = (1 - v) * 2;  // row 0 at the top: v = 1
      if (std::fabs(tx - std::round(tx)) < 1e-3 || std::fabs(ty - std::round(ty)) < 1e-3) continue;
      const int ix = std::min(3, static_cast<int>(tx)), iy = std::min(1, static_cast<int>(ty));
      const SigmoidPolynomial& p = tex->texel(ix, iy);
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(L[i], p.eval(w.lambda[i]), 1e-6) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 200);
  // Bilinear: halfway between two texel centres along u, the mean of their spectra.
  tex->filter = SurfaceTexture::Filter::Bilinear;
  const auto mid = textureValue(*tex, 0.25f, 0.75f, w);  // between texels (0, 0) and (1, 0)
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(mid[i], 0.5f * (tex->texel(0, 0).eval(w.lambda[i]) + tex->texel(1, 0).eval(w.lambda[i])), 1e-6);
}

TEST(Texture, SphereAndMeshCoordinates) {
  Shape sp;
  sp.type = ShapeType::Sphere;
  sp.center = {1, 2, 3};
  sp.radius = 2;
  Hit h;
  h.P = {1, 4, 3};  // the top pole
  EXPECT_NEAR(surfaceUV(sp, h).y, 0.0f, 1e-6f);
  h.P = {3, 2, 3};  // +x on the equator: u = ½ + atan2(0, 1)/2π = ½
  EXPECT_NEAR(surfaceUV(sp, h).x, 0.5f, 1e-6f);
  EXPECT_NEAR(surfaceUV(sp, h).y, 0.5f, 1e-6f);
  Shape mesh;
  mesh.type = ShapeType::Mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  mesh.uvs = {{0.1f, 0.2f}, {0.9f, 0.2f}, {0.1f, 0.8f}};
  Hit t;
  t.prim = 0;
  t.u = 0.25f;
  t.v = 0.5f;
  const auto uv = surfaceUV(mesh, t);
  EXPECT_NEAR(uv.x, 0.25f * 0.9f + 0.5f * 0.1f + 0.25f * 0.1f, 1e-6f);
  EXPECT_NEAR(uv.y, 0.25f * 0.2f + 0.5f * 0.8f + 0.25f * 0.2f, 1e-6f);
}
