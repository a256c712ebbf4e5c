// The radiosity display: `spectral render` of a scene with "algorithm": "radiosity". The
// solution (solved now, or read from a solution file) is drawn from the scene's camera by the
// raster path (spectral/raster/raster_renderer.h, its VertexRadiance hook): the elements as
// triangles, the vertex radiances Gouraud-interpolated (perspective-correct unless
// render.interpolation says "screen"), a bin's value read at every film wavelength inside it
// (spectral_bins.h), then the film's CIE observer and OpenColorIO as for every render.
#pragma once
#include <string>

#include "solution_file.h"
#include "spectral/raster/render_frame.h"

namespace spectral::radiosity {

struct RadiosityFrame {
  RenderedFrame frame;  // Film has no default: built by renderRadiosityFrame
  DisplaySolution solution;
  bool solved = false;  // false: read from a file
};

// Solves the scene (render.radiosity) unless `loaded` is given, then draws it.
RadiosityFrame renderRadiosityFrame(const Scene& scene, const RenderOptions& options, const DisplaySolution* loaded = nullptr);

// The raster path's hook for a solution.
std::shared_ptr<const VertexRadiance> vertexRadiance(const DisplaySolution& s);

}  // namespace spectral::radiosity
