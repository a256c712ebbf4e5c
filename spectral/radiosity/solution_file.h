// The radiosity solution file (`spectral radiosity SCENE -o SOLUTION`; FORMAT.md, "Radiosity
// solution file"): the view-independent result, enough to draw the scene from any camera
// without solving again. One JSON document:
//   {"format": "spectral-radiosity-solution", "version": 1, "scene": "<scene file>",
//    "bins_nm": [33 bin edges, 360 … 830],
//    "settings": {"solver", "elements", "max_edge", "threshold", "max_iterations", "ambient"},
//    "stats": {"elements", "iterations", "residual", "seconds", "form_factor_seconds"},
//    "vertices": [[x, y, z], …],                  world space
//    "triangles": [[a, b, c], …],                 the drawn elements, counter-clockwise from the front
//    "radiance": {"front": [[32 values], …], "back": [[32 values], …]}}   one row per vertex
// radiance: the spectral radiance L = B/π (per nm, the scene's units) that each side sends,
// at the vertex the area-weighted mean of its elements' (B + the ambient term), bin by bin.
// Written atomically (spectral/io/atomic_write.h). Reading checks every key, size, index and
// value (finite, ≥ 0) and throws std::runtime_error "FILE: at /pointer: what was expected".
#pragma once
#include <string>
#include <vector>

#include "solver.h"
#include "spectral/io/atomic_write.h"
#include "spectral_bins.h"

namespace spectral::radiosity {

struct DisplaySolution {
  std::string scene;
  std::vector<Imath::V3f> vertices;
  std::vector<std::array<int, 3>> triangles;
  // Per triangle, the element of the solved mesh it draws (displaySolution; not in the file:
  // empty for a solution read from one).
  std::vector<int> elementOf;
  std::vector<BinSpectrum> front, back;  // radiance per vertex
  RadiositySettings settings;
  int elements = 0, iterations = 0;
  double residual = 0.0, seconds = 0.0, formFactorSeconds = 0.0;
};

// The vertex radiances of a solved scene.
DisplaySolution displaySolution(const Scene& scene, const ElementMesh& mesh, const Solution& sol);

void writeSolution(const std::string& path, const DisplaySolution& s, AtomicWriteSet* set = nullptr);
DisplaySolution readSolution(const std::string& path);

}  // namespace spectral::radiosity
