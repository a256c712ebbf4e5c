#include "raster_renderer.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

#include "clip_polygon.h"
#include "fast_phong_shader.h"
#include "pass_sampling.h"
#include "raster_shading.h"
#include "scanline.h"
#include "spectral/core/elapsed.h"
#include "spectral/core/wavelength_counts.h"
#include "spectral/models/transparency.h"
#include "spectral/render/camera.h"
#include "spectral/scene/scene_loader.h"
#include "view_transform.h"

namespace spectral {

namespace {

enum class Mode { Flat, Gouraud, Phong, FastPhong };

// The values interpolated per mode (the last one is 1/w in every mode, the depth):
//   flat     P (3), 1/w                    — P for the fog's eye distance
//   Gouraud  L(λ_1 … λ_N), P (3), 1/w
//   Phong    N_s (3), P (3), uv (2), 1/w
//   fast Phong  L(λ_1 … λ_N), P (3), N_s (3), uv (2), 1/w — L interpolated on the H-test's Gouraud
//            faces, written from the forward differences on the fast faces (fast_phong_shader.h),
//            N_s and uv for the faces shaded exactly
template <Mode M, int N>
inline constexpr int kValues = M == Mode::Flat ? 4 : M == Mode::Gouraud ? N + 4 : M == Mode::Phong ? 9 : N + 9;

// A projected vertex of a clipped triangle.
struct ScreenPoint {
  std::int64_t X = 0, Y = 0;
  double x = 0, y = 0;
  float invW = 0;
  Imath::V3f bary;  // in the tessellation's triangle
};

struct ScreenTriangle {
  int tri = 0;  // the tessellation's triangle
  ScreenPoint p[3];
};

}  // namespace

struct RasterRenderer::Frame {
  std::unique_ptr<PinholeCamera> camera;
  std::unique_ptr<ViewTransform> view;
  std::vector<ScreenTriangle> screen;
  std::vector<float> side;                // +1 where the eye sees the triangle's front, −1 its back
  std::vector<std::vector<int>> bands;    // screen triangles overlapping each band of rows
  int bandRows = 16;
  RasterCounters setup;
};

RasterRenderer::RasterRenderer(const Scene& scene, const RenderOptions& options) : RasterRenderer(scene, options, nullptr) {}

RasterRenderer::RasterRenderer(const Scene& scene, const RenderOptions& options, std::shared_ptr<const VertexRadiance> given)
    : scene_(scene), opt_(options), given_(std::move(given)) {
  if (!given_ && !isRasterAlgorithm(scene.render.algorithm))
    throw std::invalid_argument(fmt::format("raster: render.algorithm \"{}\" is not one of the raster path's (flat, gouraud, phong, fast-phong)",
                                            globalAlgorithmName(scene.render.algorithm)));
  if (!isSupportedWavelengthCount(opt_.wavelengths))
    throw std::invalid_argument(
        fmt::format("render: wavelengths must be {}, got {}", supportedWavelengthCountsText(), opt_.wavelengths));
  if (opt_.spp < 1) throw std::invalid_argument(fmt::format("render: spp must be at least 1, got {}", opt_.spp));
  if (opt_.threads < 0 || opt_.threads > kMaxThreads)
    throw std::invalid_argument(fmt::format("render: threads must be 0 (all) or 1 to {}, got {}", kMaxThreads, opt_.threads));
  if (opt_.tileSize < 1) throw std::invalid_argument(fmt::format("render: tile size must be at least 1, got {}", opt_.tileSize));
  if (opt_.spectralBins < 0)
    throw std::invalid_argument(fmt::format("render: spectral bins must be >= 0, got {}", opt_.spectralBins));
  if (!(opt_.filter.type == PixelFilterType::Box && opt_.filter.radius <= 0.5f))
    throw std::invalid_argument(fmt::format(
        "{}: /render/filter: the raster path (render.algorithm \"{}\") reconstructs with the box filter of radius 0.5 only",
        scene.path.empty() ? "scene" : scene.path, globalAlgorithmName(scene.render.algorithm)));

  frame_ = std::make_unique<Frame>();
  Frame& f = *frame_;
  f.camera = std::make_unique<PinholeCamera>(scene.camera);
  f.view = std::make_unique<ViewTransform>(*f.camera);
  mesh_ = given_ ? given_->mesh : tessellate(scene, scene.render.raster.tessellation);
  const ViewTransform& view = *f.view;
  const float zNear = kNearFraction * (scene.camera.lookAt - scene.camera.position).length();

  f.bandRows = opt_.tileSize;
  const int bandCount = (view.height() + f.bandRows - 1) / f.bandRows;
  f.bands.resize(static_cast<size_t>(bandCount));
  f.side.resize(mesh_.triangles.size());
  f.setup.triangles = mesh_.triangles.size();
  for (size_t t = 0; t < mesh_.triangles.size(); ++t) {
    const auto& tri = mesh_.triangles[t];
    const Imath::V3f& p0 = mesh_.positions[static_cast<size_t>(tri[0])];
    f.side[t] = mesh_.faceNormals[t].dot(view.eye() - p0) >= 0.0f ? 1.0f : -1.0f;
    const Imath::V3f c0 = view.toCamera(p0), c1 = view.toCamera(mesh_.positions[static_cast<size_t>(tri[1])]),
                     c2 = view.toCamera(mesh_.positions[static_cast<size_t>(tri[2])]);
    const ClippedPolygon poly = clipTriangle(c0, c1, c2, zNear, view.tanHalfX(), view.tanHalfY());
    if (poly.count < 3) {
      ++f.setup.culled;
      continue;
    }
    if (poly.count != 3 || poly.v[0].bary != Imath::V3f(1, 0, 0) || poly.v[1].bary != Imath::V3f(0, 1, 0) ||
        poly.v[2].bary != Imath::V3f(0, 0, 1))
      ++f.setup.clipped;
    ScreenPoint pts[8];
    for (int i = 0; i < poly.count; ++i) {
      const ClipVertex& cv = poly.v[static_cast<size_t>(i)];
      ScreenPoint& sp = pts[i];
      double px, py;
      view.project(cv.cam, px, py);
      sp.X = toFixed(px);
      sp.Y = toFixed(py);
      sp.x = static_cast<double>(sp.X) / static_cast<double>(kSubpixelScale);
      sp.y = static_cast<double>(sp.Y) / static_cast<double>(kSubpixelScale);
      sp.invW = 1.0f / cv.cam.z;
      sp.bary = cv.bary;
    }
    for (int i = 1; i + 1 < poly.count; ++i) {  // the convex polygon as a fan
      ScreenTriangle st;
      st.tri = static_cast<int>(t);
      st.p[0] = pts[0];
      st.p[1] = pts[i];
      st.p[2] = pts[i + 1];
      const std::int64_t yMin = std::min({st.p[0].Y, st.p[1].Y, st.p[2].Y}), yMax = std::max({st.p[0].Y, st.p[1].Y, st.p[2].Y});
      const auto rowMin = static_cast<int>(std::clamp<std::int64_t>(floorDiv(yMin, kSubpixelScale), 0, view.height() - 1));
      const auto rowMax = static_cast<int>(std::clamp<std::int64_t>(floorDiv(yMax, kSubpixelScale), -1, view.height() - 1));
      if (rowMax < 0 || floorDiv(yMin, kSubpixelScale) >= view.height()) continue;
      const int index = static_cast<int>(f.screen.size());
      f.screen.push_back(st);
      for (int b = rowMin / f.bandRows; b <= rowMax / f.bandRows; ++b) f.bands[static_cast<size_t>(b)].push_back(index);
    }
  }
  f.setup.screenTriangles = f.screen.size();
}

RasterRenderer::~RasterRenderer() = default;

Film RasterRenderer::makeFilm() const {
  FilmOptions fo;
  fo.width = scene_.camera.width;
  fo.height = scene_.camera.height;
  fo.observer = opt_.observer;
  fo.spectralBins = opt_.spectralBins;
  return Film(fo);
}

namespace {

// One pass of one mode at N wavelengths over the whole image.
template <Mode M, int N>
class PassRenderer {
 public:
  static constexpr int K = kValues<M, N>;
  static constexpr int V = K - 1;  // the values without 1/w

  PassRenderer(const Scene& scene, const RasterMesh& mesh, const std::vector<ScreenTriangle>& screen,
               const std::vector<float>& side, const RasterShader<N>& shader, const RenderOptions& opt, bool perspective,
               const VertexRadiance* given)
      : scene_(scene), mesh_(mesh), screen_(screen), side_(side), shader_(shader), opt_(opt), perspective_(perspective), given_(given) {
    transparent_.resize(mesh_.triangles.size());
    if (given_) return;  // the radiosity display: opaque Lambertian elements
    for (size_t t = 0; t < mesh_.triangles.size(); ++t) {
      transparent_[t] = seenThrough(material(t)) ? 1 : 0;
      hasTransparency_ = hasTransparency_ || transparent_[t];
    }
  }

  // The values at the tessellation's triangle corners for pass s (and flat's face colours).
  void prepare(int s, const SampledWavelengths<N>& w, RayCounters& counters) {
    s_ = s;
    w_ = w;
    // Every value that is read is written first (all of them here; fast Phong's on first use).
    const size_t cornerValues = mesh_.triangles.size() * 3 * V;
    if (cornerSize_ != cornerValues) corner_.reset(new float[cornerValues]), cornerSize_ = cornerValues;
    if constexpr (M == Mode::Flat) face_.assign(mesh_.triangles.size(), SampledSpectrum<N>(0.0f));
    if constexpr (M == Mode::FastPhong) {
      prepareFastPhong();
      return;
    }
    std::mutex m;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh_.triangles.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
      RayCounters local;
      for (size_t t = r.begin(); t != r.end(); ++t) prepareTriangle(t, local);
      std::lock_guard<std::mutex> lock(m);
      counters += local;
    });
  }

  // Fast Phong: the pass's shared spectra; every face is set up lazily (ensureFace), by the first
  // band that finds it owning a visible sample after the depth pre-pass, and so are a Gouraud
  // face's vertex values (ensureVertexShading): a face that is hidden, back-facing behind the
  // front, or outside every band costs no set-up.
  void prepareFastPhong() {
    if (fast_.size() != screen_.size()) fast_.resize(screen_.size());
    faceState_ = std::make_unique<std::atomic<unsigned char>[]>(screen_.size());
    vertexState_ = std::make_unique<std::atomic<unsigned char>[]>(mesh_.triangles.size());
    cornerState_ = std::make_unique<std::atomic<unsigned char>[]>(mesh_.triangles.size());
    if (!fastLights_) fastLights_ = std::make_unique<LightSet>(LightSet::make(scene_));
    fastPass_ = FastPhongPass<N>::make(scene_, *fastLights_, w_);
  }

  // Runs `work` once for the flag (0 → 1 busy → 2 done); a thread that finds it busy waits.
  template <class Work>
  static void once(std::atomic<unsigned char>& state, Work&& work) {
    if (state.load(std::memory_order_acquire) == 2) return;
    unsigned char expected = 0;
    if (state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
      work();
      state.store(2, std::memory_order_release);
      return;
    }
    while (state.load(std::memory_order_acquire) != 2) std::this_thread::yield();
  }

  // Screen triangle i's face (its choice, its frozen lights) and its mesh triangle's corner
  // values, set up on first use.
  const FastPhongFace<N>& ensureFace(size_t i, RayCounters& counters) {
    once(faceState_[i], [&] {
      const ScreenTriangle& st = screen_[i];
      const auto ts = static_cast<size_t>(st.tri);
      once(cornerState_[ts], [&] { prepareTriangle(ts, counters); });
      const auto& tri = mesh_.triangles[ts];
      const float sd = side_[ts];
      FastPhongTriangle t;
      t.Ng = sd * mesh_.faceNormals[ts];
      for (int k = 0; k < 3; ++k) {
        const Imath::V3f& b = st.p[k].bary;
        t.screen[static_cast<size_t>(k)] = Imath::V2d(st.p[k].x, st.p[k].y);
        Imath::V3f nrm(0.0f), P(0.0f);
        for (int c = 0; c < 3; ++c) {
          const auto v = static_cast<size_t>(tri[static_cast<size_t>(c)]);
          nrm += b[c] * sd * mesh_.normals[v];
          P += b[c] * mesh_.positions[v];
        }
        t.normals[static_cast<size_t>(k)] = nrm;
        t.P[static_cast<size_t>(k)] = P;
      }
      if (!fast_[i]) fast_[i] = std::make_unique<FastPhongFace<N>>();  // kept for the next passes
      fast_[i]->prepare(scene_, *fastLights_, fastPass_, scene_.shapes[static_cast<size_t>(mesh_.triangleShape[ts])].material, t,
                       shader_.eye(), fastOptions_, opt_.seed, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(s_));
      if (fast_[i]->shading() == FaceShading::Gouraud) ensureVertexShading(ts, counters);
    });
    return *fast_[i];
  }

  // Gouraud's values L(λ) at mesh triangle t's corners, on first use (fast Phong's Gouraud faces).
  void ensureVertexShading(size_t t, RayCounters& counters) {
    once(vertexState_[t], [&] {
      const auto& tri = mesh_.triangles[t];
      const float sd = side_[t];
      for (int i = 0; i < 3; ++i) {
        const auto v = static_cast<size_t>(tri[static_cast<size_t>(i)]);
        Sampler sampler(opt_.seed, static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(s_));
        sampler.setDimension(kSamplerDimIntegrator);
        const SampledSpectrum<N> L =
            shader_.shade(material(t), mesh_.positions[v], sd * mesh_.normals[v], mesh_.uvs[v], w_, sampler, counters, sd > 0.0f);
        float* o = &corner_[(t * 3 + static_cast<size_t>(i)) * V];
        for (int k = 0; k < N; ++k) o[k] = L[k];
      }
    });
  }

  // The fast-Phong counts of the last pass: the faces set up, per choice (call after its bands).
  RasterCounters fastCounts() const {
    RasterCounters c;
    if constexpr (M == Mode::FastPhong) {
      for (size_t i = 0; i < fast_.size(); ++i) {
        if (faceState_[i].load(std::memory_order_acquire) != 2) continue;
        const FastPhongFace<N>& f = *fast_[i];
        switch (f.shading()) {
          case FaceShading::Gouraud: ++c.fastPhongGouraud; break;
          case FaceShading::FastPhong: ++c.fastPhongFast; break;
          case FaceShading::ExactPhong: ++c.fastPhongExact; break;
        }
        if (f.shading() != FaceShading::ExactPhong) c.fastPhongMaxBound = std::max(c.fastPhongMaxBound, f.decision().radianceBound);
      }
    }
    return c;
  }

  // Rasterises and resolves the rows [y0, y1) into the film.
  void band(const std::vector<int>& tris, int y0, int y1, std::int64_t ox, std::int64_t oy, Film& film, RasterCounters& rc,
            RayCounters& counters) {
    const int width = film.width();
    const size_t n = static_cast<size_t>(width) * static_cast<size_t>(y1 - y0);
    // The band's buffers, kept per thread from band to band (allocating and freeing them per band
    // cost page faults on every band: they are larger than malloc's mmap threshold).
    thread_local BandBuffers buffers;
    BandBuffers& B = buffers;
    B.depth.assign(n, 0.0f);
    B.values.resize(n * V);  // read only where written
    B.owner.assign(n, -1);
    B.ownerScreen.assign(M == Mode::FastPhong ? n : 0, -1);
    B.needed.assign(M == Mode::FastPhong ? tris.size() : 0, 0);  // per position in tris
    std::vector<float>& depth = B.depth;
    std::vector<float>& values = B.values;
    std::vector<int>& owner = B.owner;
    std::vector<int>& ownerScreen = B.ownerScreen;
    std::vector<unsigned char>& needed = B.needed;
    typename FastPhongFace<N>::Steps& steps = B.steps;
    if constexpr (M == Mode::FastPhong) {
      // The face that will own each sample: the first at the nearest depth (the rule of the pass
      // below), so that only the faces that own a sample are set up and scanned.
      B.nearest.assign(n, -1);
      std::vector<int>& nearest = B.nearest;
      // Depth pre-pass: fast Phong shades along the scan line (not deferred), so the nearest 1/w
      // of every sample is found first and only the sample that stays visible is shaded. 1/w is
      // interpolated by the same operations as in the pass below (scanline.h), so it compares equal.
      for (size_t pos = 0; pos < tris.size(); ++pos) {
        const ScreenTriangle& st = screen_[static_cast<size_t>(tris[pos])];
        if (transparent_[static_cast<size_t>(st.tri)]) continue;
        ScreenVertex<1> dv[3];
        for (int i = 0; i < 3; ++i) {
          dv[i].X = st.p[i].X, dv[i].Y = st.p[i].Y, dv[i].x = st.p[i].x, dv[i].y = st.p[i].y;
          dv[i].v[0] = st.p[i].invW;
        }
        scanTriangle<1>(dv[0], dv[1], dv[2], ox, oy, width, y0, y1, [&](int px, int py, const std::array<float, 1>& I) {
          const size_t at = static_cast<size_t>(py - y0) * static_cast<size_t>(width) + static_cast<size_t>(px);
          if (I[0] > depth[at]) depth[at] = I[0], nearest[at] = static_cast<int>(pos);
        });
      }
      for (int pos : nearest)
        if (pos >= 0) needed[static_cast<size_t>(pos)] = 1;
    }
    // The A-buffer: per sample a list of the transparent fragments in front of the opaque depth.
    B.head.assign(hasTransparency_ ? n : 0, -1);
    B.frags.clear();
    B.fragValues.clear();
    std::vector<int>& head = B.head;
    std::vector<Fragment>& frags = B.frags;
    std::vector<float>& fragValues = B.fragValues;
    // Pass 0: the opaque triangles into the z-buffer; pass 1: the transparent ones into the lists.
    // One triangle, interpolating C of the V values from `offset` on (fast Phong: only those its
    // face's shading reads) and 1/w.
    const auto scanFace = [&](auto count, int offset, int index, bool transparentPass, const FastPhongFace<N>* fast) {
      constexpr int C = decltype(count)::value;
      const ScreenTriangle& st = screen_[static_cast<size_t>(index)];
      ScreenVertex<C + 1> sv[3];
      const float* c = &corner_[static_cast<size_t>(st.tri) * 3 * V + static_cast<size_t>(offset)];
      for (int i = 0; i < 3; ++i) {
        const ScreenPoint& p = st.p[i];
        sv[i].X = p.X;
        sv[i].Y = p.Y;
        sv[i].x = p.x;
        sv[i].y = p.y;
        const float scale = perspective_ ? p.invW : 1.0f;
        for (int k = 0; k < C; ++k) sv[i].v[k] = scale * (p.bary.x * c[k] + p.bary.y * c[V + k] + p.bary.z * c[2 * V + k]);
        sv[i].v[C] = p.invW;
      }
      std::uint64_t covered = 0;
      int lastPx = -2, lastPy = -2;
      scanTriangle<C + 1>(sv[0], sv[1], sv[2], ox, oy, width, y0, y1, [&](int px, int py, const std::array<float, C + 1>& I) {
        ++covered;
        if (fast) {  // the forward differences step over every covered sample of the scan line
          if (py != lastPy || px != lastPx + 1)
            fast->restart(px + static_cast<double>(ox) / kSubpixelScale, py + static_cast<double>(oy) / kSubpixelScale, steps);
          else
            FastPhongFace<N>::step(steps);
          lastPx = px, lastPy = py;
        }
        const size_t at = static_cast<size_t>(py - y0) * static_cast<size_t>(width) + static_cast<size_t>(px);
        const float invW = I[C];
        float* out = nullptr;
        if (transparentPass) {
          // Kept only in front of the opaque surface (a fragment at its depth or behind is hidden).
          if (!(invW > 0.0f && invW > depth[at])) return;
          frags.push_back(Fragment{invW, st.tri, index, head[at]});
          head[at] = static_cast<int>(frags.size()) - 1;
          fragValues.resize(frags.size() * V);
          out = &fragValues[(frags.size() - 1) * V];
        } else {
          if constexpr (M == Mode::FastPhong) {
            if (owner[at] >= 0 || !(invW > 0.0f && invW >= depth[at])) return;  // the first at the nearest depth
          } else {
            if (!(invW > depth[at])) return;
          }
          depth[at] = invW;
          owner[at] = st.tri;
          out = &values[at * V];
          if constexpr (M == Mode::FastPhong) ownerScreen[at] = index;
        }
        const float unscale = perspective_ ? 1.0f / invW : 1.0f;
        for (int k = 0; k < C; ++k) out[offset + k] = I[k] * unscale;
        if (fast) {
          ++counters.shadingPoints;
          counters.shadedWavelengths += N;
          const SampledSpectrum<N> L = fast->value(steps);
          for (int k = 0; k < N; ++k) out[k] = L[k];
        }
      });
      rc.fragments += covered;
    };
    // Pass 0: the opaque triangles into the z-buffer; pass 1: the transparent ones into the lists.
    for (int transparentPass = 0; transparentPass < (hasTransparency_ ? 2 : 1); ++transparentPass) {
      for (size_t pos = 0; pos < tris.size(); ++pos) {
        const int index = tris[pos];
        if (transparent_[static_cast<size_t>(screen_[static_cast<size_t>(index)].tri)] != transparentPass) continue;
        if constexpr (M == Mode::FastPhong) {
          // The value layout: L(λ) [0, N), P [N, N + 3), N_s [N + 3, N + 6), uv [N + 6, N + 8).
          if (!transparentPass && !needed[pos]) continue;  // owns no sample: hidden
          const FastPhongFace<N>& face = ensureFace(static_cast<size_t>(index), counters);
          switch (face.shading()) {
            case FaceShading::Gouraud: scanFace(std::integral_constant<int, N + 3>{}, 0, index, transparentPass, nullptr); break;
            case FaceShading::FastPhong: scanFace(std::integral_constant<int, 3>{}, N, index, transparentPass, &face); break;
            case FaceShading::ExactPhong: scanFace(std::integral_constant<int, 8>{}, N, index, transparentPass, nullptr); break;
          }
        } else {
          scanFace(std::integral_constant<int, V>{}, 0, index, transparentPass, nullptr);
        }
      }
    }
    for (int py = y0; py < y1; ++py)
      for (int px = 0; px < width; ++px) {
        const size_t at = static_cast<size_t>(py - y0) * static_cast<size_t>(width) + static_cast<size_t>(px);
        SampledSpectrum<N> L(0.0f);
        const int t = owner[at];
        const int opaqueScreen = M == Mode::FastPhong ? ownerScreen[at] : -1;
        if (hasTransparency_ && head[at] >= 0) {
          rc.transparentFragments += composite(frags, fragValues, head[at], t, opaqueScreen, &values[at * V], px, py, L, counters);
          ++rc.samples;
        } else if (t < 0) {
          L = shader_.fog(L, std::numeric_limits<float>::infinity(), w_, counters);
        } else {
          ++rc.samples;
          Imath::V3f P(0.0f);
          L = resolve(t, opaqueScreen, &values[at * V], px, py, counters, P);
          L = shader_.fog(L, (P - shader_.eye()).length(), w_, counters);
        }
        film.addSample(px, py, L, w_);
      }
  }

 private:
  struct Fragment {
    float invW;
    int tri, screen;
    int next;  // the sample's previous fragment (-1: none)
  };
  struct BandBuffers {
    std::vector<float> depth, values, fragValues;
    std::vector<int> owner, ownerScreen, nearest, head;
    std::vector<unsigned char> needed;
    std::vector<Fragment> frags;
    typename FastPhongFace<N>::Steps steps;
  };

  // A surface the eye sees through: transmitting with a transparency mode (a transmitting
  // material without one is drawn opaque, with its transmission highlight, as by the ray tracer).
  static bool seenThrough(const Material& m) { return m.optics.transmits() && m.optics.transparency != TransparencyMode::None; }

  // One sample with transparent fragments (the list from `first`) in front of the opaque surface
  // `opaque` (−1: the background): the fragments sorted front to back by 1/w (a tie: the earlier
  // triangle first), the layers the ray tracer's tree reaches (below) resolved and composited back
  // to front with the formulas of spectral/models/transparency.h, fog by the front layer's
  // distance. Returns the number of fragments.
  //   The ray tracer's local algorithm continues a ray behind layer i (transparent) to layer i + 1
  //   only if i + 1 ≤ render.max_depth and the branch weight β·c stays above render.threshold
  //   (c = k̄_t interpolated, k_t(λ) filtered, 1 for a screen door that shows what is behind; a
  //   door that shows its own surface ends the ray): the same here, so that both paths drop the
  //   same layers.
  std::uint64_t composite(const std::vector<Fragment>& frags, const std::vector<float>& fragValues, int first, int opaque,
                          int opaqueScreen, const float* opaqueValues, int px, int py, SampledSpectrum<N>& out,
                          RayCounters& counters) const {
    thread_local std::vector<int> list;
    list.clear();
    for (int i = first; i >= 0; i = frags[static_cast<size_t>(i)].next) list.push_back(i);
    std::sort(list.begin(), list.end(), [&](int a, int b) {
      const float za = frags[static_cast<size_t>(a)].invW, zb = frags[static_cast<size_t>(b)].invW;
      return za != zb ? za > zb : a < b;  // nearer first; a tie: the triangle drawn first
    });
    const int k = static_cast<int>(list.size());
    const int layers = k + (opaque >= 0 ? 1 : 0);
    const auto optics = [&](int i) -> const MaterialOptics& { return material(static_cast<size_t>(frags[static_cast<size_t>(list[static_cast<size_t>(i)])].tri)).optics; };
    int reached = 1;  // layers 0 … reached − 1 are on the ray tree (reached = layers + 1: the background too)
    SampledSpectrum<N> beta(1.0f);
    for (int i = 0; i < k && reached == i + 1; ++i) {
      const MaterialOptics& o = optics(i);
      SampledSpectrum<N> c(1.0f);
      if (o.transparency == TransparencyMode::ScreenDoor) {
        if (!screenDoorShowsBehind(o.ktMean, static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py))) break;
      } else {
        c = o.transparency == TransparencyMode::Filtered ? o.kt.sample(w_) : SampledSpectrum<N>(o.ktMean);
      }
      if (i + 1 > maxDepth_) break;
      const SampledSpectrum<N> b = beta * c;
      if (!(b.average() > threshold_)) break;
      beta = b;
      reached = i + 2;
    }
    SampledSpectrum<N> I(0.0f);  // what lies behind the layer being composited
    Imath::V3f P(0.0f);
    for (int i = std::min(reached, layers) - 1; i >= 0; --i) {
      if (i == k) {
        I = resolve(opaque, opaqueScreen, opaqueValues, px, py, counters, P);
        continue;
      }
      const Fragment& f = frags[static_cast<size_t>(list[static_cast<size_t>(i)])];
      const SampledSpectrum<N> I1 = resolve(f.tri, f.screen, &fragValues[static_cast<size_t>(list[static_cast<size_t>(i)]) * V], px, py, counters, P);
      const MaterialOptics& o = optics(i);
      switch (o.transparency) {
        case TransparencyMode::Interpolated: I = interpolatedTransparency(o.ktMean, I1, I); break;
        case TransparencyMode::Filtered: I = filteredTransparency(o.kt.sample(w_), I1, I); break;
        case TransparencyMode::ScreenDoor:
          I = screenDoorTransparency(o.ktMean, static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py), I1, I);
          break;
        case TransparencyMode::None: I = I1; break;
      }
    }
    out = shader_.fog(I, (P - shader_.eye()).length(), w_, counters);  // P: the front layer's, resolved last
    return static_cast<std::uint64_t>(k);
  }

  const Material& material(size_t t) const {
    return scene_.materials[static_cast<size_t>(scene_.shapes[static_cast<size_t>(mesh_.triangleShape[t])].material)];
  }
  static Imath::V3f readV3(const float* v) { return {v[0], v[1], v[2]}; }

  void prepareTriangle(size_t t, RayCounters& counters) {
    const auto& tri = mesh_.triangles[t];
    const float sd = side_[t];
    const Imath::V3f Ng = sd * mesh_.faceNormals[t];
    float* c = &corner_[t * 3 * V];
    if constexpr (M == Mode::Flat) {
      const Imath::V3f P = (mesh_.positions[static_cast<size_t>(tri[0])] + mesh_.positions[static_cast<size_t>(tri[1])] +
                            mesh_.positions[static_cast<size_t>(tri[2])]) /
                           3.0f;
      const Imath::V2f uv = (mesh_.uvs[static_cast<size_t>(tri[0])] + mesh_.uvs[static_cast<size_t>(tri[1])] +
                             mesh_.uvs[static_cast<size_t>(tri[2])]) /
                            3.0f;
      Sampler sampler(opt_.seed, static_cast<std::uint32_t>(t), 3u, static_cast<std::uint32_t>(s_));
      sampler.setDimension(kSamplerDimIntegrator);
      face_[t] = shader_.shade(material(t), P, Ng, uv, w_, sampler, counters, sd > 0.0f);
    }
    for (int i = 0; i < 3; ++i) {
      const auto v = static_cast<size_t>(tri[static_cast<size_t>(i)]);
      const Imath::V3f& P = mesh_.positions[v];
      float* o = c + i * V;
      if constexpr (M == Mode::Flat) {
        o[0] = P.x, o[1] = P.y, o[2] = P.z;
      } else if constexpr (M == Mode::FastPhong) {
        // L(λ): ensureVertexShading, for the Gouraud faces that are drawn.
        const Imath::V3f n = sd * mesh_.normals[v];
        o[N] = P.x, o[N + 1] = P.y, o[N + 2] = P.z;
        o[N + 3] = n.x, o[N + 4] = n.y, o[N + 5] = n.z;
        o[N + 6] = mesh_.uvs[v].x, o[N + 7] = mesh_.uvs[v].y;
      } else if constexpr (M == Mode::Gouraud) {
        if (given_) {  // a view-independent solution's own vertex radiance
          for (int k = 0; k < N; ++k) o[k] = given_->radiance(static_cast<int>(v), sd > 0.0f, w_.lambda[static_cast<size_t>(k)]);
          o[N] = P.x, o[N + 1] = P.y, o[N + 2] = P.z;
          continue;
        }
        Sampler sampler(opt_.seed, static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(s_));
        sampler.setDimension(kSamplerDimIntegrator);
        const SampledSpectrum<N> L = shader_.shade(material(t), P, sd * mesh_.normals[v], mesh_.uvs[v], w_, sampler, counters, sd > 0.0f);
        for (int k = 0; k < N; ++k) o[k] = L[k];
        o[N] = P.x, o[N + 1] = P.y, o[N + 2] = P.z;
      } else {
        const Imath::V3f n = sd * mesh_.normals[v];
        o[0] = n.x, o[1] = n.y, o[2] = n.z;
        o[3] = P.x, o[4] = P.y, o[5] = P.z;
        o[6] = mesh_.uvs[v].x, o[7] = mesh_.uvs[v].y;
      }
    }
  }

  // The surface's radiance at one sample (without fog) and its position P.
  SampledSpectrum<N> resolve(int t, int screenIndex, const float* v, int px, int py, RayCounters& counters, Imath::V3f& P) const {
    const auto ts = static_cast<size_t>(t);
    SampledSpectrum<N> L(0.0f);
    const bool front = side_[ts] > 0.0f;
    if constexpr (M == Mode::FastPhong) {
      P = readV3(v + N);
      if (fast_[static_cast<size_t>(screenIndex)]->shading() != FaceShading::ExactPhong) {
        for (int k = 0; k < N; ++k) L[k] = v[k];
      } else {  // exact Phong, as Mode::Phong
        const Imath::V3f Ng = side_[ts] * mesh_.faceNormals[ts];
        Imath::V3f Ns = readV3(v + N + 3);
        const float len = Ns.length();
        Ns = len > 0.0f ? Ns / len : Ng;
        Sampler sampler(opt_.seed, static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py), static_cast<std::uint32_t>(s_));
        sampler.setDimension(kSamplerDimIntegrator);
        L = shader_.shade(material(ts), P, Ns, Imath::V2f(v[N + 6], v[N + 7]), w_, sampler, counters, front);
      }
    } else if constexpr (M == Mode::Flat) {
      L = face_[ts];
      P = readV3(v);
    } else if constexpr (M == Mode::Gouraud) {
      for (int k = 0; k < N; ++k) L[k] = v[k];
      P = readV3(v + N);
    } else {
      const Imath::V3f Ng = side_[ts] * mesh_.faceNormals[ts];
      Imath::V3f Ns = readV3(v);
      const float len = Ns.length();
      Ns = len > 0.0f ? Ns / len : Ng;  // opposite vertex normals may cancel
      P = readV3(v + 3);
      Sampler sampler(opt_.seed, static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py), static_cast<std::uint32_t>(s_));
      sampler.setDimension(kSamplerDimIntegrator);
      L = shader_.shade(material(ts), P, Ns, Imath::V2f(v[6], v[7]), w_, sampler, counters, front);
    }
    return L;
  }

  const Scene& scene_;
  const RasterMesh& mesh_;
  const std::vector<ScreenTriangle>& screen_;
  const std::vector<float>& side_;
  const RasterShader<N>& shader_;
  const RenderOptions& opt_;
  bool perspective_;
  std::vector<unsigned char> transparent_;  // per mesh triangle: seenThrough(its material)
  bool hasTransparency_ = false;
  int maxDepth_ = scene_.render.maxDepth;
  float threshold_ = scene_.render.threshold;
  int s_ = 0;
  SampledWavelengths<N> w_;
  std::unique_ptr<float[]> corner_;  // V values per triangle corner (uninitialised: written before read)
  size_t cornerSize_ = 0;
  std::vector<SampledSpectrum<N>> face_;
  // Fast Phong (per screen triangle, per pass).
  std::vector<std::unique_ptr<FastPhongFace<N>>> fast_;  // allocated for the faces set up (a face is large)
  std::unique_ptr<std::atomic<unsigned char>[]> faceState_;    // per screen triangle: once()'s flag of ensureFace
  std::unique_ptr<std::atomic<unsigned char>[]> vertexState_;  // per mesh triangle: of ensureVertexShading
  std::unique_ptr<std::atomic<unsigned char>[]> cornerState_;  // per mesh triangle: its corners' P, N_s, uv
  std::unique_ptr<LightSet> fastLights_;
  FastPhongPass<N> fastPass_;
  FastPhongOptions fastOptions_;
  const VertexRadiance* given_ = nullptr;  // the radiosity display's vertex radiance, or none
};

template <Mode M, int N>
void renderPasses(const Scene& scene, const RasterMesh& mesh, const std::vector<ScreenTriangle>& screen,
                  const std::vector<float>& side, const std::vector<std::vector<int>>& bands, int bandRows,
                  const ViewTransform& view, const RenderOptions& opt, Film& film, RasterStats& stats,
                  const VertexRadiance* given = nullptr) {
  const RasterShader<N> shader(scene, view.eye());
  PassRenderer<M, N> pass(scene, mesh, screen, side, shader, opt, scene.render.raster.interpolation == RasterInterpolation::Perspective,
                          given);
  std::mutex m;
  for (int s = 0; s < opt.spp; ++s) {
    float fx, fy;
    passOffset(opt, s, fx, fy);
    // The offset on the sub-pixel grid, inside the pixel.
    const std::int64_t ox = std::min<std::int64_t>(toFixed(fx), kSubpixelScale - 1);
    const std::int64_t oy = std::min<std::int64_t>(toFixed(fy), kSubpixelScale - 1);
    pass.prepare(s, passWavelengths<N>(opt, s), stats.rays);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, bands.size(), 1), [&](const tbb::blocked_range<size_t>& r) {
      RasterCounters rc;
      RayCounters counters;
      for (size_t b = r.begin(); b != r.end(); ++b) {
        const int y0 = static_cast<int>(b) * bandRows, y1 = std::min(y0 + bandRows, film.height());
        pass.band(bands[b], y0, y1, ox, oy, film, rc, counters);
      }
      std::lock_guard<std::mutex> lock(m);
      stats.raster += rc;
      stats.rays += counters;
    });
    stats.raster += pass.fastCounts();
    ++stats.raster.passes;
  }
}

}  // namespace

Film RasterRenderer::render() {
  Film film = makeFilm();
  const auto start = std::chrono::steady_clock::now();
  stats_ = RasterStats{};
  stats_.raster = frame_->setup;
  const Frame& f = *frame_;
  tbb::task_arena arena(opt_.threads > 0 ? opt_.threads : tbb::task_arena::automatic);
  stats_.threads = arena.max_concurrency();
  arena.execute([&] {
    withWavelengthCount(opt_.wavelengths, [&](auto n) {
      constexpr int N = decltype(n)::value;
      if (given_) {
        renderPasses<Mode::Gouraud, N>(scene_, mesh_, f.screen, f.side, f.bands, f.bandRows, *f.view, opt_, film, stats_, given_.get());
        return;
      }
      switch (scene_.render.algorithm) {
        case GlobalAlgorithm::Flat:
          renderPasses<Mode::Flat, N>(scene_, mesh_, f.screen, f.side, f.bands, f.bandRows, *f.view, opt_, film, stats_);
          break;
        case GlobalAlgorithm::Gouraud:
          renderPasses<Mode::Gouraud, N>(scene_, mesh_, f.screen, f.side, f.bands, f.bandRows, *f.view, opt_, film, stats_);
          break;
        case GlobalAlgorithm::FastPhong:
          renderPasses<Mode::FastPhong, N>(scene_, mesh_, f.screen, f.side, f.bands, f.bandRows, *f.view, opt_, film, stats_);
          break;
        default:
          renderPasses<Mode::Phong, N>(scene_, mesh_, f.screen, f.side, f.bands, f.bandRows, *f.view, opt_, film, stats_);
          break;
      }
    });
  });
  stats_.seconds = secondsSince(start);
  return film;
}

}  // namespace spectral
