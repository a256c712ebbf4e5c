// The compare block's "path_reference" (a radiosity scene's second comparison, against our path
// tracer): its keys and defaults, and located errors for bad values and for non-radiosity scenes.
#include <gtest/gtest.h>

#include "spectral/scene/scene_error.h"
#include "spectral/scene/scene_loader.h"

namespace spectral {
namespace {

std::string sceneWith(const std::string& algorithm, const std::string& pathReference) {
  return R"({"camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "resolution": [8, 8]},
 "materials": {"m": {"kd": 0.5, "emission": 1}},
 "objects": [{"type": "quad", "corner": [-1, -1, 0], "edge1": [2, 0, 0], "edge2": [0, 2, 0], "material": "m"}],
 "render": {"algorithm": ")" + algorithm + R"("},
 "compare": {"max_mean_delta_e": 3,
  "path_reference": )" + pathReference + "}}";
}

TEST(PathReferenceKey, KeysAndDefaults) {
  const Scene d = parseScene(sceneWith("radiosity", "{}"), "s.json");
  ASSERT_TRUE(d.comparison && d.comparison->pathReference);
  EXPECT_EQ(d.comparison->pathReference->spp, 256);
  EXPECT_EQ(d.comparison->pathReference->wavelengths, 16);
  EXPECT_EQ(d.comparison->pathReference->maxDepth, 16);
  EXPECT_EQ(d.comparison->pathReference->block, 1);
  EXPECT_FALSE(d.comparison->pathReference->maxMeanDeltaE);
  EXPECT_EQ(*d.comparison->maxMeanDeltaE, 3.0);  // the POV-Ray limits stay the block's own

  const Scene s = parseScene(sceneWith("radiosity", R"({"spp": 64, "wavelengths": 8, "max_depth": 9, "block": 2,
    "max_mean_delta_e": 1.5, "max_p99_delta_e": 4, "reason": "measured"})"),
                             "s.json");
  const auto& p = *s.comparison->pathReference;
  EXPECT_EQ(p.spp, 64);
  EXPECT_EQ(p.wavelengths, 8);
  EXPECT_EQ(p.maxDepth, 9);
  EXPECT_EQ(p.block, 2);
  EXPECT_EQ(*p.maxMeanDeltaE, 1.5);
  EXPECT_EQ(*p.maxP99DeltaE, 4.0);
  EXPECT_EQ(p.reason, "measured");
}

TEST(PathReferenceKey, BadValuesAreLocatedErrors) {
  const struct {
    const char* block;
    const char* pointer;
  } cases[] = {{R"({"spp": 0})", "/compare/path_reference/spp"},
               {R"({"wavelengths": 5})", "/compare/path_reference/wavelengths"},
               {R"({"block": 65})", "/compare/path_reference/block"},
               {R"({"max_mean_delta_e": -1})", "/compare/path_reference/max_mean_delta_e"},
               {R"({"reference": "povray"})", "/compare/path_reference/reference"},
               {"3", "/compare/path_reference"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.block);
    try {
      parseScene(sceneWith("radiosity", c.block), "s.json");
      ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.jsonPath(), c.pointer) << e.what();
      EXPECT_EQ(e.file(), "s.json");
    }
  }
}

TEST(PathReferenceKey, OnlyForRadiosityScenes) {
  try {
    parseScene(sceneWith("local", "{}"), "s.json");
    ADD_FAILURE() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.jsonPath(), "/compare/path_reference") << e.what();
    EXPECT_NE(std::string(e.what()).find("radiosity"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spectral
