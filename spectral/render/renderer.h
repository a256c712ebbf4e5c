// The ray-traced renderer: camera rays over TBB tiles into a Film, with the scene's integrator.
// N (wavelengths per ray) is chosen at run time among kSupportedWavelengthCounts
// (wavelength_counts.h) and dispatched to a template.
// Deterministic: pixel (x, y), sample s draws only from Sampler(seed, x, y, s), and each pixel
// is written by one task, so the same options give the same image whatever the thread count.
#pragma once
#include <optional>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "../color/colorimetry.h"
#include "../core/wavelengths.h"
#include "../io/film.h"
#include "../scene/scene.h"
#include "integrator.h"
#include "skip_options.h"
#include "tile_plan.h"

namespace spectral {

class EmbreeScene;
class PinholeCamera;
class PixelFilter;
template <int N>
struct IntegratorChoice;

enum class PixelSampling {
  Jitter,  // uniform over the pixel's square (box filter)
  Center,  // always the pixel centre (reference renders, tests)
  Grid,    // the centres of the pixel's strata: deterministic, POV-Ray's supersampling grid (compare)
};

struct RenderOptions {
  int wavelengths = 8;  // N: one of kSupportedWavelengthCounts
  int spp = 16;         // samples per pixel, ≥ 1
  std::uint64_t seed = 1;
  int threads = 0;      // 0: all hardware threads
  // Hero wavelengths: one draw per sample, all N·spp wavelengths of a pixel stratified
  // together (heroDraw, pixel_strata.h); Even: the deterministic midpoint grid, u = (s + ½)/spp.
  WavelengthSampling sampling = WavelengthSampling::Visible;
  PixelSampling pixelSampling = PixelSampling::Jitter;
  int tileSize = 16;    // pixels per tile side
  bool progress = true; // a progress bar on stderr, shown only when stderr is a terminal
  int spectralBins = 0; // film radiance bins (for the spectral EXR), 0: none
  Observer observer = Observer::CIE1931_2deg;
  SkipOptions skip;     // work skipped where the scene does not need it (scene_analysis.h)
  // Reconstruction filter (pixel_filter.h), from the scene's render.filter; box ½ by default.
  // Jittered samples are stratified over the pixel: spp = n_x·n_y strata, n_x the largest
  // divisor of spp not above √spp (16 → 4 × 4, 8 → 2 × 4, a prime p → 1 × p), one jittered
  // sample per stratum.
  PixelFilterSpec filter;
  // Per-pixel standard error of the estimate (path_pixel_error.h): the film keeps second moments; on by
  // default for "algorithm": "path".
  bool pixelErrors = false;
  // An integrator supplied from outside (integrator.h, IntegratorSource): used instead of the
  // one the scene's algorithm chooses. Unset: the scene's own.
  std::shared_ptr<const IntegratorSource> integrators;

  // The scene file's "render" block (wavelengths, spp, seed, sampling, filter); the rest default.
  static RenderOptions fromScene(const RenderSettings& s);
};

struct RenderStats {
  RayCounters rays;
  double seconds = 0.0;  // wall time of the last render()
  int threads = 0;       // threads the render ran on
};

class Renderer {
 public:
  // Validates the options and the scene (camera, geometry, materials) and builds the Embree
  // scene; throws std::invalid_argument with a full message. The scene must outlive the renderer.
  Renderer(const Scene& scene, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the whole image into a new film of the camera's resolution (TBB over tiles).
  //
  // Tiles (tile_plan.h): each tile is rendered into a window film of its own and the windows are
  // added to the film pass by pass, so the film is the same bit for bit however the tiles are
  // shared out — among threads here, among processes in spectral/mpi/distributed_render.h.
  Film render();
  // The tiles of this image and the order their windows are added in.
  TilePlan tilePlan() const;
  // Renders the given tiles (TBB) and hands each tile's window to `done` as it finishes, from the
  // rendering thread (so `done` must be thread-safe). Adds the rays traced to stats().
  void renderTiles(const std::vector<int>& tiles, const std::function<void(int tile, const Film& window)>& done);
  // Renders the pixels [x0, x1) × [y0, y1) into film on the calling thread alone and returns
  // the rays traced (the same per-pixel code as render(); benchmarks time it).
  RayCounters renderRegion(Film& film, int x0, int y0, int x1, int y1) const;
  // A film of the camera's resolution with the options' observer and bins.
  Film makeFilm() const;
  // Its options (size, observer, bins, moments), without allocating a film.
  FilmOptions filmOptions() const;

  const RenderOptions& options() const { return opt_; }
  const RenderStats& stats() const { return stats_; }
  const EmbreeScene& geometry() const { return *geometry_; }
  const PinholeCamera& camera() const { return *camera_; }

 private:
  template <int N>
  RayCounters renderTileN(const IntegratorChoice<N>& integrator, const TilePlan& plan, int tile, Film& window) const;
  // Renders pixels [x0, x1) × [y0, y1) into `film`, whose pixel (0, 0) is the image's (ox, oy).
  template <int N>
  RayCounters renderRegionN(const IntegratorChoice<N>& integrator, Film& film, int ox, int oy, int x0, int y0, int x1,
                            int y1) const;

  const Scene& scene_;
  RenderOptions opt_;
  std::unique_ptr<EmbreeScene> geometry_;
  std::unique_ptr<PinholeCamera> camera_;
  std::unique_ptr<PixelFilter> filter_;
  // The integrator for options().wavelengths (integrator_factory.h), built once.
  struct Integrators;
  std::unique_ptr<Integrators> integrators_;
  // A spectrally separable scene (IntegratorChoice::reduced, or ::surface on its flat surfaces): ∫S·cmf dλ of its emission shape S,
  // the exact colour of a sample per unit of its radiance L₁; computed once.
  std::optional<Imath::V3f> separableXyz_;
  std::optional<Imath::V3f> surfaceFogXyz_;  // ∫I_N·cmf dλ of IntegratorChoice::surfaceFog's colour
  RenderStats stats_;
};

// The sampler dimensions the renderer uses before handing a sampler to the integrator.
inline constexpr std::uint32_t kSamplerDimPixel = 0;        // 2 dimensions: offset in the pixel
inline constexpr std::uint32_t kSamplerDimWavelength = 2;   // 1 dimension: the hero wavelength
inline constexpr std::uint32_t kSamplerDimIntegrator = 8;   // the integrator's first dimension

}  // namespace spectral
