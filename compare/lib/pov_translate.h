// Translates a scene (the single source of truth) into POV-Ray 3.7 scene description language.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <filesystem>

#include "fidelity.h"
#include "image_metrics.h"
#include "spectral/scene/scene.h"

namespace spectral::compare {

// POV-Ray's radiosity (global_settings { radiosity { … } }), for comparing diffuse
// interreflection against our physical algorithms ("path", "radiosity": pov_physical.h has the
// settings measured to converge and the unit conversion). POV-Ray then takes the ambient term
// from the gathered light instead of ambient_light (3.7 semantics).
struct PovRadiosity {
  int count = 400;            // samples per gather
  int recursionLimit = 3;     // bounces
  double errorBound = 0.5;
  double pretraceStart = 0.08;  // size of the first pretrace pass's blocks, a fraction of the image
  double pretraceEnd = 0.01;  // size of the last pretrace pass's blocks, a fraction of the image
  double brightness = 1.0;
  int nearestCount = 5;       // cached samples blended per point (POV-Ray's default 5, at most 20)
  double lowErrorFactor = 0.5;  // error_bound × this in the pretrace (POV-Ray's default)
  double minimumReuse = 0.015;  // POV-Ray's default
};

// POV-Ray's own antialiasing, given as is (compare bench sweeps it): method 1 (a fixed
// depth×depth grid where neighbours differ by more than threshold) or 2 (adaptive, recursive to
// depth), jittered or not. Threshold 0 supersamples every pixel.
struct PovAntialias {
  int method = 2;
  double threshold = 0.3;
  int depth = 3;
  bool jitter = false;
};

struct PovTranslateOptions {
  std::string colorSpace;  // working space of the comparison; empty: the scene's own
  int spp = 0;             // 0: the scene's samples per pixel
  // Jittered supersampling (+J1) or POV-Ray's fixed grid of sub-pixel centres (+J0), which is
  // our PixelSampling::Grid when spp is a square.
  bool jitter = true;
  std::optional<PovRadiosity> radiosity;  // unset: no radiosity block
  std::optional<PovAntialias> antialias;  // set: these options instead of the grid derived from spp
  int dispersionSamples = 0;  // POV-Ray's bands for dispersive interiors; 0: max(7, 2·render.wavelengths)
};

// An image the .pov reads (an image texture as linear RGB of its lifted spectra), to be
// written next to it under `name`.
struct PovImage {
  std::string name;      // file name
  std::string material;  // the material whose texture it holds
  RgbImage image;
};

struct PovTranslation {
  std::string sdl;                      // the .pov text
  std::vector<PovImage> images;         // files it reads, by name relative to the .pov
  FidelityTable fidelity;               // what maps exactly, approximately, or not at all
  std::vector<std::string> renderArgs;  // size and antialiasing options for the command line
  int width = 0, height = 0;
};

PovTranslation translateToPov(const spectral::Scene& scene, const PovTranslateOptions& opt = {});

// Writes the translation's images into `dir` (the .pov's folder). Throws naming the file.
void writePovImages(const PovTranslation& t, const std::filesystem::path& dir);

}  // namespace spectral::compare
