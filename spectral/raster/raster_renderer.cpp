#include "raster_renderer.h"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "clip_polygon.h"
#include "fast_phong_shader.h"
#include "pass_sampling.h"
#include "raster_shading.h"
#include "scanline.h"
#include "spectral/core/wavelength_counts.h"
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

void checkRasterMaterials(const Scene& scene) {
  for (const Shape& sh : scene.shapes) {
    const Material& m = scene.materials[static_cast<size_t>(sh.material)];
    if (m.optics.transparency != TransparencyMode::None || m.optics.transmits())
      throw std::invalid_argument(fmt::format(
          "{}: material '{}' (of shape '{}') is transparent or transmits (k_t ≠ 0): the raster path (render.algorithm \"{}\") "
          "does not draw transparency yet; render this scene with \"local\", \"whitted\" or \"hall\"",
          scene.path.empty() ? "scene" : scene.path, m.name, sh.name, globalAlgorithmName(scene.render.algorithm)));
  }
}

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
  if (!given_) checkRasterMaterials(scene);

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
      : scene_(scene), mesh_(mesh), screen_(screen), side_(side), shader_(shader), opt_(opt), perspective_(perspective), given_(given) {}

  // The values at the tessellation's triangle corners for pass s (and flat's face colours).
  void prepare(int s, const SampledWavelengths<N>& w, RayCounters& counters) {
    s_ = s;
    w_ = w;
    corner_.assign(mesh_.triangles.size() * 3 * V, 0.0f);
    if constexpr (M == Mode::Flat) face_.assign(mesh_.triangles.size(), SampledSpectrum<N>(0.0f));
    if constexpr (M == Mode::FastPhong) prepareFastPhong();
    std::mutex m;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh_.triangles.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
      RayCounters local;
      for (size_t t = r.begin(); t != r.end(); ++t) prepareTriangle(t, local);
      std::lock_guard<std::mutex> lock(m);
      counters += local;
    });
  }

  // Fast Phong: each screen triangle's face (its choice, its frozen lights), and which mesh
  // triangles need Gouraud's vertex values.
  void prepareFastPhong() {
    if (fast_.size() != screen_.size()) fast_.resize(screen_.size());
    needsVertexShading_.assign(mesh_.triangles.size(), 0);
    if (!fastLights_) fastLights_ = std::make_unique<LightSet>(LightSet::make(scene_));
    const FastPhongPass<N> pass = FastPhongPass<N>::make(scene_, *fastLights_, w_);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, screen_.size(), 64), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t i = r.begin(); i != r.end(); ++i) {
        const ScreenTriangle& st = screen_[i];
        const auto ts = static_cast<size_t>(st.tri);
        const auto& tri = mesh_.triangles[ts];
        const float sd = side_[ts];
        FastPhongTriangle t;
        t.Ng = sd * mesh_.faceNormals[ts];
        for (int k = 0; k < 3; ++k) {
          const Imath::V3f& b = st.p[k].bary;
          t.screen[static_cast<size_t>(k)] = Imath::V2d(st.p[k].x, st.p[k].y);
          Imath::V3f n(0.0f), P(0.0f);
          for (int c = 0; c < 3; ++c) {
            const auto v = static_cast<size_t>(tri[static_cast<size_t>(c)]);
            n += b[c] * sd * mesh_.normals[v];
            P += b[c] * mesh_.positions[v];
          }
          t.normals[static_cast<size_t>(k)] = n;
          t.P[static_cast<size_t>(k)] = P;
        }
        fast_[i].prepare(scene_, *fastLights_, pass, scene_.shapes[static_cast<size_t>(mesh_.triangleShape[ts])].material, t,
                         shader_.eye(), fastOptions_, opt_.seed,
                         static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(s_));
        if (fast_[i].shading() == FaceShading::Gouraud) needsVertexShading_[ts] = 1;  // benign race: all write 1
      }
    });
    fastCounts_ = RasterCounters{};
    for (const FastPhongFace<N>& f : fast_) {
      switch (f.shading()) {
        case FaceShading::Gouraud: ++fastCounts_.fastPhongGouraud; break;
        case FaceShading::FastPhong: ++fastCounts_.fastPhongFast; break;
        case FaceShading::ExactPhong: ++fastCounts_.fastPhongExact; break;
      }
      if (f.shading() != FaceShading::ExactPhong)
        fastCounts_.fastPhongMaxBound = std::max(fastCounts_.fastPhongMaxBound, f.decision().radianceBound);
    }
  }
  // The fast-Phong counts of the last prepare().
  const RasterCounters& fastCounts() const { return fastCounts_; }

  // Rasterises and resolves the rows [y0, y1) into the film.
  void band(const std::vector<int>& tris, int y0, int y1, std::int64_t ox, std::int64_t oy, Film& film, RasterCounters& rc,
            RayCounters& counters) const {
    const int width = film.width();
    const size_t n = static_cast<size_t>(width) * static_cast<size_t>(y1 - y0);
    std::vector<float> depth(n, 0.0f), values(n * V);
    std::vector<int> owner(n, -1);
    std::vector<int> ownerScreen(M == Mode::FastPhong ? n : 0, -1);
    typename FastPhongFace<N>::Steps steps;
    if constexpr (M == Mode::FastPhong) {
      // Depth pre-pass: fast Phong shades along the scan line (not deferred), so the nearest 1/w
      // of every sample is found first and only the sample that stays visible is shaded. 1/w is
      // interpolated by the same operations as in the pass below (scanline.h), so it compares equal.
      for (int index : tris) {
        const ScreenTriangle& st = screen_[static_cast<size_t>(index)];
        ScreenVertex<1> dv[3];
        for (int i = 0; i < 3; ++i) {
          dv[i].X = st.p[i].X, dv[i].Y = st.p[i].Y, dv[i].x = st.p[i].x, dv[i].y = st.p[i].y;
          dv[i].v[0] = st.p[i].invW;
        }
        scanTriangle<1>(dv[0], dv[1], dv[2], ox, oy, width, y0, y1, [&](int px, int py, const std::array<float, 1>& I) {
          const size_t at = static_cast<size_t>(py - y0) * static_cast<size_t>(width) + static_cast<size_t>(px);
          if (I[0] > depth[at]) depth[at] = I[0];
        });
      }
    }
    for (int index : tris) {
      const ScreenTriangle& st = screen_[static_cast<size_t>(index)];
      ScreenVertex<K> sv[3];
      const float* c = &corner_[static_cast<size_t>(st.tri) * 3 * V];
      for (int i = 0; i < 3; ++i) {
        const ScreenPoint& p = st.p[i];
        sv[i].X = p.X;
        sv[i].Y = p.Y;
        sv[i].x = p.x;
        sv[i].y = p.y;
        const float scale = perspective_ ? p.invW : 1.0f;
        for (int k = 0; k < V; ++k) sv[i].v[k] = scale * (p.bary.x * c[k] + p.bary.y * c[V + k] + p.bary.z * c[2 * V + k]);
        sv[i].v[K - 1] = p.invW;
      }
      std::uint64_t covered = 0;
      const FastPhongFace<N>* fast = nullptr;
      if constexpr (M == Mode::FastPhong)
        if (fast_[static_cast<size_t>(index)].shading() == FaceShading::FastPhong) fast = &fast_[static_cast<size_t>(index)];
      int lastPx = -2, lastPy = -2;
      scanTriangle<K>(sv[0], sv[1], sv[2], ox, oy, width, y0, y1, [&](int px, int py, const std::array<float, K>& I) {
        ++covered;
        if (fast) {  // the forward differences step over every covered sample of the scan line
          if (py != lastPy || px != lastPx + 1)
            fast->restart(px + static_cast<double>(ox) / kSubpixelScale, py + static_cast<double>(oy) / kSubpixelScale, steps);
          else
            FastPhongFace<N>::step(steps);
          lastPx = px, lastPy = py;
        }
        const size_t at = static_cast<size_t>(py - y0) * static_cast<size_t>(width) + static_cast<size_t>(px);
        const float invW = I[K - 1];
        if constexpr (M == Mode::FastPhong) {
          if (owner[at] >= 0 || !(invW > 0.0f && invW >= depth[at])) return;  // the first at the nearest depth
        } else {
          if (!(invW > depth[at])) return;
        }
        depth[at] = invW;
        owner[at] = st.tri;
        const float unscale = perspective_ ? 1.0f / invW : 1.0f;
        float* out = &values[at * V];
        for (int k = 0; k < V; ++k) out[k] = I[k] * unscale;
        if constexpr (M == Mode::FastPhong) {
          ownerScreen[at] = index;
          if (fast) {
            ++counters.shadingPoints;
            counters.shadedWavelengths += N;
            const SampledSpectrum<N> L = fast->value(steps);
            for (int k = 0; k < N; ++k) out[k] = L[k];
          }
        }
      });
      rc.fragments += covered;
    }
    for (int py = y0; py < y1; ++py)
      for (int px = 0; px < width; ++px) {
        const size_t at = static_cast<size_t>(py - y0) * static_cast<size_t>(width) + static_cast<size_t>(px);
        SampledSpectrum<N> L(0.0f);
        const int t = owner[at];
        if (t < 0) {
          L = shader_.fog(L, std::numeric_limits<float>::infinity(), w_, counters);
        } else {
          ++rc.samples;
          L = resolve(t, M == Mode::FastPhong ? ownerScreen[at] : -1, &values[at * V], px, py, counters);
        }
        film.addSample(px, py, L, w_);
      }
  }

 private:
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
      face_[t] = shader_.shade(material(t), P, Ng, uv, w_, sampler, counters);
    }
    for (int i = 0; i < 3; ++i) {
      const auto v = static_cast<size_t>(tri[static_cast<size_t>(i)]);
      const Imath::V3f& P = mesh_.positions[v];
      float* o = c + i * V;
      if constexpr (M == Mode::Flat) {
        o[0] = P.x, o[1] = P.y, o[2] = P.z;
      } else if constexpr (M == Mode::FastPhong) {
        if (needsVertexShading_[t]) {
          Sampler sampler(opt_.seed, static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(s_));
          sampler.setDimension(kSamplerDimIntegrator);
          const SampledSpectrum<N> L = shader_.shade(material(t), P, sd * mesh_.normals[v], mesh_.uvs[v], w_, sampler, counters);
          for (int k = 0; k < N; ++k) o[k] = L[k];
        }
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
        const SampledSpectrum<N> L = shader_.shade(material(t), P, sd * mesh_.normals[v], mesh_.uvs[v], w_, sampler, counters);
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

  SampledSpectrum<N> resolve(int t, int screenIndex, const float* v, int px, int py, RayCounters& counters) const {
    const auto ts = static_cast<size_t>(t);
    SampledSpectrum<N> L(0.0f);
    Imath::V3f P;
    if constexpr (M == Mode::FastPhong) {
      P = readV3(v + N);
      if (fast_[static_cast<size_t>(screenIndex)].shading() != FaceShading::ExactPhong) {
        for (int k = 0; k < N; ++k) L[k] = v[k];
      } else {  // exact Phong, as Mode::Phong
        const Imath::V3f Ng = side_[ts] * mesh_.faceNormals[ts];
        Imath::V3f Ns = readV3(v + N + 3);
        const float len = Ns.length();
        Ns = len > 0.0f ? Ns / len : Ng;
        Sampler sampler(opt_.seed, static_cast<std::uint32_t>(px), static_cast<std::uint32_t>(py), static_cast<std::uint32_t>(s_));
        sampler.setDimension(kSamplerDimIntegrator);
        L = shader_.shade(material(ts), P, Ns, Imath::V2f(v[N + 6], v[N + 7]), w_, sampler, counters);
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
      L = shader_.shade(material(ts), P, Ns, Imath::V2f(v[6], v[7]), w_, sampler, counters);
    }
    return shader_.fog(L, (P - shader_.eye()).length(), w_, counters);
  }

  const Scene& scene_;
  const RasterMesh& mesh_;
  const std::vector<ScreenTriangle>& screen_;
  const std::vector<float>& side_;
  const RasterShader<N>& shader_;
  const RenderOptions& opt_;
  bool perspective_;
  int s_ = 0;
  SampledWavelengths<N> w_;
  std::vector<float> corner_;
  std::vector<SampledSpectrum<N>> face_;
  // Fast Phong (per screen triangle, per pass).
  std::vector<FastPhongFace<N>> fast_;
  std::vector<unsigned char> needsVertexShading_;
  std::unique_ptr<LightSet> fastLights_;
  FastPhongOptions fastOptions_;
  RasterCounters fastCounts_;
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
    stats.raster += pass.fastCounts();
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
  stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return film;
}

}  // namespace spectral
