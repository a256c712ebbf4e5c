// Goniometric lights from IES LM-63 files: a file with a known candela table (written here)
// reproduces its values on a sphere around the light through the light interface, the type C
// symmetries unfold as LM-63 defines them, values between the angles are bilinear, and what is
// not supported is an error naming the file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "spectral/io/ies_file.h"
#include "spectral/models/goniometric.h"
#include "spectral/models/light_sources.h"
#include "spectral/scene/scene_loader.h"

using namespace spectral;

namespace {

constexpr double kPi = std::numbers::pi;

// 5 vertical × 3 horizontal angles, bilateral symmetry (0…180°), candela multiplier 2.
const char* kBilateral =
    "IESNA:LM-63-2002\n"
    "[TEST] synthetic table for the tests\n"
    "[MANUFAC] none\n"
    "TILT=NONE\n"
    "1 -1 2.0 5 3 1 2 0.1 0.1 0.0\n"
    "1.0 1.0 40\n"
    "0 45 90 135 180\n"
    "0 90 180\n"
    "100 80 50 20 0\n"
    "100 50 30 10 0\n"
    "100 30 20 5 0\n";
// γ = 0° is one direction for every C, so every row starts with the same value (and ends with 0).
const double kCandela[3][5] = {{100, 80, 50, 20, 0}, {100, 50, 30, 10, 0}, {100, 30, 20, 5, 0}};

std::filesystem::path tempDir() {
  const auto d = std::filesystem::temp_directory_path() / "spectral_ies_test";
  std::filesystem::create_directories(d);
  return d;
}
std::string writeIes(const std::string& name, const std::string& text) {
  const auto p = tempDir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// The direction of (γ, C) in the frame of axis a, reference x (C = 0°), y = a × x (C = 90°).
Imath::V3f direction(double gammaDeg, double cDeg, const Imath::V3f& a, const Imath::V3f& x) {
  const Imath::V3f y = a.cross(x);
  const double g = gammaDeg * kPi / 180, c = cDeg * kPi / 180;
  const Imath::V3f d = static_cast<float>(std::cos(g)) * a +
                       static_cast<float>(std::sin(g)) * (static_cast<float>(std::cos(c)) * x + static_cast<float>(std::sin(c)) * y);
  return d.normalized();
}

std::string errorOf(const std::string& text, const std::string& name) {
  try {
    (void)parseIes(text, name);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(IesFile, ParsesTheHeaderAndTheTable) {
  const IesFile f = parseIes(kBilateral, "t.ies");
  EXPECT_EQ(f.standard, "LM-63-2002");
  ASSERT_EQ(f.keywords.size(), 2u);
  EXPECT_EQ(f.keywords[0].first, "TEST");
  EXPECT_EQ(f.keywords[0].second, "synthetic table for the tests");
  EXPECT_EQ(f.candelaMultiplier, 2.0);
  EXPECT_EQ(f.lumensPerLamp, -1.0);
  EXPECT_EQ(f.unitsType, 2);
  EXPECT_EQ(f.inputWatts, 40.0);
  ASSERT_EQ(f.vertical.size(), 5u);
  ASSERT_EQ(f.horizontal.size(), 3u);
  EXPECT_EQ(f.candela[1 * 5 + 2], 30.0);
  const GoniometricTable t = f.table();
  // 0…180° unfolds to 0, 90, 180, 270, 360.
  ASSERT_EQ(t.horizontal.size(), 5u);
  EXPECT_FLOAT_EQ(t.horizontal[3], 270.0f);
  EXPECT_FLOAT_EQ(t.at(3, 1), 100.0f);  // C = 270° mirrors C = 90°: 50 cd × 2 at γ = 45°
  EXPECT_FLOAT_EQ(t.maxValue, 200.0f);
}

TEST(IesFile, ReproducesItsCandelaOnASphereAroundTheLight) {
  const std::string path = writeIes("bilateral.ies", kBilateral);
  const std::string scene = std::string(R"({"lights": [{"type": "goniometric", "position": [1, 2, 3],
      "direction": [0, 0, -1], "reference": [1, 0, 0], "attenuation": [1, 0, 0], "ies": ")") +
                            std::filesystem::path(path).filename().string() + R"("}]})";
  const Scene s = parseScene(scene, (tempDir() / "scene.json").string());
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  ASSERT_TRUE(l.is<GoniometricLight>());
  const GoniometricLight& g = *l.as<GoniometricLight>();
  const double R = 3.0;  // inverse-square attenuation: factor·R² = candela
  const double cs[3] = {0, 90, 180};
  const double gs[5] = {0, 45, 90, 135, 180};
  for (int h = 0; h < 3; ++h)
    for (int v = 0; v < 5; ++v)
      for (double mirror : {1.0, -1.0}) {  // C and 360° − C (the 0–180° plane's symmetry)
        const double c = mirror > 0 ? cs[h] : 360.0 - cs[h];
        const Imath::V3f d = direction(gs[v], c, g.direction, g.reference);
        const Imath::V3f P = g.position + static_cast<float>(R) * d;
        LightSample smp;
        ASSERT_TRUE(sampleLight(l, P, 0, 0.5f, 0.5f, smp));
        // Float directions through acos/atan2 near the table's knots: 1e-4 relative.
        EXPECT_NEAR(smp.factor * R * R, 2.0 * kCandela[h][v], 1e-4 * 2.0 * kCandela[h][v] + 1e-4)
            << "γ " << gs[v] << " C " << c;
      }
  // Between the knots: bilinear in (γ, C). γ = 22.5°, C = 45°: the mean of the four corners
  // (100, 80 at C = 0°; 100, 50 at C = 90°).
  const Imath::V3f P = g.position + static_cast<float>(R) * direction(22.5, 45, g.direction, g.reference);
  LightSample smp;
  ASSERT_TRUE(sampleLight(l, P, 0, 0.5f, 0.5f, smp));
  EXPECT_NEAR(smp.factor * R * R, 2.0 * (100 + 80 + 100 + 50) / 4.0, 1e-3);
}

TEST(IesFile, TypeCSymmetriesUnfold) {
  const std::vector<double> v{0, 90, 180};
  // Quadrant symmetry 0…90°: C = 90 + t and 90 − t, 180 + t, 360 − t all equal C = t.
  const GoniometricTable q = makeTypeCTable(v, {0, 30, 90}, {10, 5, 0, 20, 8, 0, 40, 9, 0}, 1.0, "q");
  for (double c : {30.0, 150.0, 210.0, 330.0}) EXPECT_NEAR(goniometricValue(q, 0.0f, static_cast<float>(c)), 20.0, 1e-4) << c;
  EXPECT_NEAR(goniometricValue(q, 45.0f, 90.0f), (40 + 9) / 2.0, 1e-4);
  EXPECT_NEAR(goniometricValue(q, 45.0f, 270.0f), (40 + 9) / 2.0, 1e-4);
  // Rotational symmetry: one horizontal angle.
  const GoniometricTable a = makeTypeCTable(v, {0}, {7, 3, 1}, 2.0, "a");
  for (double c : {0.0, 77.0, 300.0}) EXPECT_NEAR(goniometricValue(a, 135.0f, static_cast<float>(c)), 4.0, 1e-5);
  // 90…270°: symmetric about the 90–270° plane, C ↦ 180° − C.
  const GoniometricTable b = makeTypeCTable(v, {90, 180, 270}, {1, 1, 1, 2, 2, 2, 3, 3, 3}, 1.0, "b");
  EXPECT_NEAR(goniometricValue(b, 10.0f, 0.0f), 2.0, 1e-5);    // 0° ↦ 180°
  EXPECT_NEAR(goniometricValue(b, 10.0f, 45.0f), 1.5, 1e-5);   // 45° ↦ 135°, between 90° and 180°
  EXPECT_NEAR(goniometricValue(b, 10.0f, 315.0f), 2.5, 1e-5);  // 315° ↦ 225°
  // Full 0…360° with the last angle below 360°: continued periodically.
  const GoniometricTable f = makeTypeCTable(v, {0, 120, 240}, {0, 0, 0, 3, 3, 3, 6, 6, 6}, 1.0, "f");
  EXPECT_NEAR(goniometricValue(f, 90.0f, 300.0f), 3.0, 1e-5);  // halfway from 240° (6) to 360° (0)
  // A 0…90° vertical range: nothing above the horizontal plane.
  const GoniometricTable d = makeTypeCTable({0, 45, 90}, {0}, {4, 2, 1}, 1.0, "d");
  EXPECT_EQ(goniometricValue(d, 100.0f, 0.0f), 0.0f);
  EXPECT_NEAR(goniometricValue(d, 67.5f, 0.0f), 1.5, 1e-5);
}

TEST(IesFile, UnsupportedOrMalformedIsAnErrorWithFileAndLine) {
  std::string s = kBilateral;
  // Type A photometry (3) on line 5.
  std::string typeA = s;
  typeA.replace(typeA.find("1 -1 2.0 5 3 1 2"), 16, "1 -1 2.0 5 3 3 2");
  const std::string ea = errorOf(typeA, "lamp.ies");
  EXPECT_NE(ea.find("lamp.ies:5:"), std::string::npos) << ea;
  EXPECT_NE(ea.find("type A"), std::string::npos) << ea;
  // TILT=INCLUDE on line 4.
  std::string tilt = s;
  tilt.replace(tilt.find("TILT=NONE"), 9, "TILT=INCLUDE");
  const std::string et = errorOf(tilt, "lamp.ies");
  EXPECT_NE(et.find("lamp.ies:4:"), std::string::npos) << et;
  EXPECT_NE(et.find("not supported"), std::string::npos) << et;
  // A horizontal range LM-63 does not define (0…120°): points at the last horizontal angle (line 8).
  std::string range = s;
  range.replace(range.find("0 90 180\n"), 9, "0 90 120\n");
  const std::string er = errorOf(range, "lamp.ies");
  EXPECT_NE(er.find("lamp.ies:8:"), std::string::npos) << er;
  EXPECT_NE(er.find("horizontal"), std::string::npos) << er;
  // A word where a number belongs (line 10).
  std::string word = s;
  word.replace(word.find("100 50 30"), 3, "1x0");
  const std::string ew = errorOf(word, "lamp.ies");
  EXPECT_NE(ew.find("lamp.ies:10:"), std::string::npos) << ew;
  EXPECT_NE(ew.find("'1x0'"), std::string::npos) << ew;
  // Too few values.
  const std::string eshort = errorOf(s.substr(0, s.size() - 6), "lamp.ies");
  EXPECT_NE(eshort.find("end of file"), std::string::npos) << eshort;
  // Angles out of order (line 7).
  std::string order = s;
  order.replace(order.find("0 45 90 135 180"), 15, "0 90 45 135 180");
  const std::string eo = errorOf(order, "lamp.ies");
  EXPECT_NE(eo.find("lamp.ies:7:"), std::string::npos) << eo;
  // No TILT line at all.
  EXPECT_NE(errorOf("hello\nworld\n", "x.ies").find("TILT"), std::string::npos);
  // A missing file, through the scene: the scene position and the file.
  try {
    (void)parseScene(R"({"lights": [{"type": "goniometric", "position": [0, 0, 0], "ies": "nope.ies"}]})", "/tmp/s.json");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.jsonPath(), "/lights/0/ies");
    EXPECT_NE(std::string(e.what()).find("nope.ies"), std::string::npos) << e.what();
  }
}

TEST(IesFile, LM63Of1995AndOlderFormats) {
  std::string s = kBilateral;
  s.replace(0, 16, "IESNA:LM-63-1995");
  const IesFile f = parseIes(s, "a.ies");
  EXPECT_EQ(f.standard, "LM-63-1995");
  // LM-63-1986: no format line, free label lines; ballast-lamp factor 0.5 halves every value.
  std::string old = "Old luminaire\nanother label\n" + s.substr(s.find("TILT"));
  old.replace(old.find("1.0 1.0 40"), 10, "1.0 0.5 40");
  const IesFile g = parseIes(old, "b.ies");
  EXPECT_EQ(g.standard, "LM-63-1986");
  EXPECT_EQ(g.keywords[0].second, "Old luminaire");
  EXPECT_FLOAT_EQ(g.table().at(0, 0), 100.0f);  // 100 × 2 × 0.5
}
