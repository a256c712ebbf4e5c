// The global models' scene keys (FORMAT.md, "materials: transmission and media" and "render"):
// parsed into Material::optics and RenderSettings, and bad values rejected with the key's path.
#include <gtest/gtest.h>

#include <string>

#include "scene_test_util.h"

using namespace spectral;

namespace {

std::string withMaterial(const std::string& material, const std::string& render = "{}") {
  return R"({"materials": {"g": )" + material + R"(},
 "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "g"}],
 "render": )" + render + "}";
}

}  // namespace

TEST(GlobalKeys, TransmissionKeysFillTheOptics) {
  const Scene s = parseScene(withMaterial(R"({"ks": 1, "ior": "N-BK7", "kt": {"samples": [[400, 0.9], [700, 0.5]]},
      "p": 30, "absorption": 0.25, "filter_r": 0.9, "filter_t": {"samples": [[400, 0.8], [700, 0.6]]},
      "hall_transmission_coefficient": "kt"})",
                                             R"({"algorithm": "hall", "threshold": 0.01, "max_depth": 9, "dispersion": "hero",
                                                 "filter": {"type": "mitchell", "radius": 1.5, "b": 0.2, "c": 0.4}})"),
                             "t.json");
  const Material& m = s.materials[0];
  EXPECT_TRUE(m.optics.transmits());
  EXPECT_NEAR(m.optics.kt(400), 0.9f, 1e-6f);
  EXPECT_NEAR(m.optics.ktMean, (0.9f * 40 + 0.5f * 130 + (0.9f + 0.5f) / 2 * 300) / 470.0f, 2e-3f);  // held ends, linear between
  EXPECT_EQ(m.optics.p, 30.0f);
  EXPECT_EQ(m.optics.absorption.constantValue(), 0.25f);
  EXPECT_NEAR(m.optics.filterR(550), 0.9f, 1e-6f);
  EXPECT_NEAR(m.optics.filterT(550), 0.7f, 1e-6f);
  EXPECT_EQ(m.optics.hallTransmission, HallTransmissionCoefficient::Kt);
  EXPECT_EQ(m.optics.transparency, TransparencyMode::None);
  EXPECT_TRUE(m.ior.isDispersive());
  EXPECT_EQ(s.render.algorithm, GlobalAlgorithm::Hall);
  EXPECT_EQ(s.render.threshold, 0.01f);
  EXPECT_EQ(s.render.maxDepth, 9);
  EXPECT_EQ(s.render.dispersion, DispersionMode::Hero);
  EXPECT_EQ(s.render.filter.type, PixelFilterType::Mitchell);
  EXPECT_EQ(s.render.filter.radius, 1.5f);
  EXPECT_EQ(s.render.filter.b, 0.2f);
  EXPECT_EQ(s.render.filter.c, 0.4f);
}

TEST(GlobalKeys, DefaultsAndShortForms) {
  const Scene s = parseScene(withMaterial(R"({"kt": 0.5, "filter": 0.8, "transparency": "screen_door", "ior": "pov:1.5,1.1"})",
                                          R"({"algorithm": "whitted", "filter": "gaussian"})"),
                             "t.json");
  const MaterialOptics& o = s.materials[0].optics;
  EXPECT_EQ(o.transparency, TransparencyMode::ScreenDoor);
  EXPECT_EQ(o.hallTransmission, HallTransmissionCoefficient::Ks);  // the lecture's form by default
  EXPECT_FLOAT_EQ(o.ktMean, 0.5f);
  EXPECT_EQ(o.filterR.constantValue(), 0.8f);
  EXPECT_EQ(o.filterT.constantValue(), 0.8f);
  EXPECT_EQ(s.materials[0].ior.kind(), Ior::Kind::PovRay);
  EXPECT_EQ(s.render.filter.type, PixelFilterType::Gaussian);
  EXPECT_EQ(s.render.filter.radius, 1.5f);
  EXPECT_EQ(s.render.filter.sigma, 0.5f);
  const Scene d = parseScene(withMaterial("{}"), "t.json");
  EXPECT_FALSE(d.materials[0].optics.transmits());
  EXPECT_EQ(d.render.algorithm, GlobalAlgorithm::Local);
  EXPECT_EQ(d.render.threshold, kDefaultPathThreshold);
  EXPECT_EQ(d.render.filter.type, PixelFilterType::Box);
  EXPECT_EQ(d.render.filter.radius, 0.5f);
  EXPECT_EQ(d.render.dispersion, DispersionMode::Split);
}

TEST(GlobalKeys, BadValuesNameTheKey) {
  struct Case {
    std::string text, pointer, words;
  };
  const std::vector<Case> cases{
      {withMaterial(R"({"kt": 1.5})"), "/materials/g/kt", "0..1"},
      {withMaterial(R"({"filter_t": 2})"), "/materials/g/filter_t", "0..1"},
      {withMaterial(R"({"kt": 0.5, "filter": 0.5, "filter_r": 0.5})"), "/materials/g/filter_r", "not both"},
      {withMaterial(R"({"transparency": "filtered"})"), "/materials/g/transparency", "kt"},
      {withMaterial(R"({"kt": 0.5, "transparency": "screendoor"})"), "/materials/g/transparency", "screen_door"},
      {withMaterial(R"({"kt": 0.5, "ior": "gold"})"), "/materials/g/kt", "conductor"},
      {withMaterial(R"({"kt": 0.5, "hall_transmission_coefficient": "kd"})"), "/materials/g/hall_transmission_coefficient", "ks"},
      {withMaterial(R"({"p": 0})"), "/materials/g/p", "positive"},
      {withMaterial("{}", R"({"algorithm": "whited"})"), "/render/algorithm", "whitted"},
      {withMaterial("{}", R"({"threshold": 1})"), "/render/threshold", "threshold"},
      {withMaterial("{}", R"({"dispersion": "spilt"})"), "/render/dispersion", "split"},
      {withMaterial("{}", R"({"filter": "lanczos"})"), "/render/filter", "mitchell"},
      {withMaterial("{}", R"({"filter": {"type": "box", "sigma": 1}})"), "/render/filter/sigma", "sigma"},
      {withMaterial("{}", R"({"filter": {"type": "gaussian", "radius": 100}})"), "/render/filter/radius", "radius"},
  };
  for (const Case& c : cases) {
    const SceneError e = test::sceneError(c.text);
    EXPECT_EQ(e.jsonPath(), c.pointer) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
  }
}
