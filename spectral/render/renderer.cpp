#include "renderer.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <new>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <vector>
#include <stdexcept>
#include <variant>

#include "camera.h"
#include "pixel_filter.h"
#include "pixel_strata.h"
#include "tile_plan.h"
#include "embree_scene.h"
#include "../core/wavelength_counts.h"
#include "../models/fog.h"
#include "integrator_factory.h"
#include "../core/elapsed.h"
#include "../core/vector_length.h"
#include "sampler.h"
#include "spectral/scene/scene_loader.h"

namespace spectral {

namespace {

// Flush-to-zero and denormals-are-zero for the duration of a task, restored afterwards so that
// TBB worker threads go back to other work with their floating-point mode unchanged.
class FtzDazScope {
 public:
  FtzDazScope() : saved_(_mm_getcsr()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~FtzDazScope() { _mm_setcsr(saved_); }
  FtzDazScope(const FtzDazScope&) = delete;
  FtzDazScope& operator=(const FtzDazScope&) = delete;

 private:
  unsigned saved_;
};

// A progress bar on stderr, redrawn at most ten times a second by whichever thread finishes a
// tile; silent unless enabled (the caller checks for a terminal).
class ProgressBar {
 public:
  ProgressBar(bool enabled, int total) : enabled_(enabled), total_(total), start_(Clock::now()) {}
  void tick() {
    const int done = ++done_;
    if (!enabled_) return;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const auto now = Clock::now();
    if (done < total_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    draw(done, now);
  }
  void finish() {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    draw(done_.load(), Clock::now());
    std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  void draw(int done, Clock::time_point now) {
    constexpr int kWidth = 40;
    const double f = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
    const int filled = static_cast<int>(f * kWidth);
    std::string bar(static_cast<size_t>(filled), '=');
    bar.append(static_cast<size_t>(kWidth - filled), ' ');
    const double secs = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\rrendering [%s] %3d%%  %.1f s", bar.c_str(), static_cast<int>(f * 100.0), secs);
    std::fflush(stderr);
  }

  bool enabled_;
  int total_;
  std::atomic<int> done_{0};
  std::mutex mutex_;
  Clock::time_point start_, lastDraw_{};
};

}  // namespace

RenderOptions RenderOptions::fromScene(const RenderSettings& s) {
  RenderOptions o;
  o.wavelengths = s.wavelengths;
  o.spp = s.spp;
  o.seed = s.seed;
  o.sampling = s.sampling;
  o.filter = s.filter;
  o.pixelErrors = s.algorithm == GlobalAlgorithm::Path;
  return o;
}

// The integrator of each supported N; the one for the options' N is set.
#define SPECTRAL_DETAIL_CHOICE(a, n) , IntegratorChoice<n>
struct Renderer::Integrators {
  std::variant<std::monostate SPECTRAL_FOR_COUNTS(SPECTRAL_DETAIL_CHOICE, _)> choice;
};
#undef SPECTRAL_DETAIL_CHOICE

namespace {
std::string unsupportedCount(int n) {
  return fmt::format("render: wavelengths must be {}, got {}", supportedWavelengthCountsText(), n);
}
}  // namespace

Renderer::Renderer(const Scene& scene, const RenderOptions& options) : scene_(scene), opt_(options) {
  if (!isSupportedWavelengthCount(opt_.wavelengths)) throw std::invalid_argument(unsupportedCount(opt_.wavelengths));
  if (opt_.spp < 1) throw std::invalid_argument(fmt::format("render: spp must be at least 1, got {}", opt_.spp));
  if (opt_.threads < 0 || opt_.threads > kMaxThreads)
    throw std::invalid_argument(
        fmt::format("render: threads must be 0 (all) or 1 to {}, got {}", kMaxThreads, opt_.threads));
  if (opt_.tileSize < 1)
    throw std::invalid_argument(fmt::format("render: tile size must be at least 1, got {}", opt_.tileSize));
  if (opt_.spectralBins < 0)
    throw std::invalid_argument(fmt::format("render: spectral bins must be >= 0, got {}", opt_.spectralBins));
  camera_ = std::make_unique<PinholeCamera>(scene.camera);
  filter_ = std::make_unique<PixelFilter>(opt_.filter);
  geometry_ = std::make_unique<EmbreeScene>(scene);
  integrators_ = std::make_unique<Integrators>();
  // Constructing the integrator checks the scene now, before any pixel is rendered.
  const Spectrum* shape = nullptr;
  const Spectrum* fogColour = nullptr;
  withWavelengthCount(opt_.wavelengths, [&](auto n) {
    if (opt_.integrators) {
      IntegratorChoice<n> given;
      given.full = opt_.integrators->make(n);
      integrators_->choice.emplace<IntegratorChoice<n>>(std::move(given));
      return;
    }
    auto& c = integrators_->choice.emplace<IntegratorChoice<n>>(chooseIntegrator<n>(scene_, *geometry_, opt_.skip));
    if (c.reduced) shape = &c.reduced->shape();
    if (c.surface) shape = &c.surface->shape();
    if (c.surfaceFog) fogColour = &c.surfaceFog->color;
  });
  auto exactColour = [&](const Spectrum& s) {
    const Imath::V3d xyz = CmfLookup(opt_.observer).integral(s);
    return Imath::V3f(static_cast<float>(xyz.x), static_cast<float>(xyz.y), static_cast<float>(xyz.z));
  };
  if (shape) separableXyz_ = exactColour(*shape);
  if (fogColour) surfaceFogXyz_ = exactColour(*fogColour);
}

Renderer::~Renderer() = default;

FilmOptions Renderer::filmOptions() const {
  FilmOptions fo;
  fo.width = camera_->width();
  fo.height = camera_->height();
  fo.observer = opt_.observer;
  fo.spectralBins = opt_.spectralBins;
  fo.moments = opt_.pixelErrors;  // the per-pixel standard error (path_pixel_error.h)
  return fo;
}

Film Renderer::makeFilm() const { return Film(filmOptions()); }

namespace {

// Adds a sample at image position (fx, fy) to every pixel the filter reaches, in a film whose
// pixel (0, 0) is the image's (ox, oy) (a tile's window, tile_plan.h).
template <int N>
void splat(Film& film, int ox, int oy, const PixelFilter& f, float fx, float fy, const Film::Prepared<N>& prep) {
  const float r = f.radius();
  const int xa = std::max(ox, static_cast<int>(std::ceil(fx - 0.5f - r)));
  const int xb = std::min(ox + film.width() - 1, static_cast<int>(std::floor(fx - 0.5f + r)));
  const int ya = std::max(oy, static_cast<int>(std::ceil(fy - 0.5f - r)));
  const int yb = std::min(oy + film.height() - 1, static_cast<int>(std::floor(fy - 0.5f + r)));
  if (xa > xb || ya > yb) return;
  float gx[64];
  const int nx = std::min(xb - xa + 1, 64);
  for (int i = 0; i < nx; ++i) gx[i] = f.eval1D(static_cast<float>(xa + i) + 0.5f - fx);
  for (int y = ya; y <= yb; ++y) {
    const float gy = f.eval1D(static_cast<float>(y) + 0.5f - fy);
    if (gy == 0.0f) continue;
    for (int i = 0; i < nx; ++i)
      if (gx[i] != 0.0f) film.addPrepared(xa + i - ox, y - oy, prep, gx[i] * gy);
  }
}

}  // namespace

template <int N>
RayCounters Renderer::renderRegionN(const IntegratorChoice<N>& choice, Film& film, int ox, int oy, int x0, int y0,
                                    int x1, int y1) const {
  const Integrator<N>& integrator = choice.integrator();
  RayCounters counters;
  const PixelStrata strata(opt_.spp);
  const Sampler::SeedKey seedKey(opt_.seed);
  const bool single = filter_->singlePixel();
  const auto spp = static_cast<std::uint64_t>(opt_.spp);
  // A spectrally separable scene (the wavelength skip): every sample is L₁·S(λ), and the film
  // gets its exact colour L₁·∫S·cmf dλ; the spectral bins still take the sampled values.
  const ReducedIntegrator<N>* reduced = choice.reduced.get();
  const ReducedIntegrator<N>* surface = choice.surface.get();
  const bool bins = film.options().spectralBins > 0;
  const SampleWavelengths<N> sampleWavelengths(opt_.sampling, opt_.spp);
  const bool hero = sampleWavelengths.hero();
  // Camera rays in packets of kRayPacket consecutive samples (a pixel's, or a row's at low spp),
  // whose closest hits Embree finds together (EmbreeScene::intersectPacket) and hands to the integrator
  // (LiFrom: not traced twice); when the integrator would trace the camera ray again anyway,
  // one at a time (Li).
  const bool packets = surface || (reduced ? reduced->startsFromHit() : integrator.startsFromHit());
  struct Pending {
    int x = 0, y = 0, s = 0;                  // pixel and sample index
    std::array<float, 2> offset{0.5f, 0.5f};  // the sample's position in the pixel
    float u = 0.0f;                           // the wavelength draw
    SampledWavelengths<N> w;
    Sampler sampler{0, 0, 0, 0};  // at the integrator's first dimension
  };
  // Where a camera ray that meets nothing is black (Integrator::missIsBlack) and the full
  // integrator shades every sample, a sample's wavelengths are looked up once its ray is known
  // to hit: a miss adds exactly 0 whatever they would be. Its sampler and draw u are made with
  // the ray all the same: their chain of hashes then runs while Embree traces the packet
  // (drawn just before shading, it delayed the shading by its latency; perf, bench_render).
  const bool lazy = packets && !reduced && !surface && integrator.missIsBlack();
  Film::Prepared<N> black;  // what a black sample adds: 0, to no spectral bin
  if (bins) black.lambda.fill(kLambdaMin), black.value.fill(0.0f);
  // The sample's wavelengths from its draw u, built in place (the sample's slot is reused:
  // trivially destructible values).
  auto drawWavelengths = [&](Pending& p) { new (&p.w) SampledWavelengths<N>(sampleWavelengths.wavelengths(p.s, p.u)); };
  std::array<Pending, kRayPacket> batch;
  std::array<Ray, kRayPacket> rays;
  std::array<Hit, kRayPacket> hits;
  bool found[kRayPacket] = {};
  int count = 0;
  std::array<PacketSample<N>, kRayPacket> full;  // the samples of a packet the full integrator shades
  std::array<SampledSpectrum<N>, kRayPacket> radiance;  // and their radiance

  auto add = [&](const Pending& p, const Film::Prepared<N>& prep) {
    if (single)
      film.addPrepared(p.x - ox, p.y - oy, prep, 1.0f);
    else
      splat(film, ox, oy, *filter_, static_cast<float>(p.x) + p.offset[0], static_cast<float>(p.y) + p.offset[1], prep);
  };
  // Shades the batch's samples and adds them to the film: those of the per-surface or
  // separable reduction one by one, then the others as one packet (LiFromPacket).
  auto flush = [&] {
    if (packets) geometry_->intersectPacket(rays.data(), count, hits.data(), found);
    if (lazy)
      for (int k = 0; k < count; ++k)
        if (found[k]) drawWavelengths(batch[static_cast<size_t>(k)]);
    int which[kRayPacket], m = 0;
    for (int k = 0; k < count; ++k) {
      Pending& p = batch[static_cast<size_t>(k)];
      if (lazy && !found[k]) {
        add(p, black);
        continue;
      }
      const Ray& ray = rays[static_cast<size_t>(k)];
      const Hit* firstHit = packets && found[k] ? &hits[static_cast<size_t>(k)] : nullptr;
      // The per-surface reduction: the camera ray's first surface decides.
      const ReducedIntegrator<N>* one = reduced;
      // A flat material, or nothing at all (black, or the fog's colour alone).
      if (surface && (!firstHit || (firstHit->shape >= 0 && choice.flatShape[static_cast<size_t>(firstHit->shape)])))
        one = surface;
      if (!one) {
        full[static_cast<size_t>(m)] = {&ray, firstHit, &p.w, &p.sampler};
        which[m++] = k;
        continue;
      }
      const float L1 = packets ? one->L1From(ray, firstHit, p.w, p.sampler, counters) : one->L1(ray, p.w, p.sampler, counters);
      // The fog the per-surface reduction took out of its scene (SurfaceReduction::fog).
      const Fog* fog = one == surface && choice.surfaceFog ? &*choice.surfaceFog : nullptr;
      const float kf = fog ? fogWeight(*fog, firstHit ? firstHit->t * vectorLength(ray.dir) : std::numeric_limits<float>::infinity())
                           : 1.0f;
      Film::Prepared<N> prep;
      if (bins) {  // the bins take the samples
        const SampledSpectrum<N> L = one->shape().sample(p.w) * L1;
        prep = film.prepare(fog ? applyFog(L, fog->color.sample(p.w), kf) : L, p.w);
      }
      const Imath::V3f xyz = *separableXyz_ * L1;
      prep.xyz = fog ? applyFog(xyz, *surfaceFogXyz_, kf) : xyz;
      add(p, prep);
    }
    if (m > 0) {
      if (packets) integrator.LiFromPacket(full.data(), m, radiance.data(), counters);
      else
        for (int i = 0; i < m; ++i) radiance[static_cast<size_t>(i)] = integrator.Li(*full[i].ray, *full[i].w, *full[i].sampler, counters);
      for (int i = 0; i < m; ++i) add(batch[static_cast<size_t>(which[i])], film.prepare(radiance[static_cast<size_t>(i)], *full[i].w));
    }
    count = 0;
  };

  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      // Which stratum the first sample takes: a pure hash of the pixel, as everything else
      // (not needed at pixel centres; the modulo is a 64-bit division).
      const std::uint64_t rotation =
          opt_.pixelSampling == PixelSampling::Center
              ? 0
              : Sampler::mix(opt_.seed ^ 0xA5A5A5A5u ^ (static_cast<std::uint64_t>(x) << 32 | static_cast<std::uint32_t>(y))) % spp;
      // The shift ρ of the pixel's hero draws (heroDraw, pixel_strata.h): one per pixel, from a
      // sample index no sample has.
      float shift = 0.0f;
      if (hero && opt_.spp > 1) {
        Sampler pixel(seedKey, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), 0xFFFFFFFFu);
        pixel.setDimension(kSamplerDimWavelength);
        shift = pixel.get1D();
      }
      for (int s = 0; s < opt_.spp; ++s) {
        Pending& p = batch[static_cast<size_t>(count)];
        p.x = x;
        p.y = y;
        p.s = s;
        p.offset = {0.5f, 0.5f};
        p.sampler = Sampler(seedKey, static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), static_cast<std::uint32_t>(s));
        Sampler& sampler = p.sampler;
        sampler.setDimension(kSamplerDimPixel);
        if (opt_.pixelSampling != PixelSampling::Center) {
          const auto k = static_cast<int>((static_cast<std::uint64_t>(s) * strata.step + rotation) % spp);
          const auto j = opt_.pixelSampling == PixelSampling::Jitter ? sampler.get2D() : std::array<float, 2>{0.5f, 0.5f};
          p.offset[0] = (static_cast<float>(k % strata.nx) + j[0]) / static_cast<float>(strata.nx);
          p.offset[1] = (static_cast<float>(k / strata.nx) + j[1]) / static_cast<float>(strata.ny);
        }
        sampler.setDimension(kSamplerDimWavelength);
        // Hero sampling: all N·S wavelengths of the pixel stratified (heroDraw); Even draws nothing.
        p.u = sampleWavelengths.draw(s, hero ? sampler.get1D() : 0.5f, shift);
        sampler.setDimension(kSamplerDimIntegrator);
        if (!lazy) drawWavelengths(p);
        new (&rays[static_cast<size_t>(count)]) Ray(camera_->generateRay(static_cast<float>(x) + p.offset[0], static_cast<float>(y) + p.offset[1]));
        ++counters.camera;
        if (++count == kRayPacket) flush();
      }
    }
  flush();
  return counters;
}

RayCounters Renderer::renderRegion(Film& film, int x0, int y0, int x1, int y1) const {
  if (film.width() != camera_->width() || film.height() != camera_->height())
    throw std::invalid_argument("render: the film's size differs from the camera's resolution");
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, film.width());
  y1 = std::min(y1, film.height());
  FtzDazScope ftz;
  return std::visit(
      [&](const auto& c) -> RayCounters {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, std::monostate>) throw std::logic_error("render: no integrator");
        else return renderRegionN(c, film, 0, 0, x0, y0, x1, y1);
      },
      integrators_->choice);
}

TilePlan Renderer::tilePlan() const {
  const int reach = filter_->singlePixel() ? 0 : static_cast<int>(std::ceil(filter_->radius()));
  return TilePlan(camera_->width(), camera_->height(), opt_.tileSize, reach);
}

template <int N>
RayCounters Renderer::renderTileN(const IntegratorChoice<N>& integ, const TilePlan& plan, int t, Film& window) const {
  const PixelRect r = plan.tile(t), w = plan.window(t);
  return renderRegionN(integ, window, w.x0, w.y0, r.x0, r.y0, r.x1, r.y1);
}

void Renderer::renderTiles(const std::vector<int>& tiles, const std::function<void(int, const Film&)>& done) {
  const TilePlan plan = tilePlan();
  const FilmOptions fo = filmOptions();
  ProgressBar progress(opt_.progress && isatty(STDERR_FILENO), static_cast<int>(tiles.size()));
  std::mutex countMutex;
  RayCounters total;
  tbb::task_arena arena(opt_.threads > 0 ? opt_.threads : tbb::task_arena::automatic);
  stats_.threads = arena.max_concurrency();
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, tiles.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
      FtzDazScope ftz;  // each render thread, for as long as it renders
      RayCounters local;
      for (size_t i = range.begin(); i != range.end(); ++i) {
        const int t = tiles[i];
        const PixelRect w = plan.window(t);
        FilmOptions wo = fo;
        wo.width = w.width();
        wo.height = w.height();
        Film window(wo);
        local += std::visit(
            [&](const auto& c) -> RayCounters {
              if constexpr (std::is_same_v<std::decay_t<decltype(c)>, std::monostate>) throw std::logic_error("render: no integrator");
              else return renderTileN(c, plan, t, window);
            },
            integrators_->choice);
        done(t, window);
        progress.tick();
      }
      std::lock_guard<std::mutex> lock(countMutex);
      total += local;
    });
  });
  progress.finish();
  stats_.rays += total;
}

Film Renderer::render() {
  Film film = makeFilm();
  const auto start = std::chrono::steady_clock::now();
  const TilePlan plan = tilePlan();
  stats_.rays = RayCounters{};
  // Pass by pass (tile_plan.h): windows of one pass are disjoint, so they are added as they finish.
  for (const std::vector<int>& pass : plan.passes())
    renderTiles(pass, [&](int t, const Film& window) {
      const PixelRect w = plan.window(t);
      film.addWindow(window, w.x0, w.y0);
    });
  stats_.seconds = secondsSince(start);
  return film;
}

}  // namespace spectral
