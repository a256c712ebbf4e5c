// Every spectrum form of the scene file, checked against published tables and closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_test_util.h"
#include "spectral/color/colorimetry.h"
#include "spectral/color/rgb_colorspace.h"

namespace spectral {
namespace {

using test::sceneError;

// A spectrum as a material's kd (surface coefficient: the reflectance RGB lift).
Spectrum surface(const std::string& spec, const std::string& spectra = "{}", const std::string& path = "t.json") {
  const Scene s = parseScene(R"({"spectra": )" + spectra + R"(, "materials": {"m": {"kd": )" + spec + "}}}", path);
  return s.materials.at(0).kd;
}
// A spectrum as an ambient light's E_a (light: the illuminant RGB lift).
Spectrum light(const std::string& spec, const std::string& spectra = "{}") {
  const Scene s = parseScene(R"({"spectra": )" + spectra + R"(, "lights": [{"type": "ambient", "Ea": )" + spec + "}]}", "t.json");
  return s.lights.at(0).intensity;
}

// Planck's law written out here, independently of spectral/core (CODATA 2018 exact constants).
double planckRef(double nm, double T) {
  const double h = 6.62607015e-34, c = 299792458.0, k = 1.380649e-23, l = nm * 1e-9;
  return 2 * h * c * c / std::pow(l, 5) / (std::exp(h * c / (l * k * T)) - 1) * 1e-9;  // per nm
}

TEST(SpectrumForms, Number) {
  const Spectrum s = surface("0.8");
  for (float l : {360.0f, 555.0f, 830.0f}) EXPECT_FLOAT_EQ(s(l), 0.8f);
}

// Luminance in the film's units: Y of a constant 1 is 1.
double luminanceY(const Spectrum& s) { return emissionToXyz(s, Observer::CIE1931_2deg).y; }

TEST(SpectrumForms, Illuminant) {
  // Default: the CIE table's shape at luminance Y = 1, times the scale. Shape from the CIE D65
  // table (CIE 015:2018 Table 5): 100.000 at 560 nm, 109.354 at 500 nm, 82.7549 at 400 nm.
  // Float storage: 1e-5 relative.
  const Spectrum s = light(R"({"illuminant": "D65", "scale": 0.05})");
  EXPECT_NEAR(luminanceY(s), 0.05, 0.05 * 1e-5);
  EXPECT_NEAR(s(500.0f) / s(560.0f), 1.09354, 1e-5);
  EXPECT_NEAR(s(400.0f) / s(560.0f), 0.827549, 1e-5);
  // "normalize": false keeps the table's own values.
  const Spectrum raw = light(R"({"illuminant": "D65", "scale": 0.05, "normalize": false})");
  EXPECT_NEAR(raw(560.0f), 5.0, 5e-5);
  EXPECT_NEAR(raw(500.0f), 109.354 * 0.05, 1e-4);
  // CIE illuminant A: 100 at 560 nm by definition.
  EXPECT_NEAR(surface(R"({"illuminant": "A", "normalize": false})")(560.0f), 100.0, 1e-3);
  EXPECT_NEAR(luminanceY(surface(R"({"illuminant": "A"})")), 1.0, 1e-5);
}

TEST(SpectrumForms, Blackbody) {
  // Planck's shape at Y = 1: the ratio to the closed form is the same at every wavelength.
  const Spectrum s = light(R"({"blackbody": 3200})");
  EXPECT_NEAR(luminanceY(s), 1.0, 1e-5);
  const double k = s(555.0f) / planckRef(555, 3200);
  for (double nm : {400.0, 500.0, 700.0, 800.0}) EXPECT_NEAR(s(static_cast<float>(nm)) / planckRef(nm, 3200) / k, 1.0, 1e-5);
  // Unnormalised: spectral radiance in W·sr⁻¹·m⁻²·nm⁻¹.
  const Spectrum h = light(R"({"blackbody": 5000, "scale": 0.5, "normalize": false})");
  EXPECT_NEAR(h(500.0f) / planckRef(500, 5000), 0.5, 1e-5);
  // Too cold to be seen: nothing to normalise.
  const SceneError e = sceneError(R"({"lights": [{"type": "ambient", "Ea": {"blackbody": 50}}]})");
  EXPECT_NE(e.message().find("no luminance"), std::string::npos) << e.what();
}

TEST(SpectrumForms, Daylight) {
  // D65 is CIE daylight at 6504 K; the published table rounds M1, M2 to three decimals, so the
  // computed curve agrees with the table to about 1e-3 relative.
  const Spectrum s = light(R"({"daylight": 6504, "normalize": false})");
  EXPECT_NEAR(s(560.0f), 100.0, 0.1);
  EXPECT_NEAR(s(500.0f) / 109.354, 1.0, 2e-3);
  EXPECT_NEAR(s(400.0f) / 82.7549, 1.0, 2e-3);
  EXPECT_NEAR(luminanceY(light(R"({"daylight": 5000})")), 1.0, 1e-5);
}

TEST(SpectrumForms, LightFormsShareOneScale) {
  // A white light written as the CIE table or as rgb (1, 1, 1) in lin_rec709 (white D65) is the
  // same light: both at Y = 1; the lift's flat grey agrees with the table to its 1e-3 accuracy.
  const Spectrum table = light(R"({"illuminant": "D65"})");
  const Spectrum rgb = light(R"({"rgb": [1, 1, 1]})");
  EXPECT_NEAR(luminanceY(rgb), 1.0, 1e-3);
  for (float l : {400.0f, 450.0f, 500.0f, 560.0f, 600.0f, 700.0f}) EXPECT_NEAR(rgb(l) / table(l), 1.0, 2e-3) << l;
}

TEST(SpectrumForms, RgbReflectanceRoundTrips) {
  // The lift's own accuracy target (round trip within 1e-3 in linear sRGB under D65, RgbToSpectrum tests).
  const Imath::V3d rgb(0.5, 0.1, 0.1);
  const Spectrum s = surface(R"({"rgb": [0.5, 0.1, 0.1]})");
  EXPECT_EQ(s.kind(), Spectrum::Kind::Sigmoid);
  for (int l = 360; l <= 830; l += 10) {
    EXPECT_GE(s(float(l)), 0.0f);
    EXPECT_LE(s(float(l)), 1.0f);
  }
  const Imath::V3d back = colorSpace("lin_rec709").fromXyz(reflectanceToXyz(s, illuminant("D65")) / 100.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], rgb[i], 1e-3);
}

TEST(SpectrumForms, RgbAcesCg) {
  const Imath::V3d rgb(0.2, 0.6, 0.3);
  const Spectrum s = surface(R"({"rgb": [0.2, 0.6, 0.3], "space": "acescg"})");
  const RgbColorSpace& cs = colorSpace("acescg");
  const Imath::V3d back = cs.fromXyz(reflectanceToXyz(s, illuminant(cs.whiteName)) / 100.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], rgb[i], 1e-3);  // the lift's 1e-3 target
}

TEST(SpectrumForms, RgbIlluminantLiftForLights) {
  // rgb (1, 1, 1) on a light is the colour space's white: proportional to D65 for lin_rec709.
  const Spectrum s = light(R"({"rgb": [1, 1, 1]})");
  const Spectrum d65 = illuminant("D65");
  const double k = s(560.0f) / d65(560.0f);
  EXPECT_GT(k, 0.0);
  // The sigmoid of a grey is flat to the lift's 1e-3 accuracy.
  for (float l : {400.0f, 450.0f, 500.0f, 600.0f, 700.0f}) EXPECT_NEAR(s(l) / d65(l) / k, 1.0, 1e-3);
  const Chromaticity xy = xyOf(emissionToXyz(s));
  // D65 white point x, y = 0.31271, 0.32902 (CIE 015:2018 Table 2 at 4 decimals: 0.3127, 0.3290).
  EXPECT_NEAR(xy.x, 0.31271, 1e-3);
  EXPECT_NEAR(xy.y, 0.32902, 1e-3);
  // A light may be brighter than 1: the illuminant lift is unbounded.
  EXPECT_NO_THROW(light(R"({"rgb": [4, 2, 1]})"));
  // An explicit lift overrides the use's.
  EXPECT_NO_THROW(surface(R"({"rgb": [3, 1, 1], "lift": "unbounded"})"));
}

TEST(SpectrumForms, Samples) {
  const Spectrum s = surface(R"({"samples": [[400, 0.2], [500, 0.6], [600, 0.4]]})");
  EXPECT_FLOAT_EQ(s(450.0f), 0.4f);   // linear between knots
  EXPECT_FLOAT_EQ(s(550.0f), 0.5f);
  EXPECT_FLOAT_EQ(s(360.0f), 0.2f);   // holds the end values by default
  EXPECT_FLOAT_EQ(s(800.0f), 0.4f);
  const Spectrum z = surface(R"({"samples": [[400, 0.2], [600, 0.4]], "outside": "zero", "scale": 2})");
  EXPECT_FLOAT_EQ(z(500.0f), 0.6f);
  EXPECT_FLOAT_EQ(z(380.0f), 0.0f);
  EXPECT_FLOAT_EQ(z(700.0f), 0.0f);
}

TEST(SpectrumForms, FileRelativeToTheScene) {
  const auto dir = test::tempDir("spectrum_file");
  test::writeFile(dir / "k.csv", "wavelength_nm,value\n400,0.1\n700,0.7\n");
  test::writeFile(dir / "multi.csv", "nm,first,second\n400,0.1,0.9\n700,0.3,0.3\n");
  const std::string scenePath = (dir / "scene.json").string();
  EXPECT_FLOAT_EQ(surface(R"({"file": "k.csv"})", "{}", scenePath)(550.0f), 0.4f);
  EXPECT_FLOAT_EQ(surface(R"({"file": "multi.csv", "column": 2})", "{}", scenePath)(400.0f), 0.9f);
  EXPECT_FLOAT_EQ(surface(R"({"file": "multi.csv", "column": "first", "scale": 10})", "{}", scenePath)(700.0f), 3.0f);
  // The path is relative to the scene file, not to the working directory.
  const SceneError e = sceneError(R"({"materials": {"m": {"kd": {"file": "k.csv"}}}})", "elsewhere/scene.json");
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd/file");
  EXPECT_NE(e.message().find("cannot read spectrum file 'k.csv'"), std::string::npos) << e.what();
}

TEST(SpectrumForms, NamedEntries) {
  const std::string spectra = R"({"warm": {"blackbody": 3200, "normalize": false}, "dim": {"spectrum": "warm", "scale": 0.25},
                                 "tint": {"rgb": [0.2, 0.4, 0.9]}})";
  const Spectrum warm = light(R"("warm")", spectra);
  EXPECT_NEAR(warm(600.0f) / planckRef(600, 3200), 1.0, 1e-5);
  EXPECT_NEAR(light(R"("dim")", spectra)(600.0f) / planckRef(600, 3200), 0.25, 1e-5);
  EXPECT_NEAR(light(R"({"spectrum": "dim", "scale": 2})", spectra)(600.0f) / planckRef(600, 3200), 0.5, 1e-5);
  // A named rgb entry is lifted per use: bounded on a surface, × the white on a light.
  EXPECT_LE(surface(R"("tint")", spectra)(460.0f), 1.0f);
  const Spectrum asLight = light(R"("tint")", spectra);
  const Spectrum lifted = surface(R"({"rgb": [0.2, 0.4, 0.9], "lift": "illuminant"})");
  for (float l : {400.0f, 460.0f, 550.0f, 650.0f}) EXPECT_FLOAT_EQ(asLight(l), lifted(l));
  EXPECT_NE(asLight(460.0f), surface(R"("tint")", spectra)(460.0f));
}

TEST(SpectrumForms, Errors) {
  SceneError e = sceneError(R"({"materials": {"m": {"kd": {"rgbb": [1, 0, 0]}}}})");
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd/rgbb");
  EXPECT_NE(e.message().find("did you mean 'rgb'?"), std::string::npos) << e.what();

  e = sceneError(R"({"materials": {"m": {"kd": [1, 0, 0]}}})");
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd");
  EXPECT_NE(e.message().find("expected a number or an object with one of: illuminant, blackbody, rgb, samples, file"),
            std::string::npos)
      << e.what();

  e = sceneError(R"({"materials": {"m": {"kd": {"rgb": [1, 0, 0], "blackbody": 3000}}}})");
  EXPECT_NE(e.message().find("both"), std::string::npos) << e.what();

  e = sceneError(R"({"materials": {"m": {"kd": {"rgb": [1.5, 0, 0]}}}})");
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd/rgb/0");
  EXPECT_NE(e.message().find("[0, 1]"), std::string::npos) << e.what();

  e = sceneError(R"({"materials": {"m": {"kd": {"rgb": [0.5, 0, 0], "space": "acesgc"}}}})");
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd/space");
  EXPECT_NE(e.message().find("did you mean 'acescg'?"), std::string::npos) << e.what();

  e = sceneError(R"({"lights": [{"type": "ambient", "Ea": {"illuminant": "D6S"}}]})");
  EXPECT_EQ(e.jsonPath(), "/lights/0/Ea/illuminant");
  EXPECT_NE(e.message().find("did you mean 'D65'?"), std::string::npos) << e.what();

  e = sceneError(R"({"spectra": {"warm": 1}, "lights": [{"type": "ambient", "Ea": "wram"}]})");
  EXPECT_EQ(e.jsonPath(), "/lights/0/Ea");
  EXPECT_NE(e.message().find("unknown spectrum 'wram' (did you mean 'warm'?)"), std::string::npos) << e.what();

  // An entry that fails only for one use names the entry and the use.
  e = sceneError(R"({"spectra": {"bright": {"rgb": [2, 1, 1]}},
                     "lights": [{"type": "ambient", "Ea": "bright"}], "materials": {"m": {"kd": "bright"}}})");
  EXPECT_EQ(e.jsonPath(), "/spectra/bright/rgb/0");
  EXPECT_NE(e.message().find("(as used at /materials/m/kd)"), std::string::npos) << e.what();

  e = sceneError(R"({"lights": [{"type": "ambient", "Ea": "D65"}]})");
  EXPECT_NE(e.message().find(R"({"illuminant": "D65"})"), std::string::npos) << e.what();

  e = sceneError(R"({"spectra": {"a": "b", "b": {"spectrum": "a"}}, "lights": [{"type": "ambient", "Ea": "a"}]})");
  EXPECT_NE(e.message().find("refers to itself"), std::string::npos) << e.what();

  e = sceneError(R"({"materials": {"m": {"kd": {"samples": [[500, 0.1], [450, 0.2]]}}}})");
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd/samples/1/0");

  e = sceneError(R"({"materials": {"m": {"kd": -0.5}}})");
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd");

  e = sceneError(R"({"lights": [{"type": "ambient", "Ea": {"blackbody": -5}}]})");
  EXPECT_EQ(e.jsonPath(), "/lights/0/Ea/blackbody");

  e = sceneError(R"({"lights": [{"type": "ambient", "Ea": {"daylight": 2000}}]})");
  EXPECT_NE(e.message().find("4000 to 25000"), std::string::npos) << e.what();

  e = sceneError(R"({"lights": [{"type": "ambient", "Ea": {"blackbody": 3000, "scael": 2}}]})");
  EXPECT_EQ(e.jsonPath(), "/lights/0/Ea/scael");
  EXPECT_NE(e.message().find("did you mean 'scale'?"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace spectral
