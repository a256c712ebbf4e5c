// Every error the scene file can raise: the file, line, column, JSON path and what was expected.
#include <gtest/gtest.h>

#include "scene_test_util.h"

namespace spectral {
namespace {

using test::positionOf;
using test::sceneError;

// Checks path, position (of `needle`'s `occurrence` in the text) and a piece of the message.
void expectError(const std::string& text, const std::string& path, const std::string& needle,
                 const std::string& messagePart, int occurrence = 0) {
  SCOPED_TRACE(text);
  const SceneError e = sceneError(text);
  EXPECT_EQ(e.file(), "test.json");
  EXPECT_EQ(e.jsonPath(), path) << e.what();
  const TextPosition want = positionOf(text, needle, occurrence);
  EXPECT_EQ(e.line(), want.line) << e.what();
  EXPECT_EQ(e.column(), want.column) << e.what();
  EXPECT_NE(e.message().find(messagePart), std::string::npos) << "message: " << e.message();
}

const std::string kMaterials = R"("materials": {"red": {"kd": 0.5}, "blue": {"kd": 0.2}},)";

std::string withObject(const std::string& object) {
  return "{" + kMaterials + "\n \"objects\": [\n  " + object + "\n ]}";
}

// A scene with one sphere of material "red", its centre and radius as written.
std::string withSphere(const std::string& center, const std::string& radius) {
  return withObject(R"({"type": "sphere", "center": )" + center + R"(, "radius": )" + radius + R"(, "material": "red"})");
}

TEST(SceneErrors, WhatNamesFileLineColumnAndPath) {
  const std::string text = withSphere("[0, 0, 0]", "-1");
  const SceneError e = sceneError(text);
  const TextPosition p = positionOf(text, "-1");
  EXPECT_EQ(std::string(e.what()), "test.json:" + std::to_string(p.line) + ":" + std::to_string(p.column) +
                                       ": at /objects/0/radius: expected a positive radius, found -1");
}

TEST(SceneErrors, JsonSyntax) {
  expectError("{\n  \"camera\": {\"fov\": 40,}\n}", "", "}\n}", "JSON syntax error");
  expectError("{\"camera\": {\"fov\": 40}\n, \"objects\": [1, 2\n}", "", "}", "JSON syntax error", 1);
  expectError("{\"a\":\n  NaN}", "", "NaN", "JSON syntax error");  // JSON has no NaN literal
  const SceneError end = sceneError("{\"render\": {\"spp\": 4},\n  ");  // the input ends at line 2, column 3
  EXPECT_EQ(end.line(), 2);
  EXPECT_EQ(end.column(), 3);
  EXPECT_NE(end.message().find("unexpected end of input"), std::string::npos) << end.what();
}

TEST(SceneErrors, UnknownKeysGetSuggestions) {
  expectError(withObject(R"({"type": "sphere", "center": [0, 0, 0], "radus": 1, "material": "red"})"),
              "/objects/0/radus", "\"radus\"", "unknown key 'radus' in a sphere (did you mean 'radius'?)");
  expectError(R"({"camera": {"positon": [0, 0, 0]}})", "/camera/positon", "\"positon\"", "did you mean 'position'?");
  expectError(R"({"renderr": {}})", "/renderr", "\"renderr\"", "did you mean 'render'?");
  expectError(R"({"lights": [{"type": "point", "position": [0, 0, 0], "I": 1, "atenuation": [0, 0, 1]}]})",
              "/lights/0/atenuation", "\"atenuation\"", "did you mean 'attenuation'?");
  // No close key: the message lists what the object takes.
  expectError(withObject(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "colour": 1, "material": "red"})"),
              "/objects/0/colour", "\"colour\"", "expected one of: type, name, material, transform, point, normal");
  // A key valid elsewhere is still unknown here.
  expectError(R"({"lights": [{"type": "point", "position": [0, 0, 0], "I": 1, "direction": [0, 1, 0]}]})",
              "/lights/0/direction", "\"direction\"", "unknown key 'direction' in a point light");
  expectError(R"({"lights": [{"tpye": "point"}]})", "/lights/0/tpye", "\"tpye\"", "did you mean 'type'?");
}

TEST(SceneErrors, UnknownNamesGetSuggestions) {
  expectError(withObject(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "rde"})"),
              "/objects/0/material", "\"rde\"", "unknown material 'rde' (did you mean 'red'?)");
  expectError(withObject(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "green"})"),
              "/objects/0/material", "\"green\"", "defined: red, blue");  // in the file's order
  expectError(withObject(R"({"type": "sphree", "center": [0, 0, 0], "radius": 1, "material": "red"})"),
              "/objects/0/type", "\"sphree\"", "did you mean 'sphere'?");
  expectError(R"({"lights": [{"type": "spto"}]})", "/lights/0/type", "\"spto\"", "did you mean 'spot'?");
  expectError(R"({"materials": {"m": {"model": "phnog"}}})", "/materials/m/model", "\"phnog\"", "did you mean 'phong'?");
  expectError(R"({"render": {"sampling": "visble"}})", "/render/sampling", "\"visble\"", "did you mean 'visible'?");
  expectError(R"({"render": {"color_space": "lin_rec202"}})", "/render/color_space", "\"lin_rec202\"",
              "did you mean 'lin_rec2020'?");
}

TEST(SceneErrors, MissingKeys) {
  expectError(withObject(R"({"type": "sphere", "center": [0, 0, 0], "material": "red"})"), "/objects/0",
              "{\"type\": \"sphere\"", "missing key 'radius' in a sphere");
  expectError(withObject(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1})"), "/objects/0",
              "{\"type\": \"sphere\"", "missing key 'material' in a sphere");
  expectError(R"({"lights": [{"type": "point", "position": [0, 0, 0]}]})", "/lights/0", "{\"type\"",
              "missing key 'I' in a point light");
  expectError(R"({"objects": [{"center": [0, 0, 0]}]})", "/objects/0", "{\"center\"",
              "missing key 'type' in an object; expected one of: sphere, plane, quad, mesh");
}

TEST(SceneErrors, NonFiniteAndOutOfRangeNumbers) {
  expectError(withSphere("[0, 0, 0]", "1e999"), "/objects/0/radius", "1e999", "out of range; expected a finite number");
  expectError(withSphere("[0, -1e400, 0]", "1"), "/objects/0/center/1", "-1e400", "out of range");
  // Finite as a double but not as a float.
  expectError(withSphere("[0, 0, 1e39]", "1"), "/objects/0/center/2", "1e39", "single precision");
  expectError(R"({"camera": {"fov": "wide"}})", "/camera/fov", "\"wide\"", "expected a number, found a string");
  expectError(R"({"camera": {"fov": 180}})", "/camera/fov", "180", "0 < fov < 180");
}

TEST(SceneErrors, Geometry) {
  expectError(withSphere("[0, 0, 0]", "-2.5"), "/objects/0/radius", "-2.5", "expected a positive radius, found -2.5");
  expectError(withSphere("[0, 0, 0]", "0"), "/objects/0/radius", "0, \"material\"", "expected a positive radius");
  expectError(withObject(R"({"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0], "material": "red"})"),
              "/objects/0/normal", "[0, 0, 0], \"material\"", "non-zero length");
  expectError(withSphere("[0, 0]", "1"), "/objects/0/center", "[0, 0]", "expected an array of 3 numbers");
  expectError(withObject(R"({"type": "quad", "corner": [0, 0, 0], "edge1": [1, 0, 0], "edge2": [2, 0, 0], "material": "red"})"),
              "/objects/0/edge2", "[2, 0, 0]", "non-zero area");
  expectError(withObject(R"({"type": "quad", "points": [[0, 0, 0], [1, 0, 0], [1, 1, 5], [0, 1, 0]], "material": "red"})"),
              "/objects/0/points/2", "[1, 1, 5]", "parallelogram");
  expectError(withObject(R"({"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 3]], "material": "red"})"),
              "/objects/0/triangles/0/2", "3]]", "an integer from 0 to 2");
  expectError(withObject(R"({"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 2]],
    "normals": [[0, 0, 1], [0, 0, 0], [0, 0, 1]], "material": "red"})"),
              "/objects/0/normals/1", "[0, 0, 0], [0, 0, 1]]", "non-zero length");
  expectError(withObject(R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": 3})"),
              "/objects/0/material", "3}", "inline material object");
}

TEST(SceneErrors, CameraResolution) {
  expectError(R"({"camera": {"resolution": [0, 240]}})", "/camera/resolution/0", "0, 240", "an integer from 1 to 32768");
  expectError(R"({"camera": {"resolution": [320, 40000]}})", "/camera/resolution/1", "40000", "an integer from 1 to 32768");
  expectError(R"({"camera": {"resolution": [320.5, 240]}})", "/camera/resolution/0", "320.5", "integer");
  expectError(R"({"camera": {"resolution": [30000, 30000]}})", "/camera/resolution", "[30000", "2^28");
  expectError(R"({"camera": {"resolution": 320}})", "/camera/resolution", "320", "[width, height]");
  expectError(R"({"camera": {"position": [0, 1, 0], "look_at": [0, 1, 0]}})", "/camera/look_at", "[0, 1, 0]}",
              "must differ");
  expectError(R"({"camera": {"position": [0, 0, 0], "look_at": [0, 5, 0], "up": [0, 1, 0]}})", "/camera/up",
              "[0, 1, 0]}", "parallel");
}

TEST(SceneErrors, RenderSettings) {
  expectError(R"({"render": {"wavelengths": 5}})", "/render/wavelengths", "5", "expected 4, 8 or 16 wavelengths, found 5");
  expectError(R"({"render": {"wavelengths": 32}})", "/render/wavelengths", "32", "expected 4, 8 or 16");
  expectError(R"({"render": {"spp": 0}})", "/render/spp", "0", "an integer from 1 to");
  expectError(R"({"render": {"seed": -1}})", "/render/seed", "-1", "an integer from 0 to 4294967295");
}

TEST(SceneErrors, Lights) {
  expectError(R"({"lights": [{"type": "point", "position": [0, 0, 0], "I": 1, "attenuation": [0, 0, 0]}]})",
              "/lights/0/attenuation", "[0, 0, 0]}", "divides by zero");
  expectError(R"({"lights": [{"type": "point", "position": [0, 0, 0], "I": 1, "attenuation": [0, -1, 1]}]})",
              "/lights/0/attenuation/1", "-1", "non-negative");
  expectError(R"({"lights": [{"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "I": 1, "angle": 0}]})",
              "/lights/0/angle", "0}", "0 < α ≤ 180");
  expectError(R"({"lights": [{"type": "directional", "direction": [0, 0, 0], "I": 1}]})", "/lights/0/direction",
              "[0, 0, 0]", "non-zero length");
  expectError(R"({"lights": {"type": "point"}})", "/lights", "{\"type\"", "expected an array of lights");
}

TEST(SceneErrors, DuplicateKeysAndStructure) {
  expectError(R"({"camera": {"fov": 40, "fov": 50}})", "/camera/fov", "\"fov\"", "duplicate key 'fov'", 1);
  expectError("[1, 2]", "", "[1, 2]", "expected a scene (an object), found an array of 2");
  expectError(R"({"materials": [1]})", "/materials", "[1]", "expected an object of named materials");
}

TEST(SceneErrors, UnreadableFiles) {
  try {
    (void)loadScene("/nonexistent/scene.json");
    ADD_FAILURE() << "a missing scene file loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/scene.json");
    EXPECT_NE(std::string(e.what()).find("cannot read the scene file"), std::string::npos) << e.what();
  }
  const auto dir = test::tempDir("unreadable");
  EXPECT_THROW(loadScene(dir.string()), SceneError);  // a directory
  expectError(withObject(R"({"type": "mesh", "file": "nope.obj", "material": "red"})"), "/objects/0/file",
              "\"nope.obj\"", "cannot read OBJ file");
}

}  // namespace
}  // namespace spectral

namespace spectral {
namespace {

TEST(SceneErrors, DeepNestingIsAnErrorNotACrash) {
  // 100000 nested arrays under an unknown key: the parser and the locator are iterative.
  const std::string text = "{\"objects\": [{\"type\": \"sphere\", \"deep\": " + std::string(100000, '[') +
                           std::string(100000, ']') + "}]}";
  const SceneError e = test::sceneError(text);
  EXPECT_EQ(e.jsonPath(), "/objects/0/deep");
  EXPECT_EQ(e.column(), 33);  // unknown keys point at the key
}

}  // namespace
}  // namespace spectral
