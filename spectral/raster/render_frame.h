// The one front every caller renders a scene through (the CLI's `spectral render`, the compare
// tool, tests, benchmarks): the algorithm the scene's render block names decides the path —
// the ray tracer (spectral/render/renderer.h) for local, whitted and hall, the scan-line
// rasteriser (raster_renderer.h) for flat, gouraud and phong.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "raster_renderer.h"
#include "spectral/io/film.h"
#include "spectral/render/path_pixel_error.h"
#include "spectral/render/renderer.h"
#include "spectral/render/scene_analysis.h"
#include "spectral/scene/scene.h"

namespace spectral {

struct FrameStats {
  double seconds = 0.0;  // wall time of the render (not of the set-up: BVH, tessellation)
  int threads = 0;
  RayCounters rays;                      // rays traced (raster: shading points, no rays)
  std::optional<RasterCounters> raster;  // the raster path's counters, when it rendered
  std::uint64_t bytesGathered = 0;       // under mpirun: the tile sums rank 0 received (spectral/mpi)
};

struct RenderedFrame {
  Film film;
  FrameStats stats;
  // The per-pixel standard errors when the options asked for them (ray tracer only;
  // spectral/render/path_pixel_error.h), else null.
  std::shared_ptr<const PixelErrorFilm> errors;
};

// Throws std::invalid_argument for a scene or options the chosen path cannot render.
RenderedFrame renderFrame(const Scene& scene, const RenderOptions& options);

// A finished render's frame: its film with the renderer's stats (and, for the ray tracer, the
// standard errors when the film has moments). renderFrame's two paths and the radiosity display.
RenderedFrame finishedFrame(const Renderer& r, Film film);
RenderedFrame finishedFrame(const RasterRenderer& r, Film film);

// "ray tracer (local)" or "scan-line rasteriser (gouraud, perspective interpolation)", for
// reports and summaries.
std::string renderPathName(const Scene& scene);

// The lines `spectral info` adds for a raster scene: the algorithm, the tessellation (triangles
// per shape) and that the raster path has no shadows. Empty for the ray-traced algorithms.
std::vector<std::string> describeRasterPath(const Scene& scene);

// For a raster scene, replaces the ray tracer's lines of `spectral info`'s analysis (shadow
// rays, secondary rays, the wavelength reduction) by the raster path's (describeRasterPath and
// what it does not draw); leaves the analysis of other scenes as it is.
void adaptAnalysisToRenderPath(const Scene& scene, SceneAnalysis& analysis);

}  // namespace spectral
