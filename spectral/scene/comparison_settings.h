// The scene file's "compare" block (refscenes/README.md): what the compare tool holds this
// scene's render to against its reference renderer, and how both are rendered for it. Parsed and
// validated with the rest of the scene file (positions in errors); the compare tool only reads it.
#pragma once
#include <optional>
#include <string>

namespace spectral {

// The renderer the scene is compared against: POV-Ray 3.7 (the default), OpenGL 1.x fixed
// function through OSMesa (compare/glref: the scan-line path's own triangles), or our own ray
// tracer (algorithm "local", the same lights and models, with shadows) for raster modes that
// OpenGL has no equivalent of (Phong shading).
enum class ComparisonReference { PovRay, OpenGL, RayTracer };

inline const char* comparisonReferenceName(ComparisonReference r) {
  switch (r) {
    case ComparisonReference::PovRay: return "povray";
    case ComparisonReference::OpenGL: return "opengl";
    case ComparisonReference::RayTracer: return "raytracer";
  }
  return "?";
}

// Agreement limits on the per-pixel CIEDE2000 (mean, 99th percentile, maximum), on the fraction
// of pixels over the report's threshold, and lower limits on SSIM and PSNR (dB); unset: unchecked.
struct ComparisonLimits {
  std::optional<double> maxMeanDeltaE, maxP99DeltaE, maxMaxDeltaE, maxFractionOver, minSsim, minPsnr;
  std::string reason;  // why these limits
};

// "path_reference" (radiosity scenes only): the second comparison of a radiosity render, against
// our own spectral path tracer (algorithm "path") of the same scene file, with its own limits.
// Its defaults make a reference whose noise is small against the elements' error at suite cost;
// `compare run/suite --path-spp N` renders it converged (refscenes/README.md gives the figures).
struct PathReferenceSettings : ComparisonLimits {
  int spp = 256;          // the path tracer's samples per pixel
  int wavelengths = 16;   // its wavelengths per sample
  int maxDepth = 16;      // its bounces (Russian roulette after render.path's roulette_depth)
  int block = 1;          // compare the means of block × block pixels (1–64)
};

struct ComparisonSettings : ComparisonLimits {
  ComparisonReference reference = ComparisonReference::PovRay;
  int spp = 0;                // samples per pixel of both renders; 0: the scene's render.spp
  int block = 1;              // compare the means of block × block pixels (1–64)
  std::optional<bool> jitter;  // jittered sub-pixel samples in both; unset: the tool's choice
  std::optional<PathReferenceSettings> pathReference;
};

}  // namespace spectral
