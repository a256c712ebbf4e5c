// One scene compared end to end: our spectral render, the reference render (the generated
// POV-Ray scene rendered by POV-Ray, the generated GL scene rendered by glref, or our own ray
// tracer — the scene's compare.reference or the caller's choice), the per-pixel error, and the
// report page. `compare run` and `compare suite` use it.
#pragma once
#include <optional>
#include "fidelity.h"
#include <filesystem>
#include <string>

#include "html_report.h"
#include "image_metrics.h"
#include "spectral/scene/comparison_settings.h"

namespace spectral::compare {

struct SceneCompareOptions {
  std::filesystem::path outDir;  // report folder (created); the scene's files go in here
  int spp = 0;                   // 0: the scene's own samples per pixel (both renderers)
  int threads = 0;               // our renderer's threads (0: all); POV-Ray gets the same
  double povTimeoutSeconds = 600.0;  // what an external reference (POV-Ray, glref) may take
  std::string povray = "povray";  // the POV-Ray program
  // The OpenGL reference program; empty: the glref next to the running program, else on PATH.
  std::string glref;
  // The reference renderer; unset: the scene's compare.reference (default POV-Ray).
  std::optional<spectral::ComparisonReference> reference;
  bool quiet = false;
  // Jittered sub-pixel samples in both renderers; off (the default, or the scene's
  // compare.jitter), both use the same fixed grid when spp is a square up to 81.
  bool jitter = false;
  // A radiosity scene's path-traced reference: samples per pixel, overriding its
  // compare.path_reference.spp (0: that, default 256).
  int pathSpp = 0;
};

struct SceneCompareResult {
  SceneReport report;           // metrics, verdict, index row (href relative to outDir)
  std::string povFile;          // the generated reference scene (.pov, GL scene file; "" for the ray tracer)
  std::string referenceName = "POV-Ray";  // short name of the reference ("POV-Ray", "OpenGL", "ray tracer")
  FidelityTable fidelity;       // what the reference matches exactly, approximately, or not at all
  double secondsOurs = 0, secondsPov = 0;  // secondsPov: the reference's time, whichever it is
  // A radiosity scene: the second comparison, against our path tracer (DIR/<stem>.path.html).
  std::optional<SceneReport> pathReport;
  double secondsPathReference = 0;
};

// Throws std::runtime_error (scene errors, POV-Ray failures) with a message naming the scene.
SceneCompareResult compareScene(const std::filesystem::path& scenePath, const SceneCompareOptions& options);

// The agreement limits of a scene's "compare" block or of its path_reference (spectral/scene/comparison_settings.h).
Agreement agreementOf(const spectral::ComparisonLimits& c);

}  // namespace spectral::compare
