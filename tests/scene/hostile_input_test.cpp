// Regression tests for the defects a hostile test found in the scene parser: each input
// must give a located error (file, line, column, JSON path where there is one), never a crash, a
// hang or a silent acceptance.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene_test_util.h"
#include "spectral/color/rgb_colorspace.h"
#include "spectral/core/input_file.h"
#include "spectral/scene/json_document.h"
#include "spectral/scene/obj_mesh.h"
#include "spectral/scene/spectrum_json.h"

namespace spectral {
namespace {

using test::positionOf;
using test::sceneError;

void expectAt(const SceneError& e, const std::string& text, const std::string& needle, int occurrence = 0) {
  const TextPosition want = positionOf(text, needle, occurrence);
  EXPECT_EQ(e.line(), want.line) << e.what();
  EXPECT_EQ(e.column(), want.column) << e.what();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// "spectra": {"s0": {"spectrum": "s1"}, ..., "s<n-1>": 0.5}: a chain through n names.
std::string spectrumChain(int n) {
  std::string t = R"({"camera": {"resolution": [1, 1]}, "spectra": {)";
  for (int i = 0; i + 1 < n; ++i) t += "\"s" + std::to_string(i) + "\": {\"spectrum\": \"s" + std::to_string(i + 1) + "\"},\n";
  return t + "\"s" + std::to_string(n - 1) + "\": 0.5}, \"render\": {\"spp\": 1}}";
}

// Defect 1: the chain used to recurse once per name (SIGSEGV at ~5000); now at most
// kMaxSpectrumReferenceDepth names, an error beyond.
TEST(HostileInput, NamedSpectrumChainIsBounded) {
  const auto limit = static_cast<int>(kMaxSpectrumReferenceDepth);
  const Scene ok = parseScene(spectrumChain(limit), "chain.json");  // s0 … s63: 64 names
  EXPECT_FLOAT_EQ(ok.spectra.at("s0").constantValue(), 0.5f);

  for (const int n : {limit + 1, 5034, 100000}) {
    SCOPED_TRACE(n);
    const std::string text = spectrumChain(n);
    const SceneError e = sceneError(text);
    EXPECT_EQ(e.jsonPath(), "/spectra/s" + std::to_string(limit - 1) + "/spectrum") << e.what();
    expectAt(e, text, "\"s" + std::to_string(limit) + "\"}");
    EXPECT_TRUE(contains(e.message(), "chain of more than 64 named spectra")) << e.what();
  }
}

// Defect 1 (JSON itself): nesting costs no stack; deeper than kMaxJsonDepth is a located error
// where nothing else catches it first.
TEST(HostileInput, DeepJsonNesting) {
  const std::string open(100000, '[');
  SceneError e = sceneError(open);
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 100001) << e.what();  // the end, where the input stops
  EXPECT_TRUE(contains(e.message(), "JSON syntax error")) << e.what();

  // Every part of a scene is read by a reader that checks its type, so a deep value meets a
  // located error of that reader (here: the compare block has no key "x"), never a crash.
  const std::string deep = R"({"compare": {"x": )" + std::string(100000, '[') + std::string(100000, ']') + "}}";
  e = sceneError(deep);
  EXPECT_EQ(e.jsonPath(), "/compare/x") << e.what();
  EXPECT_EQ(e.line(), 1);

  // The limit itself, on the one parse: the first array past it, where it starts.
  const std::string text = R"({"x": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  const JsonDocument doc = JsonDocument::parse(text, kMaxJsonDepth);
  ASSERT_FALSE(doc.problem().has_value());
  ASSERT_TRUE(doc.tooDeep().has_value());
  std::string pointer = "/x";  // the root is level 1, /x level 2, the cut-off array level 65
  for (size_t i = 1; i < kMaxJsonDepth; ++i) pointer += "/0";
  EXPECT_EQ(doc.tooDeep()->pointer, pointer);
  EXPECT_EQ(doc.tooDeep()->offset, std::string(R"({"x": )").size() + kMaxJsonDepth - 1);
  // At the limit nothing is cut.
  const std::string atLimit = R"({"x": )" + std::string(kMaxJsonDepth - 1, '[') + std::string(kMaxJsonDepth - 1, ']') + "}";
  EXPECT_FALSE(JsonDocument::parse(atLimit, kMaxJsonDepth).tooDeep().has_value());
}

// Defect 7: nlohmann takes NUL for the end of the input: text after it was ignored, and one
// inside a value was "unexpected end of input". Both now name the NUL byte, where it is.
TEST(HostileInput, NulByte) {
  const std::string valid = "{\"camera\": {\"resolution\": [1, 1]}}";
  for (const std::string& text : {valid + std::string(1, '\0') + " garbage {{{",
                                  "{\"camera\":\n {\"resolution\": " + std::string(1, '\0') + "[1, 1]}}",
                                  "{\"description\": \"a" + std::string(1, '\0') + "b\"}"}) {
    SCOPED_TRACE(text);
    const SceneError e = sceneError(text);
    const TextPosition want = positionOfOffset(text, text.find('\0'));
    EXPECT_EQ(e.line(), want.line) << e.what();
    EXPECT_EQ(e.column(), want.column) << e.what();
    EXPECT_TRUE(contains(e.message(), "NUL byte (0x00)")) << e.what();
  }
  // Without the NUL, trailing text stays an error; a syntax error before a NUL comes first.
  EXPECT_TRUE(contains(sceneError(valid + " garbage").message(), "JSON syntax error"));
  const std::string early = "{\"camera\": ]}" + std::string(1, '\0');
  const SceneError e = sceneError(early);
  EXPECT_FALSE(contains(e.message(), "NUL")) << e.what();
  expectAt(e, early, "]");
}

// The one parse records where values and keys start, through escapes, comments and a BOM.
TEST(HostileInput, PositionsFromTheOneParse) {
  const std::string text = "\xEF\xBB\xBF{\"a\\\"b\\\\\": /* c */ [1, -2.5e1, \"x\\\"\", true, null],\n \"k\": -7}";
  const JsonDocument d = JsonDocument::parse(text);
  ASSERT_FALSE(d.problem().has_value());
  EXPECT_EQ(d.locate("/a\"b\\/1", JsonLocator::Part::Value).offset, text.find("-2.5e1"));
  EXPECT_EQ(d.locate("/a\"b\\/2", JsonLocator::Part::Value).offset, text.find("\"x\\\""));
  EXPECT_EQ(d.locate("/a\"b\\/3", JsonLocator::Part::Value).offset, text.find("true"));
  EXPECT_EQ(d.locate("/a\"b\\/4", JsonLocator::Part::Value).offset, text.find("null"));
  EXPECT_EQ(d.locate("/a\"b\\", JsonLocator::Part::Key).offset, text.find("\"a"));
  EXPECT_EQ(d.locate("/k", JsonLocator::Part::Value).offset, text.find("-7"));
  EXPECT_EQ(d.locate("/k", JsonLocator::Part::Key).offset, text.find("\"k\""));
  const std::string number = "  -12";
  EXPECT_EQ(JsonDocument::parse(number).locate("", JsonLocator::Part::Value).offset, 2u);
}

// Defect 3: /dev/zero was read for ever; a scene (and every file it names) must be a regular
// file of at most 256 MiB.
TEST(HostileInput, ScenesAndTheirFilesMustBeRegularAndBounded) {
  try {
    (void)loadScene("/dev/zero");
    ADD_FAILURE() << "/dev/zero loaded";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file(), "/dev/zero");
    EXPECT_TRUE(contains(e.message(), "not a regular file")) << e.what();
  }
  const auto dir = test::tempDir("hostile_big");
  const auto big = dir / "big.json";
  test::writeFile(big, "{}");
  std::filesystem::resize_file(big, kMaxInputFileBytes + 1);  // sparse: nothing is written
  try {
    (void)loadScene(big.string());
    ADD_FAILURE() << "an oversized scene loaded";
  } catch (const SceneError& e) {
    EXPECT_TRUE(contains(e.message(), "larger than 256 MiB")) << e.what();
  }
  std::filesystem::remove(big);
  // Files named by the scene: CSV, OBJ, IES, texture, each refusing /dev/zero at its key.
  struct Case {
    std::string body, pointer, part;
  };
  const std::string obj = R"({"type": "mesh", "file": "/dev/zero", "material": {"kd": 0.5}})";
  for (const Case& c : {Case{R"({"materials": {"m": {"kd": {"file": "/dev/zero"}}}})", "/materials/m/kd/file",
                             "spectrum file"},
                        Case{R"({"objects": [)" + obj + "]}", "/objects/0/file", "OBJ file"},
                        Case{R"({"lights": [{"type": "goniometric", "position": [0, 0, 0], "ies": "/dev/zero"}]})",
                             "/lights/0/ies", "IES file"},
                        Case{R"({"materials": {"m": {"kd": {"texture": "/dev/zero"}}}})", "/materials/m/kd/texture",
                             "image"}}) {
    SCOPED_TRACE(c.body);
    const SceneError e = sceneError(c.body);
    EXPECT_EQ(e.jsonPath(), c.pointer) << e.what();
    expectAt(e, c.body, "\"/dev/zero\"");
    EXPECT_TRUE(contains(e.message(), c.part)) << e.what();
    EXPECT_TRUE(contains(e.message(), "not a regular file")) << e.what();
  }
}

// Defect 8: negative values in a CSV spectrum were accepted, while inline samples reject them.
// Defect 14: a CSV path that is a directory said "no such file".
TEST(HostileInput, CsvSpectraFollowTheInlineRules) {
  const auto dir = test::tempDir("hostile_csv");
  test::writeFile(dir / "neg.csv", "400,-0.5\n700,0.5\n");
  std::filesystem::create_directories(dir / "folder.csv");
  const std::string neg = R"({"materials": {"m": {"kd": {"file": "neg.csv"}}}})";
  SceneError e = sceneError(neg, (dir / "s.json").string());
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd/file");
  expectAt(e, neg, "\"neg.csv\"");
  EXPECT_TRUE(contains(e.message(), (dir / "neg.csv").string() + ":1: expected a non-negative value")) << e.what();
  EXPECT_TRUE(contains(e.message(), "'-0.5'")) << e.what();
  // The same rule as inline samples, which say it at the value.
  e = sceneError(R"({"materials": {"m": {"kd": {"samples": [[400, -0.5], [700, 0.5]]}}}})");
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd/samples/0/1");
  // A light's emission read from CSV too.
  const std::string light = R"({"lights": [{"type": "ambient", "Ea": {"file": "neg.csv"}}]})";
  EXPECT_TRUE(contains(sceneError(light, (dir / "s.json").string()).message(), "non-negative"));

  const std::string folder = R"({"materials": {"m": {"kd": {"file": "folder.csv"}}}})";
  e = sceneError(folder, (dir / "s.json").string());
  EXPECT_EQ(e.jsonPath(), "/materials/m/kd/file");
  EXPECT_TRUE(contains(e.message(), "it is a directory")) << e.what();
  EXPECT_FALSE(contains(e.message(), "no such file")) << e.what();
}

// Defect 9: "v nan 0 0" (tinyobjloader reads it as 0, or as NaN) was accepted.
TEST(HostileInput, ObjNumbersMustBeFinite) {
  const auto dir = test::tempDir("hostile_obj");
  const char* const bad[] = {"v nan 0 0\n", "v 1 0 0\nv 0 inf 0\n", "v 1 0 0\nvn 0 0 1\nv 1e999 0 0\n", "v 0 abc 0\n"};
  const int lines[] = {1, 2, 3, 1};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(bad[i]);
    const auto p = dir / std::string("m").append(std::to_string(i)).append(".obj");  // not "m" + …: GCC PR 105329
    test::writeFile(p, std::string(bad[i]) + "v 1 0 0\nv 0 1 0\nf 1 2 3\n");
    try {
      (void)loadObjMesh(p.string());
      ADD_FAILURE() << "a non-finite vertex loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(contains(e.what(), p.string() + ":" + std::to_string(lines[i]) + ": expected a finite number")) << e.what();
    }
  }
  // Comments after a number, and the usual forms, still load.
  test::writeFile(dir / "ok.obj", "v 0 0 0 # origin\nv +1 0 0\nv 0 1.5e0 0\nvt 0 0\nf 1 2 3\n");
  EXPECT_EQ(loadObjMesh((dir / "ok.obj").string()).triangles.size(), 1u);
}

// Defect 10: "white": 0 failed later, without file, line or pointer, and `info` accepted it.
TEST(HostileInput, WhiteWithoutLuminance) {
  for (const std::string white : {"0", R"({"samples": [[900, 1], [950, 1]], "outside": "zero"})"}) {
    const std::string text = R"({"render": {"white": )" + white + "}}";
    SCOPED_TRACE(text);
    const SceneError e = sceneError(text);
    EXPECT_EQ(e.jsonPath(), "/render/white");
    expectAt(e, text, white);
    EXPECT_TRUE(contains(e.message(), "luminance")) << e.what();
  }
}

// Defect 15: "srgb" was accepted but not among the names an error offers: one list now.
TEST(HostileInput, ColourSpaceNamesAreOneList) {
  for (const auto& n : colorSpaceNames()) EXPECT_NE(findColorSpace(n), nullptr) << n;
  for (const char* alias : {"srgb", "rec709", "linear_srgb", "ACEScg"}) EXPECT_EQ(findColorSpace(alias), nullptr) << alias;
  std::string list;
  for (const auto& n : colorSpaceNames()) list += (list.empty() ? "" : ", ") + n;
  for (const std::string& text : {std::string(R"({"render": {"color_space": "srgb"}})"),
                                  std::string(R"({"materials": {"m": {"kd": {"rgb": [0.1, 0.2, 0.3], "space": "srgb"}}}})")}) {
    SCOPED_TRACE(text);
    const SceneError e = sceneError(text);
    EXPECT_TRUE(contains(e.message(), "unknown colour space 'srgb'")) << e.what();
    EXPECT_TRUE(contains(e.message(), "known: " + list)) << e.what();
    expectAt(e, text, "\"srgb\"");
  }
}

}  // namespace
}  // namespace spectral
