// The scene format's keys for the local models (FORMAT.md): every light type, materials with
// each model and their parameters, metals, textures, the checker, fog and the light cut-off;
// and the positioned errors for what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "scene_test_util.h"
#include "spectral/scene/scene_loader.h"

using namespace spectral;
using namespace spectral::test;

TEST(LocalKeys, EveryLightType) {
  const Scene s = parseScene(R"({"lights": [
    {"type": "ambient", "Ea": 0.1},
    {"type": "point", "position": [1, 2, 3], "I": 5, "attenuation": [1, 0, 0],
     "opengl": {"ambient": 0.2, "diffuse": 0.5, "specular": {"blackbody": 5000}}},
    {"type": "directional", "direction": [0, -1, 0], "I": 2},
    {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "I": 4, "exponent": 3, "angle": 25},
    {"type": "goniometric", "name": "lamp", "position": [0, 2, 0], "I": 0.01, "multiplier": 2,
     "table": {"vertical": [0, 90, 180], "horizontal": [0], "values": [[100, 50, 0]]}},
    {"type": "area", "shape": "disc", "center": [0, 4, 0], "normal": [0, -1, 0], "radius": 0.5, "M": 10, "samples": 9},
    {"type": "area", "corner": [0, 4, 0], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "M": 1, "two_sided": true}
  ]})",
                             "t.json");
  ASSERT_EQ(s.lights.size(), 7u);
  ASSERT_TRUE(s.lights[1].is<PointLight>());
  EXPECT_FLOAT_EQ(s.lights[1].opengl.ambient.constantValue(), 0.2f);
  ASSERT_TRUE(s.lights[1].opengl.diffuse && s.lights[1].opengl.specular);
  EXPECT_FLOAT_EQ(s.lights[1].opengl.diffuse->constantValue(), 0.5f);
  EXPECT_EQ(s.lights[1].as<PointLight>()->attenuation.c[0], 1.0f);
  ASSERT_TRUE(s.lights[3].is<SpotLight>());
  EXPECT_FLOAT_EQ(s.lights[3].as<SpotLight>()->angleDeg, 25.0f);
  const Light& g = s.lights[4];
  ASSERT_TRUE(g.is<GoniometricLight>());
  EXPECT_EQ(g.name, "lamp");
  const GoniometricLight& gp = *g.as<GoniometricLight>();
  ASSERT_TRUE(gp.table);
  EXPECT_FLOAT_EQ(gp.table->maxValue, 200.0f);  // 100 × multiplier 2
  EXPECT_NEAR(gp.direction.y, -1.0f, 1e-6f);     // γ = 0° points down by default
  EXPECT_NEAR(gp.reference.dot(gp.direction), 0.0f, 1e-6f);
  const Light& d = s.lights[5];
  ASSERT_TRUE(d.is<AreaLight>());
  const AreaLight& da = *d.as<AreaLight>();
  ASSERT_TRUE(std::holds_alternative<DiscEmitter>(da.emitter));
  EXPECT_FLOAT_EQ(std::get<DiscEmitter>(da.emitter).radius, 0.5f);
  EXPECT_EQ(da.samples, 9);
  const Light& q = s.lights[6];
  ASSERT_TRUE(q.is<AreaLight>());
  const AreaLight& qa = *q.as<AreaLight>();
  EXPECT_TRUE(std::holds_alternative<QuadEmitter>(qa.emitter));
  EXPECT_TRUE(qa.twoSided);
  EXPECT_NEAR(qa.normal().y, -1.0f, 1e-6f);  // edge1 × edge2 = x × z = −y
}

TEST(LocalKeys, MaterialsOfEveryModel) {
  const Scene s = parseScene(R"({"materials": {
    "l": {"model": "lambert", "kd": 0.5},
    "p": {"model": "phong", "kd": 0.5, "ks": 0.3, "m": 10000},
    "bp": {"model": "blinn-phong", "ks": {"rgb": [0.2, 0.4, 0.6]}, "m": 50},
    "glass": {"model": "blinn", "ks": 1, "distribution": "gaussian", "roughness": 0.2, "ior": "N-BK7"},
    "gold": {"model": "blinn", "ks": 1, "distribution": "trowbridge-reitz", "roughness": 0.4, "ior": "gold"},
    "metal": {"model": "blinn", "ks": 1, "n": 0.2, "k": 3.5},
    "nk": {"model": "blinn", "ks": 1, "n": {"samples": [[400, 1.2], [700, 0.3]]}, "k": {"samples": [[400, 2.0], [700, 4.0]]}},
    "gl": {"model": "opengl", "ka": 0.1, "kd": 0.4, "ks": 0.5, "m": 64, "emission": 0.01},
    "chk": {"kd": {"checker": [0.1, {"rgb": [0.9, 0.2, 0.1]}], "scale": 4}}
  }})",
                             "t.json");
  ASSERT_EQ(s.materials.size(), 9u);
  EXPECT_EQ(s.materials[1].m, 10000.0f);
  EXPECT_TRUE(std::holds_alternative<BlinnPhongModel>(s.materials[2].model));
  const Material& glass = s.materials[3];
  ASSERT_TRUE(std::holds_alternative<BlinnModel>(glass.model));
  EXPECT_EQ(std::get<BlinnModel>(glass.model).distribution, MicrofacetDistribution::Gaussian);
  EXPECT_FLOAT_EQ(std::get<BlinnModel>(glass.model).roughness, 0.2f);
  EXPECT_TRUE(glass.hasIor);
  EXPECT_NEAR(glass.ior.n(587.56), 1.5168, 1e-4);  // N-BK7's n_d (Schott)
  EXPECT_FALSE(glass.ior.isConductor());
  EXPECT_TRUE(s.materials[4].ior.isConductor());
  ASSERT_TRUE(std::holds_alternative<BlinnModel>(s.materials[4].model));
  EXPECT_EQ(std::get<BlinnModel>(s.materials[4].model).distribution, MicrofacetDistribution::TrowbridgeReitz);
  const Material& metal = s.materials[5];
  ASSERT_TRUE(std::holds_alternative<BlinnModel>(metal.model));
  EXPECT_EQ(std::get<BlinnModel>(metal.model).distribution, MicrofacetDistribution::Beckmann);  // the default
  EXPECT_TRUE(metal.ior.isConductor());
  EXPECT_NEAR(metal.ior.k(500), 3.5, 1e-6);
  EXPECT_NEAR(s.materials[6].ior.n(550), 0.75, 1e-3);  // halfway along the table
  EXPECT_NEAR(s.materials[6].ior.k(550), 3.0, 1e-3);
  EXPECT_TRUE(std::holds_alternative<OpenGLModel>(s.materials[7].model));
  const Material& chk = s.materials[8];
  ASSERT_TRUE(chk.kdTexture);
  EXPECT_EQ(chk.kdTexture->kind, SurfaceTexture::Kind::Checker);
  EXPECT_FLOAT_EQ(chk.kdTexture->scaleU, 4.0f);
  EXPECT_FLOAT_EQ(chk.kdTexture->a(500), 0.1f);
}

TEST(LocalKeys, ImageTextureLiftedOncePerTexel) {
  const auto dir = tempDir("local_keys_texture");
  // A 2 × 1 binary PPM: a red and a grey texel (8-bit, so sRGB-encoded).
  {
    std::ofstream f(dir / "tex.ppm", std::ios::binary);
    f << "P6\n2 1\n255\n";
    const unsigned char px[6] = {255, 0, 0, 128, 128, 128};
    f.write(reinterpret_cast<const char*>(px), 6);
  }
  writeFile(dir / "s.json", R"({"materials": {"t": {"kd": {"texture": "tex.ppm", "filter": "nearest", "scale": [2, 1]}}}})");
  const Scene s = loadScene((dir / "s.json").string());
  const auto& t = s.materials[0].kdTexture;
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, SurfaceTexture::Kind::Image);
  EXPECT_EQ(t->width, 2);
  EXPECT_EQ(t->height, 1);
  EXPECT_EQ(t->filter, SurfaceTexture::Filter::Nearest);
  EXPECT_FLOAT_EQ(t->scaleU, 2.0f);
  // The red texel reflects long wavelengths, the grey one is flat at sRGB⁻¹(128/255) ≈ 0.216.
  EXPECT_GT(t->texel(0, 0).eval(650), 0.8f);
  EXPECT_LT(t->texel(0, 0).eval(450), 0.1f);
  for (float l : {450.0f, 550.0f, 650.0f}) EXPECT_NEAR(t->texel(1, 0).eval(l), 0.2158f, 0.01f);  // RGB lift's round trip
}

TEST(LocalKeys, FogAndCutOff) {
  const Scene s = parseScene(R"({"fog": {"color": {"rgb": [0.5, 0.5, 0.6]}, "near": 2, "far": 20, "k_min": 0.1, "k_max": 0.9},
                                  "render": {"light_cutoff": 1e-4},
                                  "objects": [{"type": "mesh", "positions": [[0,0,0],[1,0,0],[0,1,0]], "triangles": [[0,1,2]],
                                               "uvs": [[0,0],[1,0],[0,1]], "material": {"kd": 1}}]})",
                             "t.json");
  ASSERT_TRUE(s.fog);
  EXPECT_FLOAT_EQ(s.fog->nearDistance, 2.0f);
  EXPECT_FLOAT_EQ(s.fog->farDistance, 20.0f);
  EXPECT_FLOAT_EQ(s.fog->kMin, 0.1f);
  EXPECT_FLOAT_EQ(s.fog->kMax, 0.9f);
  EXPECT_FLOAT_EQ(s.render.lightCutoff, 1e-4f);
  ASSERT_EQ(s.shapes[0].uvs.size(), 3u);
  EXPECT_FLOAT_EQ(s.shapes[0].uvs[1].x, 1.0f);
}

TEST(LocalKeys, PositionedErrors) {
  struct Case {
    const char* text;
    const char* pointer;
    const char* says;
  };
  const Case cases[] = {
      {R"({"lights": [{"type": "spot", "position": [0,0,0], "direction": [0,-1,0], "I": 1, "angel": 20}]})",
       "/lights/0/angel", "did you mean 'angle'"},
      {R"({"lights": [{"type": "goniometric", "position": [0,0,0]}]})", "/lights/0", "exactly one of"},
      {R"({"lights": [{"type": "goniometric", "position": [0,0,0],
           "table": {"vertical": [0, 45, 30], "horizontal": [0], "values": [[1, 1, 1]]}}]})",
       "/lights/0/table/vertical/2", "increase"},
      {R"({"lights": [{"type": "goniometric", "position": [0,0,0],
           "table": {"vertical": [0, 90], "horizontal": [0, 120], "values": [[1, 1], [1, 1]]}}]})",
       "/lights/0/table/horizontal/1", "horizontal angle range"},
      {R"({"lights": [{"type": "goniometric", "position": [0,0,0],
           "table": {"vertical": [0, 90], "horizontal": [0], "values": [[1, -1]]}}]})",
       "/lights/0/table/values/0/1", "≥ 0"},
      {R"({"lights": [{"type": "area", "shape": "disc", "corner": [0,0,0], "M": 1}]})", "/lights/0/corner", "quad"},
      {R"({"lights": [{"type": "area", "corner": [0,0,0], "edge1": [1,0,0], "edge2": [2,0,0], "M": 1}]})",
       "/lights/0/edge2", "parallel"},
      {R"({"materials": {"b": {"model": "blinn", "ks": 1}}})", "/materials/b", "ior"},
      {R"({"materials": {"b": {"model": "phong", "roughness": 0.3}}})", "/materials/b/roughness", "blinn"},
      {R"({"materials": {"b": {"model": "blinn", "ior": 1.5, "distribution": "beckman"}}})", "/materials/b/distribution",
       "beckmann"},
      {R"({"materials": {"b": {"model": "blinn", "ior": "unobtainium"}}})", "/materials/b/ior", "unobtainium"},
      {R"({"materials": {"b": {"ior": 1.5, "n": 1.4}}})", "/materials/b/n", "not both"},
      {R"({"materials": {"b": {"k": 3}}})", "/materials/b/k", "needs its \"n\""},
      {R"({"materials": {"b": {"kd": {"checker": [0.1]}}}})", "/materials/b/kd/checker", "two spectra"},
      {R"({"materials": {"b": {"kd": {"texture": "missing.png"}}}})", "/materials/b/kd/texture", "missing.png"},
      {R"({"fog": {"color": 0.5, "near": 5, "far": 2}})", "/fog/far", "near"},
      {R"({"fog": {"color": 0.5, "near": 1, "far": 2, "k_min": 0.8, "k_max": 0.5}})", "/fog/k_min", "k_min ≤ k_max"},
      {R"({"fog": {"near": 1, "far": 2}})", "/fog", "color"},
  };
  for (const auto& c : cases) {
    const SceneError e = sceneError(c.text);
    EXPECT_EQ(e.jsonPath(), c.pointer) << c.text << "\n" << e.what();
    EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0) << e.what();
  }
}
