// Spectrum spec strings (`D65`, `blackbody:6500`, `rgb:…`, a number, a CSV path, `*scale`).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "spectral/color/colorimetry.h"
#include "spectral/color/spectrum_spec.h"

using namespace spectral;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::string& spec) {
  try {
    parseSpectrumSpec(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

// Issue 9 (`spectral color -1` printed a negative XYZ): no form gives a negative spectrum.
TEST(SpectrumSpec, NegativeIsAnError) {
  for (const char* spec : {"-1", " -0.5 ", "rgb:0.2,-0.1,0.3", "samples:400=0.5,700=-0.1", "D65*-2"}) {
    SCOPED_TRACE(spec);
    const std::string e = errorOf(spec);
    EXPECT_NE(e.find("a spectrum cannot be negative"), std::string::npos) << e;
  }
  EXPECT_EQ(parseSpectrumSpec("0").constantValue(), 0.0f);
  EXPECT_EQ(parseSpectrumSpec("D65*0")(500.0f), 0.0f);
}

TEST(SpectrumSpec, Forms) {
  EXPECT_EQ(parseSpectrumSpec("0.5").constantValue(), 0.5f);
  EXPECT_EQ(parseSpectrumSpec(" 1e-1 ").constantValue(), 0.1f);
  EXPECT_FLOAT_EQ(parseSpectrumSpec("0.5*2").constantValue(), 1.0f);
  EXPECT_EQ(parseSpectrumSpec("D65")(500.0f), illuminant("D65")(500.0f));
  EXPECT_EQ(parseSpectrumSpec("f11")(545.0f), illuminant("F11")(545.0f));
  EXPECT_EQ(parseSpectrumSpec("illuminant:A")(545.0f), illuminant("A")(545.0f));
  EXPECT_FLOAT_EQ(parseSpectrumSpec("D65*0.01")(560.0f), 1.0f);
  EXPECT_EQ(parseSpectrumSpec("daylight:5000")(450.0f), spectral::daylight(5000.0)(450.0f));
  const Spectrum bb = parseSpectrumSpec("blackbody:6500");
  EXPECT_EQ(bb.kind(), Spectrum::Kind::Blackbody);
  EXPECT_NEAR(bb(555.0f) / planck(555.0, 6500.0), 1.0, 1e-6);
  const Spectrum s = parseSpectrumSpec("samples:400=0.1, 500=0.5,700=0.9");
  EXPECT_FLOAT_EQ(s(450.0f), 0.3f);
  EXPECT_FLOAT_EQ(s(800.0f), 0.9f);  // a reflectance holds its ends
  EXPECT_EQ(parseSpectrumSpec("samples:400=1,500=1", RgbSpectrumKind::Illuminant)(800.0f), 0.0f);  // a light does not
}

TEST(SpectrumSpec, CsvPaths) {
  const fs::path dir = fs::temp_directory_path() / ("spectral_spec_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string p = (dir / "r.csv").string();
  std::ofstream(p) << "nm,red,green\n400,0.2,0.6\n700,0.4,0.8\n";
  EXPECT_FLOAT_EQ(parseSpectrumSpec(p)(550.0f), 0.3f);
  EXPECT_FLOAT_EQ(parseSpectrumSpec(p + "#2")(550.0f), 0.7f);
  EXPECT_FLOAT_EQ(parseSpectrumSpec(p + "#green")(550.0f), 0.7f);
  EXPECT_FLOAT_EQ(parseSpectrumSpec("file:" + p)(550.0f), 0.3f);
  EXPECT_FLOAT_EQ(parseSpectrumSpec(p + "*2")(550.0f), 0.6f);
  const std::string missing = (dir / "nope.csv").string();
  EXPECT_NE(errorOf(missing).find("cannot open spectrum file '" + missing + "'"), std::string::npos);
  fs::remove_all(dir);
}

TEST(SpectrumSpec, RgbLift) {
  // rgb: lifts linear Rec.709 to a reflectance (the RGB lift's own tests check its accuracy over
  // the gamut); here: the colour comes back under D65 to the lift's 1e-3 target.
  const Spectrum s = parseSpectrumSpec("rgb:0.2,0.5,0.8");
  EXPECT_GE(s.maxValue(), 0.0f);
  const Imath::V3d xyz = reflectanceToXyz(s, illuminant("D65")) / 100.0;
  const RgbColorSpace& cs = colorSpace("lin_rec709");
  const Imath::V3d w = whiteXyz(illuminant("D65"));
  const Imath::V3d rgb = cs.fromXyz(mul(adaptationMatrix(w, xyYToXyz(cs.white), AdaptationMethod::Bradford), xyz));
  EXPECT_NEAR(rgb.x, 0.2, 1e-3);
  EXPECT_NEAR(rgb.y, 0.5, 1e-3);
  EXPECT_NEAR(rgb.z, 0.8, 1e-3);
  EXPECT_NO_THROW(parseSpectrumSpec("rgb(acescg):0.2,0.5,0.8"));
  EXPECT_NE(errorOf("rgb:0.2,0.5").find("three comma-separated numbers"), std::string::npos);
  EXPECT_NE(errorOf("rgb:0.2,x,0.5").find("expected an rgb component, found 'x'"), std::string::npos);
  EXPECT_NE(errorOf("rgb(xyz):0.2,0.5,0.5").find("unknown colour space"), std::string::npos);
}

TEST(SpectrumSpec, ErrorsSayWhatWasExpectedAndSuggest) {
  std::string e = errorOf("daylihgt:5000");
  EXPECT_NE(e.find("did you mean 'daylight:5000'"), std::string::npos) << e;
  e = errorOf("blackbdy:6500");
  EXPECT_NE(e.find("did you mean 'blackbody:6500'"), std::string::npos) << e;
  e = errorOf("D6S");
  EXPECT_NE(e.find("did you mean 'D65'"), std::string::npos) << e;
  EXPECT_NE(e.find("blackbody:<K>"), std::string::npos) << e;  // the list of forms
  e = errorOf("F13");
  EXPECT_NE(e.find("unknown spectrum 'F13'"), std::string::npos) << e;
  EXPECT_NE(errorOf("blackbody:-5").find("positive"), std::string::npos);
  EXPECT_NE(errorOf("blackbody:hot").find("expected a temperature in kelvin"), std::string::npos);
  EXPECT_NE(errorOf("daylight:3000").find("4000 to 25000 K"), std::string::npos);
  EXPECT_NE(errorOf("D30").find("4000 to 25000 K"), std::string::npos);
  EXPECT_NE(errorOf("D65*x").find("expected a scale factor after '*'"), std::string::npos);
  EXPECT_NE(errorOf("*2").find("nothing before '*'"), std::string::npos);
  EXPECT_NE(errorOf("samples:400=1,300=2").find("increase strictly"), std::string::npos);
  EXPECT_NE(errorOf("samples:400").find("expected <nm>=<value>"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty spectrum"), std::string::npos);
  EXPECT_NE(errorOf("nan").find("unknown spectrum"), std::string::npos);
}

}  // namespace
