// The scene file: the issue's demo scene, the structures it fills, and the defaults.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_test_util.h"
#include "spectral/color/colorimetry.h"

namespace spectral {
namespace {

double planckRef(double nm, double T) {  // Planck's law, CODATA 2018 constants, per nm
  const double h = 6.62607015e-34, c = 299792458.0, k = 1.380649e-23, l = nm * 1e-9;
  return 2 * h * c * c / std::pow(l, 5) / (std::exp(h * c / (l * k * T)) - 1) * 1e-9;
}

TEST(SceneLoader, DemoScene) {
  const Scene s = loadScene(SPECTRAL_SOURCE_DIR "/scenes/demo.json");
  EXPECT_EQ(s.camera.position, Vec3(0, 1, -5));
  EXPECT_EQ(s.camera.lookAt, Vec3(0, 1, 0));
  EXPECT_EQ(s.camera.up, Vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(s.camera.fovDeg, 40.0f);
  EXPECT_EQ(s.camera.width, 320);
  EXPECT_EQ(s.camera.height, 240);

  // "warm": a 3200 K blackbody, Planck's shape at luminance Y = 1 (float storage: 1e-5 relative).
  ASSERT_EQ(s.spectra.count("warm"), 1u);
  EXPECT_EQ(s.spectra.at("warm").kind(), Spectrum::Kind::Blackbody);
  EXPECT_FLOAT_EQ(s.spectra.at("warm").temperature(), 3200.0f);

  ASSERT_EQ(s.materials.size(), 2u);  // "red" and the plane's inline material
  const Material& red = s.materials[0];
  EXPECT_EQ(red.name, "red");
  EXPECT_TRUE(std::holds_alternative<PhongModel>(red.model));
  EXPECT_FLOAT_EQ(red.ks(550.0f), 0.3f);
  EXPECT_FLOAT_EQ(red.m, 40.0f);
  // kd = rgb (0.5, 0.1, 0.1) lifted to a reflectance: red, so long wavelengths reflect most.
  EXPECT_GT(red.kd(650.0f), red.kd(450.0f));
  EXPECT_LE(red.kd(650.0f), 1.0f);
  EXPECT_FLOAT_EQ(red.ka(600.0f), red.kd(600.0f));  // same colour written twice
  const Imath::V3d lin = colorSpace("lin_rec709").fromXyz(reflectanceToXyz(red.kd, illuminant("D65")) / 100.0);
  EXPECT_NEAR(lin.x, 0.5, 1e-3);  // the RGB lift's round-trip target (1e-3)
  EXPECT_NEAR(lin.y, 0.1, 1e-3);
  const Material& plane = s.materials[1];
  EXPECT_FLOAT_EQ(plane.kd(500.0f), 0.8f);
  EXPECT_TRUE(plane.ks.isZero());
  EXPECT_TRUE(plane.ka.isZero());

  ASSERT_EQ(s.lights.size(), 2u);
  const Light& amb = s.lights[0];
  EXPECT_TRUE(amb.is<AmbientLight>());
  // D65 × 0.05: luminance 0.05 of the film's white; the CIE table's shape, 117.812 at 460 nm
  // against 100.000 at 560 nm (CIE 015:2018 Table 5).
  EXPECT_NEAR(emissionToXyz(amb.intensity).y, 0.05, 0.05 * 1e-5);
  EXPECT_NEAR(amb.intensity(460.0f) / amb.intensity(560.0f), 1.17812, 1e-5);
  const Light& pt = s.lights[1];
  ASSERT_TRUE(pt.is<PointLight>());
  const PointLight& ptp = *pt.as<PointLight>();
  EXPECT_EQ(pt.name, "lights[1]");
  EXPECT_EQ(ptp.position, Vec3(2, 4, -3));
  EXPECT_NEAR(emissionToXyz(pt.intensity).y, 1.0, 1e-5);
  const double k = pt.intensity(555.0f) / planckRef(555, 3200);
  for (double nm : {400.0, 480.0, 650.0, 780.0}) EXPECT_NEAR(pt.intensity(float(nm)) / planckRef(nm, 3200) / k, 1.0, 1e-5);
  EXPECT_EQ(ptp.attenuation.c, (std::array<float, 3>{0, 0, 1}));
  EXPECT_FLOAT_EQ(ptp.attenuation.at(7.0f), 1.0f);

  ASSERT_EQ(s.shapes.size(), 2u);
  EXPECT_EQ(s.shapes[0].type, ShapeType::Sphere);
  EXPECT_EQ(s.shapes[0].center, Vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(s.shapes[0].radius, 1.0f);
  EXPECT_EQ(s.shapes[0].material, 0);
  EXPECT_EQ(s.shapes[0].name, "objects[0]");
  EXPECT_EQ(s.shapes[1].type, ShapeType::Plane);
  EXPECT_EQ(s.shapes[1].normal, Vec3(0, 1, 0));
  EXPECT_EQ(s.shapes[1].material, 1);

  EXPECT_EQ(s.render.wavelengths, 8);
  EXPECT_EQ(s.render.spp, 16);
  EXPECT_EQ(s.render.seed, 1u);
  EXPECT_EQ(s.render.sampling, WavelengthSampling::Visible);
  EXPECT_FALSE(s.render.white.has_value());
}

TEST(SceneLoader, EveryKeyAndType) {
  const auto dir = test::tempDir("every_key");
  const std::string text = R"({
  "description": "all of it",
  // comments are allowed
  "camera": {"position": [1, 2, 3], "look_at": [0, 0, 0], "up": [0, 0, 2], "fov": 60, "resolution": [64, 32]},
  "spectra": {"sky": {"daylight": 8000, "scale": 0.01}},
  "materials": {"shiny": {"model": "blinn-phong", "kd": 0.2, "ks": {"samples": [[400, 0.1], [700, 0.9]]}, "m": 100,
                          "emission": {"blackbody": 2000, "scale": 1e-3}},
                "flat": {"model": "lambert", "kd": 0.5}},
  "lights": [{"type": "directional", "direction": [0, -2, 0], "I": "sky", "name": "sun"},
             {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "I": 100, "exponent": 8, "angle": 30,
              "attenuation": [1, 0, 0]},
             {"type": "point", "position": [1, 1, 1], "I": {"rgb": [1, 0.5, 0.25]}}],
  "objects": [{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
               "normals": [[0, 0, 3], [0, 0, 1], [0, 0, 1]], "material": "shiny"},
              {"type": "quad", "corner": [0, 0, 0], "edge1": [1, 0, 0], "edge2": [0, 1, 0], "material": "flat"}],
  "render": {"wavelengths": 16, "spp": 4, "seed": 4294967295, "sampling": "even", "max_depth": 3,
             "color_space": "acescg", "observer": "1964", "white": {"illuminant": "D50"}, "adaptation": "cat16"}
})";
  const Scene s = parseScene(text, (dir / "s.json").string());
  EXPECT_EQ(s.description, "all of it");
  EXPECT_EQ(s.camera.up, Vec3(0, 0, 1));  // normalised
  EXPECT_EQ(s.camera.width, 64);
  EXPECT_TRUE(std::holds_alternative<BlinnPhongModel>(s.materials[0].model));
  EXPECT_FLOAT_EQ(s.materials[0].ks(550.0f), 0.5f);
  EXPECT_FALSE(s.materials[0].emission.isZero());
  EXPECT_TRUE(std::holds_alternative<LambertModel>(s.materials[1].model));
  ASSERT_TRUE(s.lights[0].is<DirectionalLight>());
  EXPECT_EQ(s.lights[0].name, "sun");
  EXPECT_EQ(s.lights[0].as<DirectionalLight>()->direction, Vec3(0, -1, 0));
  ASSERT_TRUE(s.lights[1].is<SpotLight>());
  const SpotLight& spot = *s.lights[1].as<SpotLight>();
  EXPECT_FLOAT_EQ(spot.exponent, 8.0f);
  EXPECT_FLOAT_EQ(spot.angleDeg, 30.0f);
  EXPECT_FLOAT_EQ(spot.attenuation.at(2.0f), 0.25f);  // 1/(1·r²)
  EXPECT_EQ(s.shapes[0].type, ShapeType::Mesh);
  EXPECT_EQ(s.shapes[0].normals[0], Vec3(0, 0, 1));
  EXPECT_EQ(s.shapes[1].type, ShapeType::Quad);
  EXPECT_EQ(s.render.wavelengths, 16);
  EXPECT_EQ(s.render.seed, 4294967295u);
  EXPECT_EQ(s.render.sampling, WavelengthSampling::Even);
  EXPECT_EQ(s.render.maxDepth, 3);
  EXPECT_EQ(s.render.colorSpace, "acescg");
  EXPECT_EQ(s.render.observer, Observer::CIE1964_10deg);
  ASSERT_TRUE(s.render.white.has_value());
  // CIE D50's white point x, y = 0.34567, 0.35850 (CIE 015:2018 Table 2); the 5 nm sum of the
  // S0/S1/S2 reconstruction reproduces it to about 1e-4.
  const Chromaticity w = xyOf(emissionToXyz(*s.render.white));
  EXPECT_NEAR(w.x, 0.34567, 3e-4);
  EXPECT_NEAR(w.y, 0.35850, 3e-4);
  EXPECT_EQ(s.render.adaptation, AdaptationMethod::CAT16);
  EXPECT_EQ(s.spectra.count("sky"), 1u);
}

TEST(SceneLoader, Defaults) {
  const Scene s = parseScene("{}", "empty.json");
  const Camera c;
  EXPECT_EQ(s.camera.position, c.position);
  EXPECT_EQ(s.camera.width, 320);
  EXPECT_TRUE(s.shapes.empty());
  EXPECT_EQ(s.render.wavelengths, 8);
  EXPECT_EQ(s.render.colorSpace, "lin_rec709");
}

// A "box" becomes its 12-triangle mesh in world space, every face counter-clockwise seen from
// outside (its normal points away from the centre), and keeps its corners and transform for
// exporters; max ≤ min in any axis is an error at /objects/0/max.
TEST(SceneLoader, BoxIsAClosedOutwardMesh) {
  const Scene s = parseScene(R"({"materials": {"m": {"kd": 0.5}},
    "objects": [{"type": "box", "min": [-1, 0, -2], "max": [1, 3, 2], "material": "m",
                 "transform": {"rotate": {"axis": [0, 1, 0], "angle": 30}, "translate": [5, 0, 0]}}]})",
                             "box.json");
  ASSERT_EQ(s.shapes.size(), 1u);
  const Shape& b = s.shapes[0];
  EXPECT_EQ(b.type, ShapeType::Mesh);
  ASSERT_TRUE(b.box.has_value());
  EXPECT_EQ((*b.box)[0], Vec3(-1, 0, -2));
  EXPECT_EQ((*b.box)[1], Vec3(1, 3, 2));
  ASSERT_EQ(b.positions.size(), 8u);
  ASSERT_EQ(b.triangles.size(), 12u);
  Vec3 centre(0.0f);
  for (const auto& p : b.positions) centre += p / 8.0f;
  EXPECT_NEAR(centre.x, 5.0f, 1e-5f);  // the transform is applied
  EXPECT_NEAR(centre.y, 1.5f, 1e-5f);
  for (const auto& t : b.triangles) {
    const Vec3 a = b.positions[t[0]], c = b.positions[t[1]], d = b.positions[t[2]];
    const Vec3 n = (c - a) % (d - a);
    EXPECT_GT(n.dot((a + c + d) / 3.0f - centre), 0.0f);
  }
  try {
    (void)parseScene(R"({"materials": {"m": {"kd": 0.5}},
      "objects": [{"type": "box", "min": [0, 0, 0], "max": [1, 0, 1], "material": "m"}]})",
                     "bad.json");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/objects/0/max"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max > min"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spectral
