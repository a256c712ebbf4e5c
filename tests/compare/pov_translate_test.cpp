// The POV-Ray translation: each mapping the fidelity table calls exact is checked against the
// formula POV-Ray evaluates (POV-Ray 3.7 source: fade 2/(1 + (d/D)^p), spot pow(cos δ, tightness),
// area lights on an (n−1)-cell grid), and every reference scene's SDL parses and renders in
// POV-Ray itself.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "compare/lib/block_mean.h"
#include "compare/lib/pov_attenuation.h"
#include "compare/lib/pov_lights.h"
#include "compare/lib/pov_translate.h"
#include "compare/lib/process.h"
#include "compare/lib/spectrum_rgb.h"
#include "spectral/scene/scene_loader.h"

namespace fs = std::filesystem;
using namespace spectral;
using namespace spectral::compare;

namespace {

Scene scene(const std::string& body) { return parseScene(body, "test.json"); }

const char* kCamera = R"("camera": {"position": [0, 1, -5], "look_at": [0, 1, 0], "fov": 40, "resolution": [32, 24]})";

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

const FidelityItem* find(const FidelityTable& t, const std::string& featurePart) {
  for (const auto& i : t.items)
    if (has(i.feature, featurePart)) return &i;
  return nullptr;
}

// POV-Ray's light fade (lighting.cpp Attenuate_Light): 2/(1 + (d/D)^p), 1 without fade.
double povFade(const Fade& f, double d) {
  std::smatch m;
  const std::regex re(R"(fade_distance ([0-9.e+-]+)\n  fade_power ([0-9.e+-]+))");
  if (!std::regex_search(f.sdl, m, re)) return 1.0;
  const double D = std::stod(m[1]), p = std::stod(m[2]);
  return 2.0 / (1.0 + std::pow(d / D, p));
}

}  // namespace

TEST(PovAttenuation, ExactFormsReproduceTheLecturesFalloff) {
  // f(r) = 1/(c0·r² + c1·r + c2) for the forms POV-Ray has. The SDL prints 7 significant
  // digits (a float's precision): up to 5e-7 relative on D, so 1e-6 on (r/D)²; the tiny-D trick
  // for 1/r adds its stated 1e-6.
  const std::array<std::array<float, 3>, 4> forms{{{0, 0, 2}, {0.5f, 0, 1}, {1, 0, 0}, {0, 2, 0}}};
  for (const auto& c : forms) {
    const Fade f = mapAttenuation(c);
    EXPECT_EQ(f.level, Fidelity::Exact);
    for (double r : {1.0, 2.5, 7.0, 30.0}) {
      const double ours = 1.0 / (c[0] * r * r + c[1] * r + c[2]);
      EXPECT_NEAR(f.colourScale * povFade(f, r) / ours, 1.0, c[1] != 0 ? 3e-6 : 1.5e-6) << c[0] << " " << c[1] << " " << c[2];
    }
  }
  EXPECT_EQ(mapAttenuation({1, 1, 1}).level, Fidelity::Approximate);
}

TEST(PovLights, GoniometricCosinePowerTableFitsItsExponent) {
  // A table of 1000·cos³γ at 5° steps up to 85°, 0 from 90° on: the fitted spotlight must
  // give t = 3 and I(0) = 1000 (least squares on exact samples: only float rounding).
  std::vector<double> v, vals;
  for (int g = 0; g <= 90; g += 5) {
    v.push_back(g);
    vals.push_back(g < 90 ? 1000.0 * std::pow(std::cos(g * M_PI / 180.0), 3.0) : 0.0);
  }
  const GoniometricTable t = makeTypeCTable(v, {0.0}, vals, 1.0, "test");
  const GoniometricSpotFit f = fitGoniometricSpot(t);
  EXPECT_NEAR(f.tightness, 3.0, 1e-4);
  EXPECT_NEAR(f.i0, 1000.0, 1e-3);
  EXPECT_DOUBLE_EQ(f.coneDeg, 90.0);
  EXPECT_LT(f.maxRelError, 1e-5);
  EXPECT_TRUE(f.rotationallySymmetric);
}

TEST(PovLights, GoniometricUplightFitsAboutTheReversedAxis) {
  // A 90–180° table (nothing below the horizontal plane): 100·cos²(180° − γ).
  std::vector<double> v, vals;
  for (int g = 90; g <= 180; g += 10) {
    v.push_back(g);
    vals.push_back(100.0 * std::pow(std::cos((180 - g) * M_PI / 180.0), 2.0));
  }
  const GoniometricSpotFit f = fitGoniometricSpot(makeTypeCTable(v, {0.0}, vals, 1.0, "up"));
  EXPECT_TRUE(f.reversed);
  EXPECT_NEAR(f.i0, 100.0, 1e-3);
  EXPECT_NEAR(f.tightness, 2.0, 1e-3);
  EXPECT_LT(f.maxRelError, 1e-4);
}

TEST(PovLights, AreaLightIsOneLambertianLightPerStratumCentre) {
  const Scene s = scene(std::string("{") + kCamera + R"(,
    "materials": {"m": {"model": "lambert", "kd": 0.5}},
    "lights": [{"type": "area", "corner": [-1, 3, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 1], "M": 3, "samples": 12}],
    "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"}]})");
  FidelityTable fid;
  const std::string sdl = povLight(s.lights[0], colorSpace("lin_rec709"), fid);
  // 12 samples → ⌈√12⌉ = 4 columns × 3 rows: 12 lights, the first at the centre of the first
  // stratum, corner + edge1/8 + edge2/6, lifted 2·10⁻⁴ (10⁻⁴ of the size) along the normal −y.
  size_t count = 0;
  for (size_t at = sdl.find("light_source"); at != std::string::npos; at = sdl.find("light_source", at + 1)) ++count;
  EXPECT_EQ(count, 12u);
  EXPECT_TRUE(has(sdl, "light_source {\n  <-0.75, 2.9998, -0.8333333>")) << sdl.substr(0, 400);
  EXPECT_TRUE(has(sdl, "point_at <-0.75, 1.9998, -0.8333333>")) << sdl.substr(0, 400);  // emits downwards
  EXPECT_TRUE(has(sdl, "radius 90\n  falloff 90\n  tightness 1")) << sdl.substr(0, 400);  // cos θ_Q
  // Each carries 1/12 of M·A/π (RGB of M) times the inverse-square fade's scale 1/(2·10⁻¹²).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(sdl, m, std::regex(R"(color rgb <([0-9.e+-]+),)")));
  const double expected = emissionRgb(s.lights[0].intensity, colorSpace("lin_rec709")).x * 2.0 / M_PI / 12.0;
  EXPECT_NEAR(std::stod(m[1]) * 2e-12, expected, 1e-6 * expected);
  ASSERT_NE(find(fid, "area (quad)"), nullptr);
}

TEST(PovTranslate, TransparentObjectsCastOpaqueShadowsThroughATwin) {
  const Scene s = scene(std::string("{") + kCamera + R"(,
    "materials": {"glass": {"model": "phong", "ks": 0.1, "m": 50, "kt": 0.9, "ior": 1.5},
                  "floor": {"model": "lambert", "kd": 0.5}},
    "lights": [{"type": "point", "position": [0, 5, -2], "I": 1}],
    "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "glass"},
                {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}],
    "render": {"algorithm": "whitted"}})");
  const PovTranslation t = translateToPov(s);
  EXPECT_TRUE(has(t.sdl, "rgbt <0, 0, 0, 0.9")) << t.sdl;       // transmit k_t
  EXPECT_TRUE(has(t.sdl, "interior { ior 1.5 }")) << t.sdl;
  EXPECT_TRUE(has(t.sdl, "reflection { rgb <0.1, 0.1, 0.1> }")) << t.sdl;
  EXPECT_TRUE(has(t.sdl, "no_shadow")) << t.sdl;
  EXPECT_TRUE(has(t.sdl, "no_image\n  no_reflection")) << t.sdl;
  ASSERT_NE(find(t.fidelity, "total internal reflection"), nullptr);
  EXPECT_EQ(find(t.fidelity, "total internal reflection")->level, Fidelity::Approximate);
  EXPECT_EQ(find(t.fidelity, "Whitted")->level, Fidelity::Exact);
}

TEST(PovTranslate, BeerAbsorptionIsTheExponentialFade) {
  // POV-Ray (trace.cpp, fade_power ≥ 1000): exp(−(1 − fade_color)·d/fade_distance) per channel.
  const Scene s = scene(std::string("{") + kCamera + R"(,
    "materials": {"tint": {"model": "lambert", "kt": 1, "ior": 1.0, "absorption": 0.8}},
    "lights": [{"type": "point", "position": [0, 5, -2], "I": 1}],
    "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "tint"}],
    "render": {"algorithm": "whitted"}})");
  const PovTranslation t = translateToPov(s);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(t.sdl, m,
                                std::regex(R"(fade_power 1001 fade_distance ([0-9.e+-]+) fade_color rgb <([0-9.e+-]+),)")))
      << t.sdl;
  const double D = std::stod(m[1]), fc = std::stod(m[2]);
  for (double d : {0.5, 2.0})
    EXPECT_NEAR(std::exp(-(1.0 - fc) * d / D), std::exp(-0.8 * d), 1e-6);
  EXPECT_EQ(find(t.fidelity, "absorption")->level, Fidelity::Exact);
}

TEST(PovTranslate, CheckerTextureMapsOurPlaneCoordinates) {
  const Scene s = scene(std::string("{") + kCamera + R"(,
    "materials": {"floor": {"model": "lambert", "kd": {"checker": [0.8, 0.2], "scale": 2}}},
    "lights": [{"type": "point", "position": [0, 5, -2], "I": 1}],
    "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}]})");
  const PovTranslation t = translateToPov(s);
  // Plane y = 0: u along x, v = x × y = z, ½ unit per square; the surface sits at pattern z = ½.
  EXPECT_TRUE(has(t.sdl, "checker")) << t.sdl;
  EXPECT_TRUE(has(t.sdl, "matrix <0.5, 0, 0, 0, 0, 0.5, 0, 1, 0, 0, -0.5, 0>")) << t.sdl;
  EXPECT_EQ(find(t.fidelity, "checker")->level, Fidelity::Exact);
}

TEST(PovTranslate, BoxIsPovRaysBoxUnderOurTransform) {
  const Scene s = scene(std::string("{") + kCamera + R"(,
    "materials": {"m": {"model": "lambert", "kd": 0.5}},
    "lights": [{"type": "point", "position": [0, 5, -2], "I": 1}],
    "objects": [{"type": "box", "min": [-1, 0, -1], "max": [1, 2, 1], "material": "m",
                 "transform": {"scale": 2, "translate": [0, 0, 3]}}]})");
  const PovTranslation t = translateToPov(s);
  EXPECT_TRUE(has(t.sdl, "box {\n  <-1, 0, -1>, <1, 2, 1>\n  matrix <2, 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 3>")) << t.sdl;
}

TEST(PovTranslate, RadiosityGoesIntoGlobalSettingsOnlyWhenAsked) {
  const Scene s = loadScene(std::string(SPECTRAL_SOURCE_DIR) + "/refscenes/cornell_box.json");
  EXPECT_FALSE(has(translateToPov(s).sdl, "radiosity"));
  PovTranslateOptions o;
  o.radiosity = PovRadiosity{};
  o.radiosity->count = 50;
  const PovTranslation t = translateToPov(s, o);
  EXPECT_TRUE(has(t.sdl, "global_settings {")) << t.sdl.substr(0, 600);
  EXPECT_TRUE(has(t.sdl, "  radiosity {\n    count 50\n    recursion_limit 3")) << t.sdl.substr(0, 600);
  ASSERT_NE(find(t.fidelity, "radiosity"), nullptr);
  // POV-Ray parses it (a tiny render, radiosity pretrace included).
  const fs::path work = fs::temp_directory_path() / fmt::format("pov_radiosity_test_{}", ::getpid());
  fs::create_directories(work);
  { std::ofstream(work / "scene.pov") << t.sdl; }
  const ProcessResult r =
      runProcess({"povray", "-D", "-V", "+FE", "+Oout.exr", "+Iscene.pov", "+W16", "+H16", "-A"}, work.string(), 120);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(has(r.output, "Parse Warning")) << r.output;
  fs::remove_all(work);
}

TEST(PovTranslate, ImageTexturesBecomeUvMappedImageMapsOfTheLiftedTexels) {
  const Scene s = loadScene(std::string(SPECTRAL_SOURCE_DIR) + "/refscenes/texture.json");
  const PovTranslation t = translateToPov(s);
  ASSERT_EQ(t.images.size(), 2u);  // one per material
  EXPECT_EQ(t.images[0].image.width, 8);
  EXPECT_EQ(t.images[0].image.height, 8);
  EXPECT_TRUE(has(t.sdl, "uv_vectors { 4, <0, 0>, <1, 0>, <1, 1>, <0, 1> }")) << t.sdl;
  EXPECT_TRUE(has(t.sdl, "image_map { exr \"texture_0.exr\" }")) << t.sdl;                // nearest
  EXPECT_TRUE(has(t.sdl, "image_map { exr \"texture_1.exr\" interpolate 2 } scale <0.3333333, 0.3333333, 1>"))
      << t.sdl;  // bilinear, 3 copies per unit
  // Texel (0, 0) is the image's top-left: the red corner of the gradient, stored as 8-bit
  // 230, 26, 26, sRGB-decoded to 0.7913, 0.0103, 0.0103 and lifted (round trip within 1e-3).
  const float* px = t.images[0].image.pixel(0, 0);
  EXPECT_NEAR(px[0], 0.7913, 2e-3);
  EXPECT_NEAR(px[1], 0.0103, 2e-3);
  EXPECT_NEAR(px[2], 0.0103, 2e-3);
}

TEST(PovTranslate, FidelityTableListsARepeatedStatementOnce) {
  FidelityTable t;
  t.add("a", Fidelity::Exact, "x");
  t.add("a", Fidelity::Exact, "x");
  t.add("a", Fidelity::Approximate, "x");
  EXPECT_EQ(t.items.size(), 2u);
}

TEST(BlockMean, AveragesBlocksAndKeepsPartialEdgeBlocks) {
  RgbImage img(3, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = static_cast<float>(x + 10 * y + 100 * c);
  const RgbImage b = blockMean(img, 2);
  ASSERT_EQ(b.width, 2);
  ASSERT_EQ(b.height, 1);
  EXPECT_FLOAT_EQ(b.pixel(0, 0)[0], (0 + 1 + 10 + 11) / 4.0f);
  EXPECT_FLOAT_EQ(b.pixel(1, 0)[0], (2 + 12) / 2.0f);
  EXPECT_FLOAT_EQ(b.pixel(1, 0)[2], (202 + 212) / 2.0f);
  EXPECT_THROW(blockMean(img, 0), std::invalid_argument);
}

// Every reference scene's generated SDL is valid POV-Ray 3.7: POV-Ray parses it and renders a
// small image of it without error (the suite test renders them at full size).
TEST(PovTranslate, EveryReferenceSceneParsesAndRendersInPovRay) {
  const fs::path dir = fs::path(SPECTRAL_SOURCE_DIR) / "refscenes";
  const fs::path work = fs::temp_directory_path() / fmt::format("pov_translate_test_{}", ::getpid());
  fs::create_directories(work);
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    const Scene s = loadScene(e.path().string());
    const PovTranslation t = translateToPov(s, {});
    { std::ofstream(work / "scene.pov") << t.sdl; }
    writePovImages(t, work);
    fs::remove(work / "out.exr");
    const ProcessResult r = runProcess({"povray", "-D", "-V", "+FE", "+Oout.exr", "+Iscene.pov", "+W24", "+H18", "-A"},
                                       work.string(), 120);
    EXPECT_EQ(r.exitCode, 0) << e.path() << "\n" << r.output.substr(r.output.size() > 3000 ? r.output.size() - 3000 : 0);
    EXPECT_TRUE(fs::exists(work / "out.exr")) << e.path();
    EXPECT_FALSE(has(r.output, "Parse Warning")) << e.path() << "\n" << r.output;
    ++n;
  }
  EXPECT_GE(n, 20);
  fs::remove_all(work);
}
