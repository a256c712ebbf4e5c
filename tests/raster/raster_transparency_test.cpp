// Transparency on the scan-line path (spectral/raster/raster_renderer.h, the A-buffer): each
// mode agrees with the ray tracer's local algorithm on the same scene; two interpenetrating
// transparent quads composite in the right order on each side of their intersection line, in
// either order of the scene's shapes; a filtered quad in front of an opaque one gives
// I_1(λ) + k_t(λ)·I_2(λ) per wavelength; the ray tracer's depth limit drops the same layers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "spectral/raster/raster_renderer.h"
#include "spectral/render/camera.h"
#include "spectral/render/renderer.h"
#include "tests/support/scene_builder.h"

namespace spectral {
namespace {

using V3 = Imath::V3f;

Spectrum ramp(float a, float b) { return Spectrum::table({400.0f, 700.0f}, {a, b}); }

RenderOptions options(int wavelengths = 4, int bins = 0) {
  RenderOptions o;
  o.wavelengths = wavelengths;
  o.spp = 1;
  o.sampling = WavelengthSampling::Even;
  o.pixelSampling = PixelSampling::Center;
  o.progress = false;
  o.spectralBins = bins;
  return o;
}
Film raster(Scene s, GlobalAlgorithm a, const RenderOptions& o, RasterStats* stats = nullptr) {
  s.render.algorithm = a;
  s.render.raster.interpolation = RasterInterpolation::Perspective;
  RasterRenderer r(s, o);
  Film f = r.render();
  if (stats) *stats = r.stats();
  return f;
}
Film traced(Scene s, const RenderOptions& o) {
  s.render.algorithm = GlobalAlgorithm::Local;
  Renderer r(s, o);
  return r.render();
}
Material transparent(Material m, TransparencyMode mode, const Spectrum& kt) {
  m.optics.setKt(kt);
  m.optics.transparency = mode;
  return m;
}
Material unlit(const Spectrum& ka, const Spectrum& emission, std::string name) {
  Material m = build::lambert(Spectrum::constant(0.0f), std::move(name));
  m.ka = ka;
  m.emission = emission;
  return m;
}

// A lit opaque wall (Phong, with a highlight's slope across it) behind three transparent
// objects: a lit quad Q1 on the left, and on the right a sphere S cut through its centre by a
// quad Q2, so that a pixel there sees up to four layers (S front, Q2, S back, the wall) whose
// order changes across the image. The one directional light comes from the left and in front,
// so steeply that every shadow the ray tracer casts (the raster path has none) falls beyond the
// wall's right edge; S and Q2 take no direct light (k_d = k_s = 0), because the ray tracer
// shadows whatever lies inside S. Q1's light is on its near side, so its transmission highlight
// is 0 in both paths.
struct Layout {
  Scene scene;
  struct Rect {
    float z, x0, x1, y0, y1;
  };
  std::vector<Rect> rects;  // the wall, Q1, Q2
  V3 centre{1.5f, 0.0f, 0.0f};
  float radius = 1.2f;
};
Layout layout(TransparencyMode mode) {
  Layout l;
  Scene& s = l.scene;
  s.camera = build::camera({0, 0, -6}, {0, 0, 0}, 96, 72, 40.0f);
  const bool filtered = mode == TransparencyMode::Filtered;
  const int wall = build::addMaterial(s, build::phong(ramp(0.3f, 0.8f), Spectrum::constant(0.4f), 20.0f, "wall"));
  const int q1 = build::addMaterial(
      s, transparent(build::phong(ramp(0.6f, 0.2f), Spectrum::constant(0.3f), 10.0f, "q1"), mode,
                     filtered ? ramp(0.7f, 0.3f) : Spectrum::constant(0.5f)));
  const int sp = build::addMaterial(
      s, transparent(unlit(Spectrum::constant(0.3f), ramp(0.05f, 0.25f), "s"), mode, filtered ? ramp(0.4f, 0.8f) : Spectrum::constant(0.6f)));
  const int q2 = build::addMaterial(
      s, transparent(unlit(Spectrum::constant(0.2f), ramp(0.3f, 0.1f), "q2"), mode, filtered ? ramp(0.5f, 0.6f) : Spectrum::constant(0.4f)));
  // Quads face the camera (edge1 × edge2 towards −z).
  s.shapes.push_back(build::quad({-4, -3, 3}, {0, 6, 0}, {8, 0, 0}, wall, "wall"));
  s.shapes.push_back(build::quad({-3.5f, -1.5f, -1}, {0, 3, 0}, {2.5f, 0, 0}, q1, "q1"));
  s.shapes.push_back(build::sphere(Vec3(l.centre), l.radius, sp, "s"));
  s.shapes.push_back(build::quad({0.5f, -0.6f, 0}, {0, 1.2f, 0}, {3, 0, 0}, q2, "q2"));
  l.rects = {{3, -4, 4, -3, 3}, {-1, -3.5f, -1, -1.5f, 1.5f}, {0, 0.5f, 3.5f, -0.6f, 0.6f}};
  s.lights.push_back(build::ambientLight(Spectrum::constant(0.3f)));
  s.lights.push_back(build::directionalLight({1.0f, 0.0f, 0.35f}, ramp(1.2f, 0.9f)));
  s.render.raster.tessellation.sphere = 64;
  return l;
}

// Whether the pixel centre's ray passes within `margin` of an edge of the layout: a quad's
// border, the sphere's silhouette or the circle where Q2 cuts the sphere — the places where the
// tessellated sphere (inside the true one by its sagitta) or the coverage at an edge may differ.
bool nearEdge(const Layout& l, const Ray& r, float margin) {
  for (const Layout::Rect& q : l.rects) {
    const float t = (q.z - r.origin.z) / r.dir.z;
    const V3 p = r.origin + t * r.dir;
    const bool inX = p.x > q.x0 - margin && p.x < q.x1 + margin, inY = p.y > q.y0 - margin && p.y < q.y1 + margin;
    if (inX && inY && (std::fabs(p.x - q.x0) < margin || std::fabs(p.x - q.x1) < margin || std::fabs(p.y - q.y0) < margin ||
                       std::fabs(p.y - q.y1) < margin))
      return true;
    if (&q == &l.rects[2] && inX && inY && std::fabs((p - l.centre).length() - l.radius) < margin) return true;
  }
  const V3 d = r.dir.normalized();
  const V3 oc = l.centre - r.origin;
  const float line = (oc - oc.dot(d) * d).length();
  return std::fabs(line - l.radius) < margin;
}
// How many of the layout's transparent layers the pixel centre's ray crosses.
int layersAt(const Layout& l, const Ray& r) {
  int n = 0;
  for (size_t i = 1; i < l.rects.size(); ++i) {
    const Layout::Rect& q = l.rects[i];
    const V3 p = r.origin + ((q.z - r.origin.z) / r.dir.z) * r.dir;
    n += p.x > q.x0 && p.x < q.x1 && p.y > q.y0 && p.y < q.y1;
  }
  const V3 d = r.dir.normalized();
  const V3 oc = l.centre - r.origin;
  if ((oc - oc.dot(d) * d).length() < l.radius) n += 2;
  return n;
}

// Away from edges both paths evaluate the same formulas at the same points: the surfaces are
// flat (the quads: the interpolated normal is the face normal) or shaded without a normal (S:
// k_a·E_a + L_e), the positions agree to float rounding (relative ~1e-6: the raster path's
// perspective-correct interpolation of P against the ray's hit point), which the wall's and
// Q1's highlights (exponents 20, 10) amplify to about m·1e-6 in relative radiance. Tolerance: a
// relative difference in X, Y and Z of 1e-4, with the measured maximum printed.
TEST(RasterTransparency, EachModeAgreesWithTheRayTracersLocalRender) {
  for (TransparencyMode mode : {TransparencyMode::Interpolated, TransparencyMode::ScreenDoor, TransparencyMode::Filtered}) {
    const Layout l = layout(mode);
    RasterStats stats;
    const Film f = raster(l.scene, GlobalAlgorithm::Phong, options(), &stats);
    const Film rt = traced(l.scene, options());
    const PinholeCamera cam(l.scene.camera);
    int checked = 0, deep = 0, behind = 0;
    double worst = 0.0;
    for (int y = 0; y < f.height(); ++y)
      for (int x = 0; x < f.width(); ++x) {
        const Ray r = cam.generateRay(x + 0.5f, y + 0.5f);
        if (nearEdge(l, r, 0.12f)) continue;
        const int layers = layersAt(l, r);
        const Imath::V3d a = f.pixelXyz(x, y), b = rt.pixelXyz(x, y);
        for (int c = 0; c < 3; ++c) {
          const double rel = std::fabs(a[c] - b[c]) / std::max(std::fabs(b[c]), 1e-12);
          worst = std::max(worst, rel);
          EXPECT_LE(rel, 1e-4) << "mode " << static_cast<int>(mode) << " pixel " << x << "," << y << " channel " << c
                               << " layers " << layers << ": raster " << a[c] << ", ray tracer " << b[c];
        }
        ++checked;
        deep += layers >= 3;
        behind += layers >= 1;
      }
    std::printf("mode %d: %d pixels checked (%d behind a transparent layer, %d behind three), max relative difference %.3g\n",
                static_cast<int>(mode), checked, behind, deep, worst);
    EXPECT_GT(checked, f.width() * f.height() / 2);
    EXPECT_GT(deep, 30);
    EXPECT_GT(stats.raster.transparentFragments, 0u);
  }
}

// Two transparent emitting quads, A in the plane z = 0.5·x and B in z = −0.5·x, crossing at x = 0,
// interpolated k_t 0.3 and 0.6, over an opaque emitting wall: left of the line A is nearer,
//   I = (1 − k_A)·e_A + k_A·((1 − k_B)·e_B + k_B·e_W),
// right of it B is, with A and B exchanged. Constant spectra: Y is linear in the spectrum, so
// the expected Y is that combination of the emissions times the Y of a unit emitter. Tolerance:
// relative 1e-5, float rounding of a handful of multiply-adds. The scene's order of A and B is
// swapped too: the order comes from the depths, not from the order the triangles are drawn.
TEST(RasterTransparency, InterpenetratingQuadsCompositeInDepthOrderOnEachSide) {
  const float eA = 1.0f, eB = 3.0f, eW = 0.5f, kA = 0.3f, kB = 0.6f;
  for (GlobalAlgorithm a : {GlobalAlgorithm::Flat, GlobalAlgorithm::Gouraud, GlobalAlgorithm::Phong, GlobalAlgorithm::FastPhong})
    for (bool swapped : {false, true}) {
      Scene s;
      s.camera = build::camera({0, 0, -5}, {0, 0, 0}, 48, 48, 50.0f);
      const int ma = build::addMaterial(s, transparent(build::emitter(Spectrum::constant(eA), "a"), TransparencyMode::Interpolated,
                                                       Spectrum::constant(kA)));
      const int mb = build::addMaterial(s, transparent(build::emitter(Spectrum::constant(eB), "b"), TransparencyMode::Interpolated,
                                                       Spectrum::constant(kB)));
      const int mw = build::addMaterial(s, build::emitter(Spectrum::constant(eW), "w"));
      Shape qa = build::quad({-2, -1.5f, -1}, {4, 0, 2}, {0, 3, 0}, ma, "A"), qb = build::quad({-2, -1.5f, 1}, {4, 0, -2}, {0, 3, 0}, mb, "B");
      if (swapped) std::swap(qa, qb);
      s.shapes = {qa, qb, build::quad({-6, -6, 4}, {12, 0, 0}, {0, 12, 0}, mw, "wall")};
      const Film f = raster(s, a, options());
      Scene unit = s;
      unit.shapes = {unit.shapes[2]};
      unit.materials[static_cast<size_t>(mw)].emission = Spectrum::constant(1.0f);
      const double Y1 = raster(unit, GlobalAlgorithm::Flat, options()).pixelXyz(24, 24).y;
      const double left = (1 - kA) * eA + kA * ((1 - kB) * eB + kB * eW), right = (1 - kB) * eB + kB * ((1 - kA) * eA + kA * eW);
      ASSERT_GT(std::fabs(left - right), 0.1);  // the order shows
      const PinholeCamera cam(s.camera);
      int l = 0, r = 0;
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
          const Ray ray = cam.generateRay(x + 0.5f, y + 0.5f);
          const float ta = (-ray.origin.z + 0.5f * ray.origin.x) / (ray.dir.z - 0.5f * ray.dir.x);
          const float tb = (-ray.origin.z - 0.5f * ray.origin.x) / (ray.dir.z + 0.5f * ray.dir.x);
          const V3 p = ray.origin + ta * ray.dir, q = ray.origin + tb * ray.dir;  // on A's plane, on B's
          // Inside both quads (|x| ≤ 2, |y| ≤ 1.5 in both), a pixel's width (≈ 0.1) from every edge and the line.
          const auto inside = [](const V3& v) { return std::fabs(v.x) > 0.1f && std::fabs(v.x) < 1.9f && std::fabs(v.y) < 1.4f; };
          if (!inside(p) || !inside(q)) continue;
          const double expected = (p.x < 0 ? left : right) * Y1;
          EXPECT_NEAR(f.pixelXyz(x, y).y, expected, 1e-5 * expected)
              << globalAlgorithmName(a) << (swapped ? " swapped" : "") << " pixel " << x << "," << y << (p.x < 0 ? " left" : " right");
          (p.x < 0 ? l : r) += 1;
        }
      EXPECT_GT(l, 200);
      EXPECT_GT(r, 200);
    }
}

// A filtered emitting quad (e_1 constant, k_t(λ) a ramp) in front of an opaque emitter e_2: per
// wavelength I(λ) = e_1 + k_t(λ)·e_2, itself a ramp between the same wavelengths — rendered as
// one opaque emitter of that spectrum, the film's spectral bins (10 nm, one sampled wavelength
// in each bin that holds one) must agree bin by bin. Tolerance: relative 1e-5 (float rounding).
TEST(RasterTransparency, FilteredQuadGivesI1PlusKtTimesI2PerWavelength) {
  const float e1 = 0.2f, e2 = 1.5f, k0 = 0.2f, k1 = 0.9f;
  Scene s;
  s.camera = build::camera({0, 0, -5}, {0, 0, 0}, 32, 32, 40.0f);
  const int front = build::addMaterial(s, transparent(build::emitter(Spectrum::constant(e1), "front"), TransparencyMode::Filtered, ramp(k0, k1)));
  const int back = build::addMaterial(s, build::emitter(Spectrum::constant(e2), "back"));
  s.shapes = {build::quad({-3, -3, 0}, {0, 6, 0}, {6, 0, 0}, front, "front"), build::quad({-6, -6, 2}, {0, 12, 0}, {12, 0, 0}, back, "back")};
  Scene closed = s;
  closed.shapes = {closed.shapes[1]};
  closed.materials[static_cast<size_t>(back)].emission = ramp(e1 + k0 * e2, e1 + k1 * e2);
  const RenderOptions o = options(8, 47);
  for (GlobalAlgorithm a : {GlobalAlgorithm::Flat, GlobalAlgorithm::Gouraud, GlobalAlgorithm::Phong}) {
    const Film f = raster(s, a, o), ref = raster(closed, GlobalAlgorithm::Flat, o);
    int nonzero = 0;
    for (int b = 0; b < 47; ++b) {
      const double v = f.pixelBin(16, 16, b), e = ref.pixelBin(16, 16, b);
      EXPECT_NEAR(v, e, 1e-5 * std::fabs(e) + 1e-12) << globalAlgorithmName(a) << " bin " << b;
      nonzero += e > 0.0;
    }
    EXPECT_GE(nonzero, 6);  // the sampled wavelengths' bins
    // Not the interpolated formula with the mean k_t: that would be spectrally flat.
    EXPECT_GT(f.pixelXyz(16, 16).y, 0.0);
  }
}

// render.max_depth: the ray tracer continues behind at most max_depth layers; a sample with more
// transparent fragments drops the rest (I_2 = 0 behind the last one reached), as there.
TEST(RasterTransparency, TheDepthLimitDropsTheSameLayersAsTheRayTracer) {
  Scene s;
  s.camera = build::camera({0, 0, -5}, {0, 0, 0}, 16, 16, 30.0f);
  std::vector<int> m;
  for (int i = 0; i < 4; ++i)
    m.push_back(build::addMaterial(s, transparent(build::emitter(ramp(0.2f + 0.1f * i, 0.4f), "pane" + std::to_string(i)),
                                                 TransparencyMode::Interpolated, Spectrum::constant(0.7f))));
  const int wall = build::addMaterial(s, build::emitter(ramp(2.0f, 1.0f), "wall"));
  for (int i = 0; i < 4; ++i) s.shapes.push_back(build::quad({-3, -3, 0.5f * i}, {0, 6, 0}, {6, 0, 0}, m[static_cast<size_t>(i)]));
  s.shapes.push_back(build::quad({-6, -6, 3}, {0, 12, 0}, {12, 0, 0}, wall, "wall"));
  for (int depth : {1, 2, 5}) {
    s.render.maxDepth = depth;
    const double a = raster(s, GlobalAlgorithm::Flat, options()).pixelXyz(8, 8).y, b = traced(s, options()).pixelXyz(8, 8).y;
    EXPECT_NEAR(a, b, 1e-5 * b) << "max_depth " << depth;
  }
  s.render.maxDepth = 1;
  const double one = raster(s, GlobalAlgorithm::Flat, options()).pixelXyz(8, 8).y;
  s.render.maxDepth = 5;
  EXPECT_GT(std::fabs(raster(s, GlobalAlgorithm::Flat, options()).pixelXyz(8, 8).y - one), 1e-3 * one);
}

}  // namespace
}  // namespace spectral
