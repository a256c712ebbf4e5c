// render.radiosity's keys: the four solvers by name, the hierarchical solver's levels,
// bf_epsilon and passes, and located errors for values out of range.
#include <gtest/gtest.h>

#include "spectral/scene/scene_error.h"
#include "spectral/scene/scene_loader.h"

namespace spectral {
namespace {

std::string sceneWith(const std::string& radiosity) {
  return R"({"camera": {"position": [0, 0, -5], "look_at": [0, 0, 0], "resolution": [8, 8]},
 "materials": {"m": {"kd": 0.5, "emission": 1}},
 "objects": [{"type": "quad", "corner": [-1, -1, 0], "edge1": [2, 0, 0], "edge2": [0, 2, 0], "material": "m"}],
 "render": {"algorithm": "radiosity", "radiosity": )" + radiosity + "}}";
}

TEST(RadiositySettingsKeys, SolversByNameAndTheHierarchicalKeys) {
  for (RadiositySolver s : {RadiositySolver::Progressive, RadiositySolver::GaussSeidel, RadiositySolver::Jacobi,
                            RadiositySolver::Hierarchical}) {
    const std::string name = radiositySolverName(s);
    EXPECT_EQ(parseScene(sceneWith(R"({"solver": ")" + name + R"("})"), "s.json").render.radiosity.solver, s) << name;
  }
  const RadiositySettings d = parseScene(sceneWith("{}"), "s.json").render.radiosity;
  EXPECT_EQ(d.solver, RadiositySolver::Progressive);
  EXPECT_EQ(d.levels, 4);
  EXPECT_FLOAT_EQ(d.bfEpsilon, 2e-5f);
  EXPECT_EQ(d.passes, 3);
  const RadiositySettings h =
      parseScene(sceneWith(R"({"solver": "hierarchical", "levels": 2, "bf_epsilon": 1e-6, "passes": 5})"), "s.json").render.radiosity;
  EXPECT_EQ(h.levels, 2);
  EXPECT_FLOAT_EQ(h.bfEpsilon, 1e-6f);
  EXPECT_EQ(h.passes, 5);
}

TEST(RadiositySettingsKeys, BadValuesAreLocatedErrors) {
  const struct {
    const char* block;
    const char* pointer;
  } cases[] = {{R"({"solver": "hierarchic"})", "/render/radiosity/solver"},
               {R"({"levels": 13})", "/render/radiosity/levels"},
               {R"({"levels": -1})", "/render/radiosity/levels"},
               {R"({"bf_epsilon": 0})", "/render/radiosity/bf_epsilon"},
               {R"({"bf_epsilon": 1})", "/render/radiosity/bf_epsilon"},
               {R"({"passes": 0})", "/render/radiosity/passes"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.block);
    try {
      parseScene(sceneWith(c.block), "s.json");
      ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.jsonPath(), c.pointer) << e.what();
    }
  }
}

}  // namespace
}  // namespace spectral
