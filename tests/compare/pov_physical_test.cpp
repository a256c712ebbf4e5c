// The physical scenes' POV-Ray translation (compare/lib/pov_physical.h): lights × 1/π, no
// ambient light, radiosity with the measured settings, the lamp's stand-in no_radiosity.
#include <gtest/gtest.h>

#include <numbers>
#include <regex>
#include <string>

#include "compare/lib/pov_physical.h"
#include "compare/lib/pov_translate.h"
#include "spectral/scene/scene_loader.h"

using namespace spectral;
using namespace spectral::compare;

namespace {

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// The first light_source's colour's red component.
double firstLightRed(const std::string& sdl) {
  std::smatch m;
  const std::regex re(R"(light_source \{\n  <[^>]*>\n  color rgb <([-0-9.e+]+),)");
  if (!std::regex_search(sdl, m, re)) return -1.0;
  return std::stod(m[1].str());
}

}  // namespace

TEST(PovPhysical, CornellPathGetsRadiosityLightsOverPiAndNoAmbient) {
  Scene local = loadScene(std::string(SPECTRAL_SOURCE_DIR) + "/refscenes/cornell_path.json");
  ASSERT_EQ(local.render.algorithm, GlobalAlgorithm::Path);
  const PovTranslation p = translateToPov(local);
  local.render.algorithm = GlobalAlgorithm::Local;
  const PovTranslation l = translateToPov(local);
  // Physical: radiosity on (recursion_limit = max_depth − 1), ambient light 0.
  EXPECT_TRUE(has(p.sdl, "  radiosity {\n    count 200\n    recursion_limit 11\n")) << p.sdl.substr(0, 700);
  EXPECT_TRUE(has(p.sdl, "ambient_light rgb <0, 0, 0>")) << p.sdl.substr(0, 300);
  EXPECT_FALSE(has(l.sdl, "radiosity"));
  EXPECT_FALSE(has(l.sdl, "ambient_light rgb <0, 0, 0>"));  // the local box keeps its fill light
  // The same lightlets with 1/π of the colour (to the 7 digits printed).
  const double rp = firstLightRed(p.sdl), rl = firstLightRed(l.sdl);
  ASSERT_GT(rp, 0.0);
  ASSERT_GT(rl, 0.0);
  EXPECT_NEAR(rp / rl, std::numbers::inv_pi, 1e-6);
  // The lamp panel (the stand-in) is seen but not gathered; the walls are gathered.
  const size_t panel = p.sdl.find("// light\n");
  ASSERT_NE(panel, std::string::npos);
  const size_t end = p.sdl.find("\n}\n", panel);
  ASSERT_NE(end, std::string::npos);
  EXPECT_TRUE(has(p.sdl.substr(panel, end - panel), "no_radiosity")) << p.sdl.substr(panel, end - panel);
  size_t n = 0;
  for (size_t at = p.sdl.find("no_radiosity"); at != std::string::npos; at = p.sdl.find("no_radiosity", at + 1)) ++n;
  EXPECT_EQ(n, 1u);
}

TEST(PovPhysical, PhysicalAlgorithmsAreNamed) {
  EXPECT_TRUE(isPhysicalAlgorithm(GlobalAlgorithm::Path));
  EXPECT_FALSE(isPhysicalAlgorithm(GlobalAlgorithm::Local));
  EXPECT_FALSE(isPhysicalAlgorithm(GlobalAlgorithm::Hall));
}
