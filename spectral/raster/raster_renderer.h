// The scan-line renderer: a z-buffer rasteriser of the scene's triangles (tessellation.h) with
// flat, Gouraud or Phong shading (render.algorithm), the lecture's local pipeline.
//   1. Each triangle goes to camera space (view_transform.h), is clipped at the near plane
//      z_c = kNearFraction·|look_at − position| and at a guard band (clip_polygon.h), projected,
//      snapped to the 2^-8-pixel grid and fanned into triangles.
//   2. Pass s = 0 … spp−1 (pass_sampling.h: one sub-pixel offset and one set of N wavelengths
//      per pass): the values at the vertices are computed (below), every triangle is traversed
//      scan line by scan line (scanline.h: top-left fill rule, values interpolated screen-linearly
//      or perspective-correctly per render.interpolation) into a z-buffer of 1/w per sample
//      (nearer wins; the first triangle in the scene's order wins a tie), then each visible
//      sample is resolved to its spectrum and added to the film (weight 1; the pixel is the mean
//      of its spp samples, as with the ray tracer's box filter).
//   Flat:    the model once per triangle and pass, at its centroid with the face normal.
//   Gouraud: the model at the three vertices (vertex normals N_res), its N spectral values
//            interpolated.
//   Phong:   the normal (renormalised per sample), the position and uv interpolated, the model
//            per sample.
//   Fast Phong: per screen triangle the H-test's Gouraud, fast Phong's forward differences of the
//            cosines along each scan line (stepped over every covered sample, the model where the
//            sample passes the depth test), or exact Phong (fast_phong_shader.h); the normal
//            field is screen-linear whatever render.interpolation says. A depth pre-pass per
//            band finds the face that will own each sample; only the faces that own one are set
//            up (their choice, frozen lights, corner values and a Gouraud face's vertex shading,
//            each once per pass by whichever band needs it first) and scanned, and each scans
//            only the values its shading reads.
//   Fog per sample by the eye distance of the interpolated position. Every vertex of a triangle
//   is shaded on the side of the triangle the eye sees (two-sided surfaces).
// Threads: the image is cut into bands of RenderOptions::tileSize rows; a band is rasterised
// by one task (its own z-buffer, its own pixels), in the triangles' fixed order, so the image is
// the same whatever the thread count.
// Transparency (a transmitting material with a transparency mode: interpolated, screen door or
// filtered, the ray tracer's local semantics, spectral/models/transparency.h) by an A-buffer:
// the opaque triangles first, into the z-buffer; then every transparent fragment in front of the
// opaque depth is kept in its sample's list; at the resolve a sample's list is sorted by depth,
// the layers the ray tracer's local algorithm would reach (render.max_depth, render.threshold)
// are shaded and composited back to front over the opaque surface, and fog is applied once by the
// front layer's distance. Why an A-buffer and not sorted triangles or depth peeling: sorting
// triangles back to front cannot order two interpenetrating triangles (each is in front on one
// side of their intersection line) unless they are split along it, and the filtered and
// interpolated formulas do not commute, so the order must be right per sample; depth peeling gets
// it per sample too but costs one full pass per layer. The per-sample list is exact in the order,
// costs memory only where transparent surfaces are, and lets the shading of a layer that the
// ray tracer's tree would not reach be skipped. A transmitting material without a transparency
// mode is drawn opaque with its transmission highlight (as by the ray tracer's local algorithm).
// Fast Phong shades transmitting faces exactly (per-pixel Phong).
// Not drawn: shadows (every light is visible), reconstruction filters other than the box of
// radius ½ (an error).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>

#include "spectral/io/film.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene.h"
#include "tessellation.h"

namespace spectral {

// The near plane's distance as a fraction of the camera's distance to its look_at point.
inline constexpr float kNearFraction = 1e-4f;

struct RasterCounters {
  std::uint64_t triangles = 0;        // the tessellation's triangles
  std::uint64_t screenTriangles = 0;  // after clipping and fanning
  std::uint64_t clipped = 0;          // triangles the near plane or the guard band cut
  std::uint64_t culled = 0;           // triangles wholly outside (behind the near plane, beyond the band)
  std::uint64_t fragments = 0;        // covered samples, Σ over triangles and passes (before the depth test)
  std::uint64_t samples = 0;          // samples a surface was resolved at (after the depth test)
  std::uint64_t transparentFragments = 0;  // transparent fragments in front of the opaque depth (A-buffer entries)
  std::uint64_t passes = 0;
  // fast-phong: the screen triangles set up (those owning a visible sample) per choice
  // (fast_phong_face.h), Σ over passes, and the largest
  // stated bound of a face's |fast Phong − Phong| (radiance, every wavelength; +∞ if a face has none).
  std::uint64_t fastPhongGouraud = 0, fastPhongFast = 0, fastPhongExact = 0;
  double fastPhongMaxBound = 0.0;
  RasterCounters& operator+=(const RasterCounters& o) {
    fastPhongGouraud += o.fastPhongGouraud;
    fastPhongFast += o.fastPhongFast;
    fastPhongExact += o.fastPhongExact;
    fastPhongMaxBound = fastPhongMaxBound > o.fastPhongMaxBound ? fastPhongMaxBound : o.fastPhongMaxBound;
    triangles += o.triangles;
    screenTriangles += o.screenTriangles;
    clipped += o.clipped;
    culled += o.culled;
    fragments += o.fragments;
    samples += o.samples;
    transparentFragments += o.transparentFragments;
    passes += o.passes;
    return *this;
  }
};

struct RasterStats {
  RasterCounters raster;
  RayCounters rays;  // shading points, light samples skipped, fog blends (no ray is traced)
  double seconds = 0.0;
  int threads = 0;
};

// A hook for view-independent solutions (the radiosity display, spectral/radiosity/radiosity_frame.h):
// the raster path draws `mesh` instead of the scene's tessellation, with Gouraud interpolation of
// the radiance these vertices already have (no local model, no light is evaluated).
struct VertexRadiance {
  RasterMesh mesh;  // triangleShape may be −1 (no scene shape)
  // Spectral radiance at `lambda` nm leaving vertex `vertex` on the front (the face normal's
  // side) or the back. Called from several threads.
  std::function<float(int vertex, bool front, float lambda)> radiance;
};

class RasterRenderer {
 public:
  // Draws given->mesh with its vertex radiances (Gouraud), whatever render.algorithm says; the
  // scene gives the camera, the fog and nothing else.
  RasterRenderer(const Scene& scene, const RenderOptions& options, std::shared_ptr<const VertexRadiance> given);
  // Validates the options and the scene (an algorithm of the raster path, the box filter) and
  // tessellates the scene; throws std::invalid_argument with a full message.
  // The scene must outlive the renderer.
  RasterRenderer(const Scene& scene, const RenderOptions& options);
  ~RasterRenderer();
  RasterRenderer(const RasterRenderer&) = delete;
  RasterRenderer& operator=(const RasterRenderer&) = delete;

  Film render();
  Film makeFilm() const;

  const RasterMesh& mesh() const { return mesh_; }
  const RenderOptions& options() const { return opt_; }
  const RasterStats& stats() const { return stats_; }

 private:
  struct Frame;
  const Scene& scene_;
  RenderOptions opt_;
  RasterMesh mesh_;
  std::unique_ptr<Frame> frame_;
  RasterStats stats_;
  std::shared_ptr<const VertexRadiance> given_;
};

}  // namespace spectral
