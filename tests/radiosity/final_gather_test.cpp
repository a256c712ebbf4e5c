// The ray-traced final gather of a radiosity solution (spectral/radiosity/final_gather.h): the
// furnace, a point light's direct light computed per pixel, and the solution file it cannot use.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "spectral/radiosity/radiosity_frame.h"
#include "tests/support/scene_builder.h"

namespace spectral::radiosity {
namespace {

using V = Vec3;

// The film's Y for a flat unit radiance under these options (the even wavelengths' quadrature of
// ȳ is not exact: −1.7 % at N = 4): the scene drawn with every material black and emitting 1.
double unitY(Scene s, const RenderOptions& ro, int x, int y) {
  for (Material& m : s.materials) {
    m.kd = Spectrum::constant(0.0f);
    m.emission = Spectrum::constant(1.0f);
  }
  s.lights.clear();
  return renderRadiosityFrame(s, ro).frame.film.pixelXyz(x, y).y;
}

double meanY(const Film& f) {
  double s = 0.0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) s += f.pixelXyz(x, y).y;
  return s / (f.width() * f.height());
}

// A closed cube seen from inside, every wall ρ = 0.5 emitting L_e = 1: L = L_e/(1 − ρ) = 2.
Scene furnace(RadiosityDisplay display) {
  Scene s;
  s.path = "furnace";
  s.camera = build::camera({0.5f, 0.5f, 0.1f}, {0.5f, 0.5f, 1.0f}, 8, 8, 60.0f);
  Material m = build::lambert(Spectrum::constant(0.5f), "wall");
  m.emission = Spectrum::constant(1.0f);
  build::addInwardCube(s, build::addMaterial(s, m));
  s.render.algorithm = GlobalAlgorithm::Radiosity;
  s.render.radiosity.maxEdge = 0.5f;
  s.render.radiosity.threshold = 1e-6f;
  s.render.radiosity.ambient = false;
  s.render.radiosity.display = display;
  s.render.radiosity.gatherRays = 32;
  return s;
}

TEST(FinalGather, FurnaceGivesEOverOneMinusRho) {
  RenderOptions ro;
  ro.spp = 16;
  ro.wavelengths = 4;
  ro.sampling = WavelengthSampling::Even;
  const Scene g = furnace(RadiosityDisplay::Gather);
  const RadiosityFrame fg = renderRadiosityFrame(g, ro);
  const double y = meanY(fg.frame.film) / unitY(g, ro, 4, 4);
  // L_e + (ρ/π)·(π·L_e direct over the whole cube + π·(L − L_e) gathered) = L_e + ρ·L = 2, each
  // term unbiased; 64 pixels × 16 samples × 32 rays of both estimators. Measured 2026-12-21:
  // 1.99886 (without the power heuristic's weights: 1.967, the area sampling's heavy tail next to
  // the walls' shared edges). The bound: 5 × that remaining 0.06 %.
  std::printf("gathered furnace: L = %.5f (exact 2)\n", y);
  EXPECT_NEAR(y, 2.0, 0.006) << "mean radiance of the gathered furnace";
  EXPECT_GT(fg.frame.stats.rays.shadow, 0u);
  EXPECT_GT(fg.frame.stats.rays.secondary, 0u);
}

TEST(FinalGather, PointLightIsComputedPerPixel) {
  // A 2 × 2 floor (ρ = 0.5, elements of edge 1) under a point light of I = 3 at height 1,
  // seen from above at the pixel centres: at the middle pixel L = ρ·I/(π·h²) = 1.5/π exactly.
  // Gouraud draws the vertex means there (the corners', ¼ the light), the gather the value.
  Scene s;
  s.path = "point light";
  s.camera = build::camera({0, 3, 0}, {0, 0, 0}, 5, 5, 10.0f, {0, 0, 1});
  const int grey = build::addMaterial(s, build::lambert(Spectrum::constant(0.5f), "grey"));
  s.shapes.push_back(build::quad(V(-1, 0, -1), V(0, 0, 2), V(2, 0, 0), grey, "floor"));
  s.lights.push_back(build::pointLight(V(0, 1, 0), Spectrum::constant(3.0f)));
  s.render.algorithm = GlobalAlgorithm::Radiosity;
  s.render.radiosity.maxEdge = 1.0f;
  s.render.radiosity.gatherRays = 4;
  RenderOptions ro;
  ro.spp = 1;
  ro.wavelengths = 4;
  ro.sampling = WavelengthSampling::Even;
  ro.pixelSampling = PixelSampling::Center;
  const double exact = 1.5 / std::numbers::pi;
  s.render.radiosity.display = RadiosityDisplay::Gather;
  const double unit = unitY(s, ro, 2, 2);
  const Film gf = renderRadiosityFrame(s, ro).frame.film;
  const double gathered = gf.pixelXyz(2, 2).y / unit;
  s.render.radiosity.display = RadiosityDisplay::Gouraud;
  const double gouraud = renderRadiosityFrame(s, ro).frame.film.pixelXyz(2, 2).y / unit;
  std::printf("middle pixel: exact %.5f, gather %.5f, gouraud %.5f\n", exact, gathered, gouraud);
  // Nothing else reflects light to the floor, so the gather has no noise here: float rounding.
  EXPECT_NEAR(gathered / exact, 1.0, 1e-4);
  EXPECT_LT(gouraud / exact, 0.95);
  // The corner pixel's centre lies 2·(2·3·tan 5°/5) off the axis in x and in z, d² off it: the
  // light has no distance fall-off (build::pointLight's attenuation c2 = 1), so E = I·cos θ.
  const double p = 2.0 * 3.0 * std::tan(5.0 * std::numbers::pi / 180.0) / 5.0 * 2.0, d2 = 2.0 * p * p;
  EXPECT_NEAR(gf.pixelXyz(0, 0).y / gf.pixelXyz(2, 2).y, std::pow(1.0 + d2, -0.5), 1e-4);
}

TEST(FinalGather, NeedsTheSolveNotASolutionFile) {
  Scene s = furnace(RadiosityDisplay::Gather);
  RenderOptions ro;
  ro.spp = 1;
  s.render.radiosity.display = RadiosityDisplay::Gouraud;
  const RadiosityFrame solved = renderRadiosityFrame(s, ro);
  s.render.radiosity.display = RadiosityDisplay::Gather;
  try {
    renderRadiosityFrame(s, ro, &solved.solution);
    FAIL() << "a solution file was accepted for the gather";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--solution"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spectral::radiosity
