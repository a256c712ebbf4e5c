// areaLightStandIns (spectral/scene/physical_sources.h): the emitting quad that shows an area light
// to the camera is found, so that the physical algorithms count the lamp once.
#include <gtest/gtest.h>

#include <filesystem>

#include "spectral/scene/physical_sources.h"
#include "spectral/scene/scene_loader.h"

namespace spectral {
namespace {

Scene lampScene(const char* objects) {
  const std::string text = std::string(R"({
    "camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "resolution": [4, 4]},
    "materials": {"panel": {"model": "lambert", "emission": 1}, "white": {"model": "lambert", "kd": 0.5}},
    "lights": [
      {"type": "point", "position": [0, 3, 0], "I": 1},
      {"type": "area", "corner": [-1, 2, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 2], "M": 3},
      {"type": "area", "shape": "disc", "center": [0, 2, 0], "normal": [0, -1, 0], "radius": 1, "M": 3}],
    "objects": [)") + objects + "]}";
  return parseScene(text, "lamp.json");
}

TEST(PhysicalSources, QuadOnTheLightIsItsStandIn) {
  // The same parallelogram written from another corner, and a mesh of its four corners.
  const Scene s = lampScene(R"({"type": "quad", "corner": [0, -1, 0], "edge1": [1, 0, 0], "edge2": [0, 1, 0], "material": "white"},
      {"type": "quad", "corner": [1, 2, 1], "edge1": [-2, 0, 0], "edge2": [0, 0, -2], "material": "panel"})");
  const std::vector<int> standIn = areaLightStandIns(s);
  ASSERT_EQ(standIn.size(), 3u);
  EXPECT_EQ(standIn[0], -1);  // a point light has none
  EXPECT_EQ(standIn[1], 1);
  EXPECT_EQ(standIn[2], -1);  // nor has a disc
}

TEST(PhysicalSources, MeshOfTheFourCornersIsAStandIn) {
  const Scene s = lampScene(R"({"type": "mesh", "positions": [[-1, 2, -1], [1, 2, -1], [1, 2, 1], [-1, 2, 1]],
      "triangles": [[0, 1, 2], [0, 2, 3]], "material": "panel"})");
  EXPECT_EQ(areaLightStandIns(s)[1], 0);
}

TEST(PhysicalSources, ShiftedOrSmallerQuadIsNot) {
  // Off by 1e-3 of the diagonal (ten times the tolerance), and a quad inside the light.
  const Scene s = lampScene(R"({"type": "quad", "corner": [-1, 2.003, -1], "edge1": [2, 0, 0], "edge2": [0, 0, 2], "material": "panel"},
      {"type": "quad", "corner": [-0.5, 2, -0.5], "edge1": [1, 0, 0], "edge2": [0, 0, 1], "material": "panel"})");
  EXPECT_EQ(areaLightStandIns(s)[1], -1);
}

TEST(PhysicalSources, CornellLampPanelStandsInForTheLamp) {
  const Scene s = loadScene((std::filesystem::path(SPECTRAL_SOURCE_DIR) / "refscenes/cornell_box.json").string());
  const std::vector<int> standIn = areaLightStandIns(s);
  int lamp = -1;
  for (size_t i = 0; i < s.lights.size(); ++i)
    if (s.lights[i].name == "lamp") lamp = static_cast<int>(i);
  ASSERT_GE(lamp, 0);
  ASSERT_GE(standIn[lamp], 0);
  EXPECT_EQ(s.shapes[standIn[lamp]].name, "light");
}

}  // namespace
}  // namespace spectral
