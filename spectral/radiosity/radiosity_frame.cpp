#include "radiosity_frame.h"

#include <fmt/format.h>

#include <memory>
#include <stdexcept>

#include "final_gather.h"
#include "spectral/render/renderer.h"

namespace spectral::radiosity {

std::shared_ptr<const VertexRadiance> vertexRadiance(const DisplaySolution& s) {
  auto v = std::make_shared<VertexRadiance>();
  RasterMesh& m = v->mesh;
  m.positions = s.vertices;
  m.normals.assign(s.vertices.size(), Imath::V3f(0, 1, 0));
  m.uvs.assign(s.vertices.size(), Imath::V2f(0, 0));
  m.triangles = s.triangles;
  for (const auto& t : s.triangles) {
    const Imath::V3f& a = s.vertices[static_cast<size_t>(t[0])];
    const Imath::V3f n = (s.vertices[static_cast<size_t>(t[1])] - a).cross(s.vertices[static_cast<size_t>(t[2])] - a);
    const float len = n.length();
    m.faceNormals.push_back(len > 0.0f ? n / len : Imath::V3f(0, 1, 0));
    m.triangleShape.push_back(-1);
  }
  auto front = std::make_shared<std::vector<BinSpectrum>>(s.front);
  auto back = std::make_shared<std::vector<BinSpectrum>>(s.back);
  v->radiance = [front, back](int vertex, bool isFront, float lambda) {
    const auto& table = isFront ? *front : *back;
    return table[static_cast<size_t>(vertex)][static_cast<size_t>(binOf(lambda))];
  };
  return v;
}

RadiosityFrame renderRadiosityFrame(const Scene& scene, const RenderOptions& options, const DisplaySolution* loaded) {
  const bool gather = scene.render.radiosity.display == RadiosityDisplay::Gather;
  if (gather && loaded)
    throw std::invalid_argument(fmt::format(
        "{}: render.radiosity.display \"gather\" traces the elements' reflectances and emission, which a solution file does "
        "not hold: render without --solution (it solves again), or with display \"gouraud\"",
        scene.path));
  DisplaySolution solution;
  bool solved = false;
  std::shared_ptr<const IntegratorSource> gatherer;
  if (loaded) {
    solution = *loaded;
  } else {
    const SolvedScene s = solveScene(scene, options.threads);
    solution = displaySolution(scene, s.mesh, s.solution);
    if (gather) gatherer = finalGather(scene, s.mesh, solution, scene.render.radiosity.gatherRays);
    solved = true;
  }
  if (gatherer) {
    // The ray tracer's camera, pixel samples and film; the gather's illumination.
    RenderOptions o = options;
    o.integrators = gatherer;
    Renderer r(scene, o);
    RenderedFrame frame = finishedFrame(r, r.render());
    return RadiosityFrame{std::move(frame), std::move(solution), solved};
  }
  RasterRenderer r(scene, options, vertexRadiance(solution));
  RenderedFrame frame = finishedFrame(r, r.render());
  return RadiosityFrame{std::move(frame), std::move(solution), solved};
}

}  // namespace spectral::radiosity
