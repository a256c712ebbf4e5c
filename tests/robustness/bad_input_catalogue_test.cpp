// The bad-input catalogue: malformed and hostile scene files, data files (CSV, IES, OBJ, texture
// images), command-line arguments and output paths, each run through the built `spectral` or
// `compare` program. Every case asserts the exit status, a message on stderr that matches the
// case's pattern (for a file: its name and line:column or JSON pointer), and that the run left the
// folder exactly as it found it: the outputs of a "previous run" (sentinel files at the output
// paths) keep their bytes, and no file appeared (temporaries included).
//
// One table, one parameterised test. Cases for the parser defects another branch fixes (named-
// spectrum recursion depth, /dev/zero and size caps, NUL bytes, negative CSV values, NaN in OBJ,
// render.white 0, `spectral color -1`, a CSV path that is a folder, srgb, ior validity) are not
// here; they are added where those fixes land.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "cli_harness.h"

namespace {

using namespace robustness;

struct Case {
  std::string name;     // test name: letters, digits, underscores
  std::string program;  // "spectral" or "compare"
  std::vector<std::pair<std::string, std::string>> files;  // written before the run (*.sh executable)
  std::string args;     // run in the case's folder
  int exit;             // expected exit status
  std::string pattern;  // ECMAScript regex that stderr must contain
  std::vector<std::string> previous = {"out.exr", "out.png"};  // outputs a previous run left
};

// The scene of most cases: one part replaced. One part per line, so that a located message in
// the replaced part points at its line.
std::string scene(const std::map<std::string, std::string>& parts) {
  std::map<std::string, std::string> p{
      {"camera", R"({"position": [0, 1, -5], "look_at": [0, 1, 0], "up": [0, 1, 0], "fov": 40, "resolution": [8, 6]})"},
      {"materials", R"({"red": {"model": "phong", "kd": {"rgb": [0.5, 0.1, 0.1]}, "ks": 0.3, "m": 40}})"},
      {"lights", R"([{"type": "point", "position": [2, 4, -3], "I": 10}])"},
      {"objects", R"([{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red"}])"},
      {"render", R"({"spp": 1, "seed": 1})"},
      {"extra", ""}};
  for (const auto& [k, v] : parts) p.at(k) = v;
  return "{\n\"camera\": " + p["camera"] + ",\n\"materials\": " + p["materials"] + ",\n\"lights\": " + p["lights"] +
         ",\n\"objects\": " + p["objects"] + ",\n\"render\": " + p["render"] + p["extra"] + "\n}\n";
}
const std::string kGood = scene({});

// "scene.json:LINE:COLUMN: at POINTER" followed (anywhere on the line) by `what`.
std::string at(const std::string& pointer, const std::string& what = "") {
  return "scene\\.json:[0-9]+:[0-9]+: at " + pointer + "\\b[^\\n]*" + what;
}

Case render(std::string name, std::map<std::string, std::string> parts, std::string pattern,
            std::vector<std::pair<std::string, std::string>> extraFiles = {}) {
  Case c{std::move(name), "spectral", {{"scene.json", scene(parts)}}, "render scene.json -o out.exr --png out.png", 1,
         std::move(pattern)};
  for (auto& f : extraFiles) c.files.push_back(std::move(f));
  return c;
}
Case renderText(std::string name, std::string text, std::string pattern) {
  return Case{std::move(name), "spectral", {{"scene.json", std::move(text)}}, "render scene.json -o out.exr --png out.png",
              1, std::move(pattern)};
}
Case cli(std::string name, std::string args, int exit, std::string pattern) {
  return Case{std::move(name), "spectral", {{"scene.json", kGood}}, std::move(args), exit, std::move(pattern)};
}
Case cmp(std::string name, std::string args, int exit, std::string pattern,
         std::vector<std::pair<std::string, std::string>> files = {}) {
  files.insert(files.begin(), {"scene.json", kGood});
  Case c{std::move(name), "compare", std::move(files), std::move(args), exit, std::move(pattern)};
  c.previous = {"out/index.html"};
  return c;
}

const std::string kIesHead = "IESNA:LM-63-2002\n[TEST] catalogue\nTILT=NONE\n";
const std::string kIesGood = kIesHead + "1 -1 1.0 3 1 1 2 0.1 0.1 0.0\n1.0 1.0 40\n0 45 90\n0\n100 50 0\n";
std::map<std::string, std::string> gonio(const std::string& file) {
  return {{"lights", R"([{"type": "goniometric", "position": [0, 3, 0], "ies": ")" + file + R"("}])"}};
}
std::map<std::string, std::string> kdFile(const std::string& file) {
  return {{"materials", R"({"red": {"kd": {"file": ")" + file + R"("}}})"}};
}
std::map<std::string, std::string> objMesh(const std::string& file) {
  return {{"objects", R"([{"type": "mesh", "file": ")" + file + R"(", "material": "red"}])"}};
}
std::map<std::string, std::string> texture(const std::string& file) {
  return {{"materials", R"({"red": {"kd": {"texture": ")" + file + R"("}}})"}};
}

std::vector<Case> catalogue() {
  std::vector<Case> c;
  // --- JSON syntax ---------------------------------------------------------------------------
  c.push_back(renderText("EmptyFile", "", "scene\\.json:1:1: .*(syntax|JSON|empty)"));
  c.push_back(renderText("TruncatedObject", "{\"camera\": {\"fov\": 40,\n", "scene\\.json:[0-9]+:[0-9]+: .*(syntax|JSON)"));
  c.push_back(renderText("TrailingComma", "{\"render\": {\"spp\": 1,}\n}\n", "scene\\.json:1:[0-9]+: .*(syntax|JSON)"));
  c.push_back(renderText("SingleQuotes", "{'render': {}}\n", "scene\\.json:1:2: .*(syntax|JSON)"));
  c.push_back(renderText("TopLevelArray", "[1, 2, 3]\n", "scene\\.json:1:1: expected a scene \\(an object\\), found an array"));
  c.push_back(renderText("TopLevelNumber", "42\n", "scene\\.json:[0-9]+:[0-9]+: .*object"));
  c.push_back(renderText("DuplicateKey", "{\"render\": {\"spp\": 1, \"spp\": 2}}\n", at("/render/spp", "duplicate")));
  c.push_back(renderText("UnterminatedComment", "{\"render\": {\"spp\": 1}} /* never closed\n",
                         "scene\\.json:[0-9]+:[0-9]+: .*(comment|syntax)"));
  c.push_back(renderText("InvalidUtf8", "{\"description\": \"\xff\xfe\"}\n", "scene\\.json:1:[0-9]+: .*(UTF-8|syntax)"));
  c.push_back(renderText("UnknownTopLevelKeySuggests", "{\"camra\": {}}\n", at("/camra", "did you mean 'camera'")));
  c.push_back(renderText("NumberBeyondFloat", "{\"camera\": {\"fov\": 1e999}}\n", at("/camera/fov")));
  // --- camera ----------------------------------------------------------------------------------
  const std::string cam0 = R"({"position": [0, 1, -5], "look_at": [0, 1, 0], "up": [0, 1, 0], )";
  c.push_back(render("FovZero", {{"camera", cam0 + R"("fov": 0})"}}, at("/camera/fov", "0 < fov < 180")));
  c.push_back(render("Fov180", {{"camera", cam0 + R"("fov": 180})"}}, at("/camera/fov", "0 < fov < 180")));
  c.push_back(render("FovString", {{"camera", cam0 + R"("fov": "wide"})"}}, at("/camera/fov", "expected a number")));
  c.push_back(render("ResolutionZero", {{"camera", cam0 + R"("resolution": [0, 0]})"}}, at("/camera/resolution/0")));
  c.push_back(render("ResolutionHuge", {{"camera", cam0 + R"("resolution": [100000, 100000]})"}},
                     at("/camera/resolution/0", "32768")));
  c.push_back(render("ResolutionTooManyPixels", {{"camera", cam0 + R"("resolution": [32768, 32768]})"}},
                     at("/camera/resolution", "2\\^28")));
  c.push_back(render("ResolutionFraction", {{"camera", cam0 + R"("resolution": [320.5, 240]})"}},
                     at("/camera/resolution/0", "integer")));
  c.push_back(render("ResolutionOneNumber", {{"camera", cam0 + R"("resolution": [320]})"}},
                     at("/camera/resolution", "\\[width, height\\]")));
  c.push_back(render("ResolutionNegative", {{"camera", cam0 + R"("resolution": [-8, 6]})"}}, at("/camera/resolution/0")));
  c.push_back(render("LookAtIsPosition", {{"camera", R"({"position": [1, 1, 1], "look_at": [1, 1, 1]})"}},
                     at("/camera/look_at", "differ")));
  c.push_back(render("UpParallel", {{"camera", R"({"position": [0, 0, -5], "look_at": [0, 0, 0], "up": [0, 0, 1]})"}},
                     at("/camera/up", "parallel")));
  c.push_back(render("UpZero", {{"camera", R"({"up": [0, 0, 0]})"}}, at("/camera/up")));
  c.push_back(render("PositionTwoNumbers", {{"camera", R"({"position": [1, 2]})"}}, at("/camera/position")));
  c.push_back(render("CameraUnknownKey", {{"camera", R"({"positon": [0, 1, -5]})"}},
                     at("/camera/positon", "did you mean 'position'")));
  c.push_back(render("CameraNotObject", {{"camera", "[1, 2, 3]"}}, at("/camera")));
  // --- render ----------------------------------------------------------------------------------
  c.push_back(render("SppZero", {{"render", R"({"spp": 0})"}}, at("/render/spp")));
  c.push_back(render("SppHuge", {{"render", R"({"spp": 2000000})"}}, at("/render/spp", "1048576")));
  c.push_back(render("WavelengthsFive", {{"render", R"({"wavelengths": 5})"}}, at("/render/wavelengths", "4, 8 or 16")));
  c.push_back(render("SeedNegative", {{"render", R"({"seed": -1})"}}, at("/render/seed", "4294967295")));
  c.push_back(render("SeedTooLarge", {{"render", R"({"seed": 4294967296})"}}, at("/render/seed", "4294967295")));
  c.push_back(render("SamplingUnknown", {{"render", R"({"sampling": "random"})"}}, at("/render/sampling")));
  c.push_back(render("MaxDepthTooDeep", {{"render", R"({"max_depth": 300})"}}, at("/render/max_depth", "256")));
  c.push_back(render("ObserverUnknown", {{"render", R"({"observer": "1950"})"}}, at("/render/observer")));
  c.push_back(render("AdaptationUnknown", {{"render", R"({"adaptation": "vonkries"})"}}, at("/render/adaptation")));
  c.push_back(render("ThresholdOne", {{"render", R"({"threshold": 1})"}}, at("/render/threshold")));
  c.push_back(render("FilterUnknown", {{"render", R"({"filter": "lanczos"})"}}, at("/render/filter")));
  c.push_back(render("FilterNegativeRadius", {{"render", R"({"filter": {"type": "gaussian", "radius": -1}})"}},
                     at("/render/filter/radius")));
  c.push_back(render("AlgorithmUnknown", {{"render", R"({"algorithm": "pathtracer"})"}}, at("/render/algorithm")));
  c.push_back(render("DispersionUnknown", {{"render", R"({"dispersion": "both"})"}}, at("/render/dispersion")));
  c.push_back(render("LightCutoffNegative", {{"render", R"({"light_cutoff": -1})"}}, at("/render/light_cutoff")));
  c.push_back(render("RenderUnknownKey", {{"render", R"({"samples": 4})"}}, at("/render/samples", "unknown key")));
  // --- materials -------------------------------------------------------------------------------
  c.push_back(render("ModelUnknown", {{"materials", R"({"red": {"model": "cook-torrance"}})"}}, at("/materials/red/model")));
  c.push_back(render("KdNegative", {{"materials", R"({"red": {"kd": -0.5}})"}}, at("/materials/red/kd")));
  c.push_back(render("KdRgbAboveOne", {{"materials", R"({"red": {"kd": {"rgb": [1.5, 0, 0]}}})"}},
                     at("/materials/red/kd")));
  c.push_back(render("KdRgbTwoComponents", {{"materials", R"({"red": {"kd": {"rgb": [1, 0]}}})"}},
                     at("/materials/red/kd")));
  c.push_back(render("ExponentZero", {{"materials", R"({"red": {"m": 0}})"}}, at("/materials/red/m")));
  c.push_back(render("MaterialUnknownKey", {{"materials", R"({"red": {"kdd": 0.5}})"}},
                     at("/materials/red/kdd", "did you mean 'kd'")));
  c.push_back(render("MaterialNameUnknown", {{"objects", R"([{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "blue"}])"}},
                     at("/objects/0/material", "blue")));
  c.push_back(render("MaterialMissing", {{"objects", R"([{"type": "sphere", "center": [0, 1, 0], "radius": 1}])"}},
                     at("/objects/0", "material")));
  c.push_back(render("KtAboveOne", {{"materials", R"({"red": {"kt": 1.5}})"}}, at("/materials/red/kt")));
  c.push_back(render("TransparencyUnknown", {{"materials", R"({"red": {"kt": 0.5, "transparency": "foggy"}})"}},
                     at("/materials/red/transparency")));
  c.push_back(render("CheckerOneEntry", {{"materials", R"({"red": {"kd": {"checker": [0.5]}}})"}},
                     at("/materials/red/kd", "two spectra")));
  c.push_back(render("TextureMissingFile", texture("nowhere.png"), at("/materials/red/kd/texture", "nowhere\\.png")));
  c.push_back(render("TextureNotAnImage", texture("fake.png"), at("/materials/red/kd/texture", "fake\\.png"),
                     {{"fake.png", "this is not a PNG file\n"}}));
  c.push_back(render("TextureTruncatedPng", texture("cut.png"), at("/materials/red/kd/texture", "cut\\.png"),
                     {{"cut.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)}}));
  c.push_back(render("TextureIsAFolder", texture("folder.png"), at("/materials/red/kd/texture", "folder\\.png"),
                     {{"folder.png/keep", "x"}}));
  // --- spectra ---------------------------------------------------------------------------------
  c.push_back(render("IlluminantUnknown", {{"lights", R"([{"type": "ambient", "Ea": {"illuminant": "X42"}}])"}},
                     at("/lights/0/Ea")));
  c.push_back(render("BlackbodyNegative", {{"lights", R"([{"type": "ambient", "Ea": {"blackbody": -100}}])"}},
                     at("/lights/0/Ea")));
  c.push_back(render("DaylightTooCold", {{"lights", R"([{"type": "ambient", "Ea": {"daylight": 1000}}])"}},
                     at("/lights/0/Ea", "4000")));
  c.push_back(render("SamplesNotIncreasing", {{"materials", R"({"red": {"kd": {"samples": [[500, 0.5], [400, 0.2]]}}})"}},
                     at("/materials/red/kd")));
  c.push_back(render("SamplesNegativeValue", {{"materials", R"({"red": {"kd": {"samples": [[400, 0.5], [500, -0.2]]}}})"}},
                     at("/materials/red/kd")));
  c.push_back(render("SpectrumTwoForms", {{"materials", R"({"red": {"kd": {"rgb": [0.5, 0.5, 0.5], "blackbody": 3000}}})"}},
                     at("/materials/red/kd")));
  c.push_back(render("SpectrumScaleNegative", {{"materials", R"({"red": {"kd": {"rgb": [0.5, 0.5, 0.5], "scale": -1}}})"}},
                     at("/materials/red/kd/scale")));
  c.push_back(render("LiftUnknown", {{"materials", R"({"red": {"kd": {"rgb": [0.5, 0.5, 0.5], "lift": "magic"}}})"}},
                     at("/materials/red/kd/lift")));
  c.push_back(render("NamedSpectrumUnknown", {{"materials", R"({"red": {"kd": "warmm"}})"}}, at("/materials/red/kd", "warmm")));
  c.push_back(render("NamedSpectraCycle", {{"extra", ",\n\"spectra\": {\"a\": \"b\", \"b\": \"a\"}"}},
                     at("/spectra/[ab]", "refers to itself \\(a → b → a\\)")));
  c.push_back(render("CsvMissingFile", kdFile("nowhere.csv"), "nowhere\\.csv"));
  c.push_back(render("CsvBadNumber", kdFile("kd.csv"), "kd\\.csv:3: [^\\n]*abc", {{"kd.csv", "nm,v\n400,0.5\n500,abc\n"}}));
  c.push_back(render("CsvOneColumn", kdFile("kd.csv"), "kd\\.csv:[0-9]+: ", {{"kd.csv", "400\n500\n"}}));
  c.push_back(render("CsvNotIncreasing", kdFile("kd.csv"), "kd\\.csv:3: [^\\n]*increas",
                     {{"kd.csv", "400,0.5\n600,0.5\n500,0.5\n"}}));
  c.push_back(render("CsvEmpty", kdFile("kd.csv"), "kd\\.csv: no data rows", {{"kd.csv", ""}}));
  c.push_back(render("CsvHeaderOnly", kdFile("kd.csv"), "kd\\.csv: no data rows", {{"kd.csv", "wavelength_nm,value\n"}}));
  c.push_back(render("CsvInfinity", kdFile("kd.csv"), "kd\\.csv:2: [^\\n]*finite", {{"kd.csv", "400,0.5\n500,inf\n"}}));
  // --- lights ----------------------------------------------------------------------------------
  c.push_back(render("LightTypeUnknown", {{"lights", R"([{"type": "laser"}])"}}, at("/lights/0/type", "laser")));
  c.push_back(render("PointWithoutIntensity", {{"lights", R"([{"type": "point", "position": [0, 3, 0]}])"}},
                     at("/lights/0", "'I'")));
  c.push_back(render("AttenuationAllZero", {{"lights", R"([{"type": "point", "position": [0, 3, 0], "I": 1, "attenuation": [0, 0, 0]}])"}},
                     at("/lights/0/attenuation")));
  c.push_back(render("SpotAngleZero", {{"lights", R"([{"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "I": 1, "angle": 0}])"}},
                     at("/lights/0/angle")));
  c.push_back(render("SpotAngleTooWide", {{"lights", R"([{"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "I": 1, "angle": 200}])"}},
                     at("/lights/0/angle")));
  c.push_back(render("AreaSamplesZero", {{"lights", R"([{"type": "area", "corner": [0, 3, 0], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "M": 1, "samples": 0}])"}},
                     at("/lights/0/samples")));
  c.push_back(render("AreaDiscRadiusZero", {{"lights", R"([{"type": "area", "shape": "disc", "center": [0, 3, 0], "normal": [0, -1, 0], "radius": 0, "M": 1}])"}},
                     at("/lights/0/radius")));
  c.push_back(render("AmbientWithoutEa", {{"lights", R"([{"type": "ambient"}])"}}, at("/lights/0", "'Ea'")));
  c.push_back(render("DirectionalZeroDirection", {{"lights", R"([{"type": "directional", "direction": [0, 0, 0], "I": 1}])"}},
                     at("/lights/0/direction")));
  c.push_back(render("LightsNotArray", {{"lights", R"({"type": "point"})"}}, at("/lights")));
  // --- IES files -------------------------------------------------------------------------------
  c.push_back(render("IesMissingFile", gonio("nowhere.ies"), "nowhere\\.ies"));
  c.push_back(render("IesGarbage", gonio("lamp.ies"), at("/lights/0/ies", "lamp\\.ies: no TILT= line"), {{"lamp.ies", "hello\nworld\n"}}));
  c.push_back(render("IesTiltInclude", gonio("lamp.ies"), "lamp\\.ies:[0-9]+[^\\n]*TILT",
                     {{"lamp.ies", "IESNA:LM-63-2002\nTILT=INCLUDE\n1\n"}}));
  c.push_back(render("IesTypeA", gonio("lamp.ies"), "lamp\\.ies:[0-9]+[^\\n]*(type|Type)",
                     {{"lamp.ies", kIesHead + "1 -1 1.0 3 1 3 2 0.1 0.1 0.0\n1.0 1.0 40\n0 45 90\n0\n100 50 0\n"}}));
  c.push_back(render("IesTruncatedCandela", gonio("lamp.ies"), "lamp\\.ies:[0-9]+",
                     {{"lamp.ies", kIesHead + "1 -1 1.0 3 1 1 2 0.1 0.1 0.0\n1.0 1.0 40\n0 45 90\n0\n100 50\n"}}));
  c.push_back(render("IesNegativeAngleCount", gonio("lamp.ies"), "lamp\\.ies:[0-9]+",
                     {{"lamp.ies", kIesHead + "1 -1 1.0 -3 1 1 2 0.1 0.1 0.0\n1.0 1.0 40\n0 45 90\n0\n100 50 0\n"}}));
  c.push_back(render("IesBothFileAndTable",
                     {{"lights", R"([{"type": "goniometric", "position": [0, 3, 0], "ies": "lamp.ies", "table": {"vertical": [0, 90], "horizontal": [0], "values": [[1, 0]]}}])"}},
                     at("/lights/0"), {{"lamp.ies", kIesGood}}));
  // --- objects, OBJ files, transforms ----------------------------------------------------------
  c.push_back(render("SphereRadiusZero", {{"objects", R"([{"type": "sphere", "center": [0, 1, 0], "radius": 0, "material": "red"}])"}},
                     at("/objects/0/radius")));
  c.push_back(render("SphereRadiusNegative", {{"objects", R"([{"type": "sphere", "center": [0, 1, 0], "radius": -1, "material": "red"}])"}},
                     at("/objects/0/radius")));
  c.push_back(render("ObjectTypeUnknown", {{"objects", R"([{"type": "torus", "material": "red"}])"}}, at("/objects/0/type")));
  c.push_back(render("PlaneNormalZero", {{"objects", R"([{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0], "material": "red"}])"}},
                     at("/objects/0/normal")));
  c.push_back(render("BoxInsideOut", {{"objects", R"([{"type": "box", "min": [1, 1, 1], "max": [0, 2, 2], "material": "red"}])"}},
                     at("/objects/0")));
  c.push_back(render("MeshIndexOutOfRange", {{"objects", R"([{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 7]], "material": "red"}])"}},
                     at("/objects/0/triangles")));
  c.push_back(render("MeshRepeatedIndex", {{"objects", R"([{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "triangles": [[0, 1, 1]], "material": "red"}])"}},
                     at("/objects/0/triangles")));
  c.push_back(render("ObjMissingFile", objMesh("nowhere.obj"), "nowhere\\.obj"));
  c.push_back(render("ObjFaceIndexOutOfRange", objMesh("m.obj"), "m\\.obj[^\\n]*vertex",
                     {{"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"}}));
  c.push_back(render("ObjNoFaces", objMesh("m.obj"), "m\\.obj[^\\n]*no faces", {{"m.obj", "v 0 0 0\nv 1 0 0\n"}}));
  c.push_back(render("ObjNormalIndexOutOfRange", objMesh("m.obj"), "m\\.obj[^\\n]*normal",
                     {{"m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//5\n"}}));
  c.push_back(render("QuadNotParallelogram", {{"objects", R"([{"type": "quad", "points": [[0, 0, 0], [1, 0, 0], [3, 2, 0], [0, 1, 0]], "material": "red"}])"}},
                     at("/objects/0/points", "parallelogram")));
  c.push_back(render("TransformScaleZero", {{"objects", R"([{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red", "transform": {"scale": 0}}])"}},
                     at("/objects/0/transform")));
  c.push_back(render("TransformMatrixNotAffine", {{"objects", R"([{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red", "transform": {"matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}}])"}},
                     at("/objects/0/transform/matrix")));
  c.push_back(render("TransformMatrixSingular", {{"objects", R"([{"type": "sphere", "center": [0, 1, 0], "radius": 1, "material": "red", "transform": {"matrix": [[1,0,0,0],[0,0,0,0],[0,0,1,0],[0,0,0,1]]}}])"}},
                     at("/objects/0/transform")));
  // --- fog -------------------------------------------------------------------------------------
  c.push_back(render("FogNearBeyondFar", {{"extra", ",\n\"fog\": {\"color\": 0.5, \"near\": 10, \"far\": 1}"}}, at("/fog")));
  c.push_back(render("FogKMinAboveKMax", {{"extra", ",\n\"fog\": {\"color\": 0.5, \"near\": 1, \"far\": 10, \"k_max\": 0.2, \"k_min\": 0.5}"}},
                     at("/fog/k_min")));
  // --- command line of `spectral` --------------------------------------------------------------
  const std::string r = "render scene.json -o out.exr --png out.png ";
  c.push_back(cli("ThreadsAboveMaximum", r + "--threads 65537", 2, "--threads[^\\n]*1024"));
  c.push_back(cli("ThreadsNegative", r + "--threads -1", 2, "--threads"));
  c.push_back(cli("SeedNegativeFlag", r + "--seed -1", 2, "--seed[^\\n]*4294967295"));
  c.push_back(cli("SeedTwoToThe64", r + "--seed 18446744073709551616", 2, "--seed[^\\n]*4294967295"));
  c.push_back(cli("SeedTwoToThe32", r + "--seed 4294967296", 2, "--seed[^\\n]*4294967295"));
  c.push_back(cli("SeedNotANumber", r + "--seed abc", 2, "--seed"));
  c.push_back(cli("SppZeroFlag", r + "--spp 0", 2, "--spp"));
  c.push_back(cli("SppTooManyFlag", r + "--spp 2000000", 2, "--spp"));
  c.push_back(cli("WavelengthsFiveFlag", r + "--wavelengths 5", 2, "--wavelengths"));
  c.push_back(cli("SamplingUnknownFlag", r + "--sampling random", 2, "--sampling"));
  c.push_back(cli("PixelUnknownFlag", r + "--pixel random", 2, "--pixel"));
  c.push_back(cli("SpectralBinsZero", r + "--spectral-bins 0", 2, "--spectral-bins"));
  c.push_back(cli("SpectralBinsTooMany", r + "--spectral-bins 472", 2, "--spectral-bins"));
  c.push_back(cli("UnknownFlag", r + "--nope", 2, "--nope"));
  c.push_back(cli("MissingOutput", "render scene.json", 2, "--output"));
  c.push_back(cli("MissingScene", "render -o out.exr", 2, "scene"));
  c.push_back(cli("NoSubcommand", "", 2, "subcommand"));
  c.push_back(cli("UnknownSubcommand", "paint scene.json", 2, "unknown command 'paint' \\(expected one of: [^\\n]*render"));
  c.push_back(cli("SceneFileMissing", "render nowhere.json -o out.exr --png out.png", 1, "nowhere\\.json"));
  c.push_back(cli("SceneIsAFolder", "render . -o out.exr --png out.png", 1, "error: \\.: cannot read the scene file: it is a directory"));
  c.push_back(cli("ViewUnknown", r + "--view Nope", 1, "Nope"));
  c.push_back(cli("DisplayUnknown", r + "--display Nope", 1, "Nope"));
  c.push_back(cli("OcioConfigMissing", r + "--ocio nowhere.ocio", 1, "nowhere\\.ocio"));
  c.push_back(cli("InfoSceneMissing", "info nowhere.json", 1, "nowhere\\.json"));
  c.push_back(cli("ColorSpecUnknown", "color nosuchspectrum", 1, "nosuchspectrum"));
  c.push_back(cli("IorWithoutWavelength", "ior N-BK7", 2, "--wavelength"));
  // --- output paths ----------------------------------------------------------------------------
  c.push_back(cli("OutputWrongExtension", "render scene.json -o out.png", 1, "-o 'out\\.png'[^\\n]*\\.exr"));
  c.push_back(cli("PngWrongExtension", "render scene.json -o out.exr --png out.tiff", 1, "--png 'out\\.tiff'[^\\n]*\\.png"));
  c.push_back(cli("OutputIntoProc", "render scene.json -o /proc/x.exr", 1, "cannot write '/proc/x\\.exr'"));
  c.push_back(cli("PngIntoProcKeepsExr", "render scene.json -o out.exr --png /proc/x.png", 1, "cannot write '/proc/x\\.png'"));
  c.push_back(cli("SpectralExrIntoProcKeepsAll", r + "--spectral-exr /proc/s.exr", 1, "cannot write '/proc/s\\.exr'"));
  c.push_back(cli("OutputIntoMissingProcFolder", "render scene.json -o /proc/nowhere/x.exr", 1,
                  "cannot write '/proc/nowhere/x\\.exr'"));
  c.push_back(Case{"OutputIsAFolder", "spectral", {{"scene.json", kGood}, {"taken.exr/keep", "x"}},
                   "render scene.json -o taken.exr", 1, "cannot write 'taken\\.exr': [^\\n]*folder", {}});
  c.push_back(Case{"OutputBelowAFile", "spectral", {{"scene.json", kGood}, {"file.txt", "x"}},
                   "render scene.json -o file.txt/out.exr", 1, "cannot write 'file\\.txt/out\\.exr': 'file\\.txt' is not a folder", {}});
  c.push_back(cli("OutputTwice", r + "--spectral-exr out.exr", 1, "cannot write 'out\\.exr'[^\\n]*same file"));
  c.push_back(cli("OutputEmpty", "render scene.json -o ''", 1, "-o ''"));
  // --- compare ---------------------------------------------------------------------------------
  c.push_back(cmp("CompareTimeoutNegative", "run scene.json -o out --pov-timeout -5", 2, "--pov-timeout[^\\n]*positive"));
  c.push_back(cmp("CompareTimeoutZero", "run scene.json -o out --pov-timeout 0", 2, "--pov-timeout[^\\n]*positive"));
  c.push_back(cmp("CompareTimeoutNan", "run scene.json -o out --pov-timeout nan", 2, "--pov-timeout[^\\n]*positive"));
  c.push_back(cmp("CompareThreadsAboveMaximum", "run scene.json -o out --threads 5000", 2, "--threads"));
  c.push_back(cmp("CompareSppNegative", "run scene.json -o out --spp -3", 2, "--spp"));
  c.push_back(cmp("CompareProgramNoSuchFile", "run scene.json -o out --povray /no/such/povray", 1,
                  "cannot run '/no/such/povray': no such file"));
  c.push_back(cmp("CompareProgramIsAFolder", "run scene.json -o out --povray ./", 1, "cannot run '\\./': it is a folder"));
  c.push_back(cmp("CompareProgramNotExecutable", "run scene.json -o out --povray ./scene.json", 1,
                  "cannot run '\\./scene\\.json': not an executable file"));
  c.push_back(cmp("CompareProgramNotOnPath", "run scene.json -o out --povray no-such-povray-xyz", 1,
                  "cannot run 'no-such-povray-xyz': not found on PATH"));
  c.push_back(cmp("CompareSceneMissing", "run nowhere.json -o out", 2, "nowhere\\.json"));
  c.push_back(cmp("CompareSuiteNotAFolder", "suite scene.json -o out", 2, "scene\\.json"));
  c.push_back(cmp("CompareTranslateBadScene", "translate bad.json", 1, "bad\\.json:[0-9]+:[0-9]+: at /render/spp",
                  {{"bad.json", "{\"render\": {\"spp\": 0}}\n"}}));
  c.push_back(cmp("CompareImagesMissing", "images a.exr nowhere.exr", 1, "cannot read[^\\n]*(a|nowhere)\\.exr"));
  c.push_back(cmp("CompareImagesNotImages", "images a.exr b.exr", 1, "a\\.exr",
                  {{"a.exr", "not an image\n"}, {"b.exr", "not an image either\n"}}));
  c.push_back(cmp("CompareImagesFractionAboveOne", "images a.exr b.exr --max-fraction-over 2", 2, "--max-fraction-over"));
  c.push_back(cmp("CompareUnknownSubcommand", "paint", 2, "unknown command 'paint' \\(expected one of: [^\\n]*run"));
  return c;
}

// gtest prints a parameter that fails; the name and arguments say which case it is.
[[maybe_unused]] void PrintTo(const Case& c, std::ostream* os) { *os << c.name << ": " << c.program << " " << c.args; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, FailsCleanlyAndTouchesNothing) {
  const Case& k = GetParam();
  const std::string program = k.program == "compare" ? kCompare : kSpectral;
  ASSERT_TRUE(fs::exists(program)) << program << " is missing: build it first";
  const fs::path root = fs::temp_directory_path() / ("spectral_catalogue_" + std::to_string(::getpid()) + "_" + k.name);
  const fs::path dir = root / "work";
  fs::remove_all(root);
  fs::create_directories(dir);
  for (const auto& [name, text] : k.files) {
    writeBytes(dir / name, text);
    if (name.size() > 3 && name.substr(name.size() - 3) == ".sh") fs::permissions(dir / name, fs::perms::owner_all);
  }
  for (const std::string& out : k.previous) writeBytes(dir / out, "the previous output at " + out + " of case " + k.name);
  const auto before = snapshot(dir);

  const RunResult r = runIn(dir, program, k.args, root / "stderr.txt");
  if (std::getenv("CATALOGUE_PRINT")) std::printf("%s [%d] %s", k.name.c_str(), r.status, r.err.c_str());

  EXPECT_EQ(r.status, k.exit) << k.args << "\nstderr: " << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(k.pattern))) << "stderr does not match /" << k.pattern << "/:\n" << r.err;
  const auto after = snapshot(dir);
  for (const auto& [path, bytes] : after) {
    const auto it = before.find(path);
    if (it == before.end()) ADD_FAILURE() << "the run left a new file: " << path;
    else EXPECT_TRUE(it->second == bytes) << "the run changed " << path;
  }
  for (const auto& [path, bytes] : before) EXPECT_TRUE(after.count(path)) << "the run removed " << path;
  if (!HasFailure()) fs::remove_all(root);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(BadInputCatalogue, HasEightyCasesOrMore) {
  const auto cases = catalogue();
  EXPECT_GE(cases.size(), 80u);
  std::map<std::string, int> names;
  for (const Case& c : cases) EXPECT_EQ(++names[c.name], 1) << "case name used twice: " << c.name;
}

}  // namespace
