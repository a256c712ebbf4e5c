// Translates a scene (the single source of truth) into POV-Ray 3.7 scene description language.
#pragma once
#include <string>
#include <vector>

#include "fidelity.h"
#include "spectral/scene/scene.h"

namespace spectral::compare {

struct PovTranslateOptions {
  std::string colorSpace;  // working space of the comparison; empty: the scene's own
  int spp = 0;             // 0: the scene's samples per pixel
  // Jittered supersampling (+J1) or POV-Ray's fixed grid of sub-pixel centres (+J0), which is
  // our PixelSampling::Grid when spp is a square.
  bool jitter = true;
};

struct PovTranslation {
  std::string sdl;                      // the .pov text
  FidelityTable fidelity;               // what maps exactly, approximately, or not at all
  std::vector<std::string> renderArgs;  // size and antialiasing options for the command line
  int width = 0, height = 0;
};

PovTranslation translateToPov(const spectral::Scene& scene, const PovTranslateOptions& opt = {});

}  // namespace spectral::compare
