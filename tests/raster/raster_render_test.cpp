// The scan-line renderer (spectral/raster/raster_renderer.h) on scenes with closed forms or a
// ray-traced reference: flat shading is constant on a face, Gouraud is the affine image of the
// vertex values, a highlight inside a face is missed by Gouraud and caught by Phong, the z-buffer
// shows the nearer of two interpenetrating triangles, a triangle crossing the camera plane is
// clipped to what the ray tracer sees, the image does not depend on the thread count, and what the
// raster path cannot draw (a filter other than the box) is an error.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "spectral/raster/pass_sampling.h"
#include "spectral/raster/raster_renderer.h"
#include "spectral/raster/raster_shading.h"
#include "spectral/raster/render_frame.h"
#include <fmt/format.h>

#include "spectral/render/camera.h"
#include "tests/support/scene_builder.h"

namespace spectral {
namespace {

using V3 = Imath::V3f;

// A spectrum that is not constant, so that the ray tracer does not take its separable-scene
// shortcut (scene_analysis.h) and both paths sample the same wavelengths.
Spectrum ramp(float a, float b) { return Spectrum::table({400.0f, 700.0f}, {a, b}); }

RenderOptions options(int spp = 1) {
  RenderOptions o;
  o.wavelengths = 4;
  o.spp = spp;
  o.sampling = WavelengthSampling::Even;
  o.pixelSampling = spp == 1 ? PixelSampling::Center : PixelSampling::Grid;
  o.progress = false;
  return o;
}

Shape triangle(V3 a, V3 b, V3 c, int material, std::vector<V3> normals = {}) {
  Shape s;
  s.type = s.sourceType = ShapeType::Mesh;
  s.material = material;
  s.name = "triangle";
  s.positions = {a, b, c};
  s.normals = std::move(normals);
  s.triangles = {{0, 1, 2}};
  return s;
}

Film raster(Scene s, GlobalAlgorithm a, const RenderOptions& o, RasterInterpolation i = RasterInterpolation::Perspective) {
  s.render.algorithm = a;
  s.render.raster.interpolation = i;
  RasterRenderer r(s, o);
  return r.render();
}
Film traced(Scene s, const RenderOptions& o) {
  s.render.algorithm = GlobalAlgorithm::Local;
  Renderer r(s, o);
  return r.render();
}
double Y(const Film& f, int x, int y) { return f.pixelXyz(x, y).y; }

// Pixels whose 3×3 neighbourhood is all covered (Y > 0 on a black background): all their
// samples lie on the surface.
template <class F>
void forInterior(const Film& f, F&& visit) {
  for (int y = 1; y + 1 < f.height(); ++y)
    for (int x = 1; x + 1 < f.width(); ++x) {
      bool in = true;
      for (int dy = -1; dy <= 1 && in; ++dy)
        for (int dx = -1; dx <= 1 && in; ++dx) in = Y(f, x + dx, y + dy) > 0.0;
      if (in) visit(x, y);
    }
}

Scene tiltedTriangleScene() {
  Scene s;
  s.camera = build::camera({0, 0, -5}, {0, 0, 0}, 64, 64, 50.0f);
  const int m = build::addMaterial(s, build::phong(ramp(0.3f, 0.7f), Spectrum::constant(0.5f), 10.0f));
  // Counter-clockwise seen from the camera (front towards −z), receding to the right.
  s.shapes.push_back(triangle({-2.2f, -2.0f, -0.5f}, {0.0f, 2.2f, 0.5f}, {2.2f, -2.0f, 2.5f}, m));
  // Travelling nearly along the mirror direction of the view: a broad highlight on the face.
  s.lights.push_back(build::directionalLight({-0.8f, 0.2f, 0.6f}, Spectrum::constant(1.0f)));
  return s;
}

TEST(FlatShading, ALargeTriangleUnderADirectionalLightIsExactlyConstant) {
  const Scene s = tiltedTriangleScene();
  for (int spp : {1, 4}) {
    const Film f = raster(s, GlobalAlgorithm::Flat, options(spp));
    double first = -1.0;
    int n = 0;
    forInterior(f, [&](int x, int y) {
      if (first < 0) first = Y(f, x, y);
      EXPECT_EQ(Y(f, x, y), first) << x << "," << y;  // bit for bit: one evaluation per face and pass
      ++n;
    });
    EXPECT_GT(n, 700);
  }
  // Phong shading of the same face is not constant (the highlight's view dependence), so the
  // check above can fail.
  const Film p = raster(s, GlobalAlgorithm::Phong, options());
  double lo = 1e30, hi = 0;
  forInterior(p, [&](int x, int y) { lo = std::min(lo, Y(p, x, y)), hi = std::max(hi, Y(p, x, y)); });
  EXPECT_GT(hi / lo, 1.05);
}

// Gouraud in screen mode: the film's Y is linear in the N interpolated values (fixed wavelengths),
// so the image is affine in (x, y) and takes, at each vertex's projection, the model's value there.
TEST(GouraudShading, ScreenModeIsTheAffineImageOfTheVertexValues) {
  Scene s = tiltedTriangleScene();
  // Vertex normals that differ (and a point light), so the three vertex values differ.
  s.shapes[0].normals = {V3(-0.4f, -0.2f, -1.0f).normalized(), V3(0.1f, 0.5f, -1.0f).normalized(), V3(0.5f, -0.3f, -1.0f).normalized()};
  s.lights = {build::pointLight({-1.0f, 1.0f, -3.0f}, Spectrum::constant(8.0f))};
  const RenderOptions o = options();
  const Film f = raster(s, GlobalAlgorithm::Gouraud, o, RasterInterpolation::Screen);
  // Least-squares plane Y = c0 + c1·x + c2·y over the interior pixels' centres.
  double A[3][3] = {}, b[3] = {};
  std::vector<std::array<double, 3>> pts;
  forInterior(f, [&](int x, int y) {
    const double r[3] = {1.0, x + 0.5, y + 0.5}, v = Y(f, x, y);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) A[i][j] += r[i] * r[j];
      b[i] += r[i] * v;
    }
    pts.push_back({x + 0.5, y + 0.5, v});
  });
  ASSERT_GT(pts.size(), 700u);
  // Solve the 3×3 normal equations (Cramer).
  const auto det = [](double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  double c[3];
  const double d = det(A);
  for (int k = 0; k < 3; ++k) {
    double M[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = j == k ? b[i] : A[i][j];
    c[k] = det(M) / d;
  }
  double yMax = 0, residual = 0;
  for (const auto& p : pts) {
    yMax = std::max(yMax, p[2]);
    residual = std::max(residual, std::fabs(p[2] - (c[0] + c[1] * p[0] + c[2] * p[1])));
  }
  // Float: the values step through ≤ 64 increments (≈ 64·6e-8 relative) and the film sums in
  // float before double: 1e-5 of the largest value.
  EXPECT_LT(residual, 1e-5 * yMax);

  // At each vertex's projection the plane takes the model's value at that vertex (the same
  // shading code, called directly; extrapolating the fit to the corners amplifies its float
  // error by at most the corners' distance over the interior's extent: 1e-4).
  const PinholeCamera cam(s.camera);
  const SampledWavelengths<4> w = passWavelengths<4>(o, 0);
  const RasterShader<4> shader(s, cam.position());
  FilmOptions fo;
  fo.width = fo.height = 1;
  const Film film(fo);
  const V3 faceN = (s.shapes[0].positions[1] - s.shapes[0].positions[0]).cross(s.shapes[0].positions[2] - s.shapes[0].positions[0]).normalized();
  for (int i = 0; i < 3; ++i) {
    const V3 P = s.shapes[0].positions[i];
    const V3 d = P - cam.position();
    const float zc = d.dot(cam.forward());
    const float tx = cam.tanHalfFovY() * s.camera.width / s.camera.height;
    const double px = 0.5 * s.camera.width * (1 + d.dot(cam.right()) / (zc * tx));
    const double py = 0.5 * s.camera.height * (1 - d.dot(cam.up()) / (zc * cam.tanHalfFovY()));
    const float side = faceN.dot(cam.position() - P) >= 0 ? 1.0f : -1.0f;
    Sampler sampler(0, 0, 0, 0);
    RayCounters rc;
    const SampledSpectrum<4> L = shader.shade(s.materials[0], P, side * s.shapes[0].normals[i], {0, 0}, w, sampler, rc);
    const double expect = film.prepare(L, w).xyz.y;
    EXPECT_NEAR(c[0] + c[1] * px + c[2] * py, expect, 1e-4 * yMax) << "vertex " << i;
  }

  // Perspective-correct Gouraud of the receding triangle is not affine on the screen.
  const Film p = raster(s, GlobalAlgorithm::Gouraud, o, RasterInterpolation::Perspective);
  double pr = 0;
  forInterior(p, [&](int x, int y) { pr = std::max(pr, std::fabs(Y(p, x, y) - (c[0] + c[1] * (x + 0.5) + c[2] * (y + 0.5)))); });
  EXPECT_GT(pr, 1e-2 * yMax);
}

// A point light at the eye above the centre of a large square of two triangles: the Phong
// highlight (m = 200) lies in the middle of the faces, far from every vertex.
TEST(PhongShading, CatchesAnInteriorHighlightThatGouraudMisses) {
  Scene s;
  s.camera = build::camera({0, 0, -3}, {0, 0, 0}, 33, 33, 90.0f);
  const int m = build::addMaterial(s, build::phong(ramp(0.05f, 0.1f), Spectrum::constant(1.0f), 200.0f));
  s.shapes.push_back(build::quad({-4, -4, 0}, {0, 8, 0}, {8, 0, 0}, m));
  s.lights.push_back(build::pointLight({0, 0, -3}, Spectrum::constant(9.0f)));
  const RenderOptions o = options();
  const Film g = raster(s, GlobalAlgorithm::Gouraud, o), p = raster(s, GlobalAlgorithm::Phong, o), rt = traced(s, o);
  const double yg = Y(g, 16, 16), yp = Y(p, 16, 16), yrt = Y(rt, 16, 16);
  EXPECT_GT(yp, 20.0 * yg);  // at the vertices (|L·R| small, ^200) nothing of the highlight survives
  // Phong on a flat face, perspective-correct: the ray tracer's point, normal and view vector,
  // up to float rounding of the interpolated position (1e-5 relative).
  EXPECT_NEAR(yp, yrt, 1e-4 * yrt);

  // Fog by the sample's eye distance, as the ray tracer fogs by the hit's distance along the ray:
  // the same pixel (centre, distance 3) and a corner pixel (farther) agree with the ray tracer.
  Fog fog;
  fog.color = ramp(0.2f, 0.4f);
  fog.nearDistance = 2.0f;
  fog.farDistance = 8.0f;
  s.fog = fog;
  const Film pf = raster(s, GlobalAlgorithm::Phong, o), rtf = traced(s, o);
  for (const auto& [x, y] : {std::pair{16, 16}, std::pair{2, 3}}) {
    EXPECT_NEAR(Y(pf, x, y), Y(rtf, x, y), 1e-4 * Y(rtf, x, y)) << x << "," << y;
    EXPECT_GT(std::fabs(Y(pf, x, y) - Y(p, x, y)), 1e-2 * Y(p, x, y)) << "the fog changes the pixel";
  }
}

// Two triangles that pierce each other along x = 0: the left half of one is in front, the right
// half of the other. Emitting only (no lights): each pixel shows exactly one emission.
TEST(ZBuffer, InterpenetratingTrianglesShowTheNearerSurface) {
  for (bool swapped : {false, true}) {
    Scene s;
    s.camera = build::camera({0, 0, -5}, {0, 0, 0}, 48, 48, 50.0f);
    const int a = build::addMaterial(s, build::emitter(ramp(1.0f, 1.0f), "a"));
    const int b = build::addMaterial(s, build::emitter(ramp(3.0f, 3.0f), "b"));
    // A in the plane z = 0.5·x, B in z = −0.5·x.
    Shape ta = triangle({-2, -2, -1}, {0, 2, 0}, {2, -2, 1}, a), tb = triangle({-2, -2, 1}, {0, 2, 0}, {2, -2, -1}, b);
    if (swapped) std::swap(ta, tb);
    s.shapes = {ta, tb};
    const Film f = raster(s, GlobalAlgorithm::Flat, options());
    const PinholeCamera cam(s.camera);
    int checked = 0;
    double ya = -1, yb = -1;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        // Closed form at the pixel centre: the ray meets A at t_a (z = 0.5x) and B at t_b.
        const Ray r = cam.generateRay(x + 0.5f, y + 0.5f);
        const float ta_ = (-r.origin.z + 0.5f * r.origin.x) / (r.dir.z - 0.5f * r.dir.x);
        const float tb_ = (-r.origin.z - 0.5f * r.origin.x) / (r.dir.z + 0.5f * r.dir.x);
        const V3 pa = r.origin + ta_ * r.dir, pb = r.origin + tb_ * r.dir;
        // Both triangles span y in [−2, 2] with x limits |x| ≤ (2 − y)/2; keep clear of the
        // edges and of the intersection line by a pixel's width (0.1 world units).
        const auto inside = [](const V3& q) { return q.y > -1.9f && q.y < 1.9f && std::fabs(q.x) < (2.0f - q.y) / 2.0f - 0.1f; };
        if (!inside(pa) || !inside(pb) || std::fabs(pa.x) < 0.1f) continue;
        const bool aNearer = ta_ < tb_;
        const double v = Y(f, x, y);
        double& ref = aNearer ? ya : yb;
        if (ref < 0) ref = v;
        EXPECT_EQ(v, ref) << x << "," << y;
        ++checked;
      }
    EXPECT_GT(checked, 200);
    EXPECT_NEAR(yb / ya, 3.0, 1e-6);  // the two emissions, not a mixture
  }
}

// A triangle with one vertex behind the camera: clipped at the near plane, it covers what the
// ray tracer's rays hit; coverage may differ only where a pixel's neighbourhood holds an edge.
TEST(NearPlaneClipping, ATriangleThroughTheCameraPlaneCoversWhatTheRayTracerSees) {
  Scene s;
  s.camera = build::camera({0, 0, 0}, {0, 0, 1}, 48, 48, 60.0f);
  const int m = build::addMaterial(s, build::emitter(ramp(1.0f, 2.0f)));
  s.shapes.push_back(triangle({-1, -1, 2}, {0, 2, -2}, {1, -1, 2}, m));  // the camera is not in its plane
  const RenderOptions o = options();
  Scene flat = s;
  flat.render.algorithm = GlobalAlgorithm::Flat;
  RasterRenderer r(flat, o);
  const Film f = r.render();
  EXPECT_EQ(r.stats().raster.clipped, 1u);
  const Film rt = traced(s, o);
  int covered = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const bool hit = Y(rt, x, y) > 0, drawn = Y(f, x, y) > 0;
      covered += drawn;
      if (hit == drawn) continue;
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int u = std::clamp(x + dx, 0, 47), v = std::clamp(y + dy, 0, 47);
          edge = edge || (Y(rt, u, v) > 0) != hit;
        }
      EXPECT_TRUE(edge) << "pixel " << x << "," << y << ": ray tracer " << hit << ", raster " << drawn;
    }
  EXPECT_GT(covered, 48 * 48 / 4);
}

TEST(RasterRenderer, SameImageForOneAndTwoThreads) {
  Scene s;
  s.camera = build::camera({0, 1, -5}, {0, 0.8f, 0}, 40, 30);
  const int m = build::addMaterial(s, build::phong(ramp(0.2f, 0.8f), Spectrum::constant(0.5f), 30.0f));
  const int fl = build::addMaterial(s, build::lambert(ramp(0.5f, 0.3f)));
  s.shapes.push_back(build::sphere({0, 1, 0}, 1.0f, m));
  s.shapes.push_back(build::plane({0, 0, 0}, {0, 1, 0}, fl));
  s.lights.push_back(build::pointLight({2, 4, -3}, Spectrum::constant(10.0f)));
  // fast-phong: its faces are set up lazily by whichever band meets them first.
  for (GlobalAlgorithm a : {GlobalAlgorithm::Flat, GlobalAlgorithm::Gouraud, GlobalAlgorithm::Phong, GlobalAlgorithm::FastPhong}) {
    RenderOptions o = options(4);
    o.sampling = WavelengthSampling::Visible;
    o.pixelSampling = PixelSampling::Jitter;
    o.tileSize = 4;  // several bands per thread
    o.threads = 1;
    const Film one = raster(s, a, o);
    o.threads = 2;
    const Film two = raster(s, a, o);
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x) ASSERT_EQ(one.pixelXyz(x, y), two.pixelXyz(x, y)) << globalAlgorithmName(a) << " " << x << "," << y;
  }
}

TEST(RasterRenderer, RefusesWhatItCannotDraw) {
  Scene s;
  s.camera = build::camera({0, 0, -5}, {0, 0, 0}, 8, 8);
  build::addMaterial(s, build::glass(1.5f, 0.8f, 0.0f, "window"));
  s.shapes.push_back(build::sphere({0, 0, 0}, 1.0f, 0, "pane"));
  s.render.algorithm = GlobalAlgorithm::Gouraud;
  // A transmitting material is drawn (opaque without a transparency mode, with its transmission
  // highlight; raster_transparency_test.cpp has the modes).
  EXPECT_NO_THROW(RasterRenderer(s, options()));
  s.materials[0] = build::lambert(Spectrum::constant(0.5f));
  RenderOptions o = options();
  o.filter = PixelFilterSpec::gaussian();
  EXPECT_THROW(RasterRenderer(s, o), std::invalid_argument);
  // The front picks the path by the algorithm.
  const RenderedFrame fr = renderFrame(s, options());
  ASSERT_TRUE(fr.stats.raster.has_value());
  EXPECT_GT(fr.stats.raster->triangles, 0u);
  s.render.algorithm = GlobalAlgorithm::Local;
  EXPECT_FALSE(renderFrame(s, options()).stats.raster.has_value());
}

}  // namespace
}  // namespace spectral

namespace spectral {
namespace {

// `spectral info` for a raster scene: the algorithm, the triangles per shape, no shadows; and
// none of the ray tracer's shadow-ray lines.
TEST(RasterInfo, NamesTheAlgorithmTheTessellationAndTheMissingShadows) {
  Scene s;
  s.camera = build::camera({0, 1, -5}, {0, 0.8f, 0}, 40, 30);
  build::addMaterial(s, build::lambert(Spectrum::constant(0.5f)));
  s.shapes.push_back(build::sphere({0, 1, 0}, 1.0f, 0, "ball"));
  s.shapes.push_back(build::quad({-1, 0, -1}, {2, 0, 0}, {0, 0, 2}, 0, "tile"));
  s.lights.push_back(build::pointLight({2, 4, -3}, Spectrum::constant(10.0f)));
  s.render.algorithm = GlobalAlgorithm::Gouraud;
  s.render.raster.tessellation.sphere = 16;
  s.render.raster.tessellation.quad = 3;
  SceneAnalysis a = analyseScene(s);
  adaptAnalysisToRenderPath(s, a);
  const std::string text = formatAnalysis(s, a);
  const RasterMesh mesh = tessellate(s, s.render.raster.tessellation);
  size_t ball = 0;
  for (int t : mesh.triangleShape) ball += t == 0;
  EXPECT_NE(text.find("gouraud"), std::string::npos) << text;
  EXPECT_NE(text.find(fmt::format("ball: {} triangles", ball)), std::string::npos) << text;
  EXPECT_NE(text.find("tile: 18 triangles"), std::string::npos) << text;  // 3 × 3 cells, two triangles each
  EXPECT_NE(text.find("no shadows"), std::string::npos) << text;
  EXPECT_EQ(text.find("with a direction"), std::string::npos) << text;  // the ray tracer's shadow-ray line
  // The ray-traced algorithms keep their analysis.
  s.render.algorithm = GlobalAlgorithm::Local;
  SceneAnalysis b = analyseScene(s);
  adaptAnalysisToRenderPath(s, b);
  EXPECT_EQ(formatAnalysis(s, b).find("tessellation"), std::string::npos);
  EXPECT_NE(formatAnalysis(s, b).find("with a direction"), std::string::npos);
}

}  // namespace
}  // namespace spectral
