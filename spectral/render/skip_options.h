// Switches for the work the renderer skips when a scene does not need it (scene_analysis.h
// decides what a scene needs; these allow turning a skip off to measure or test it). Every skip
// leaves the image the same up to rounding, except the light cut-off, which drops what is
// below render.light_cutoff.
#pragma once

namespace spectral {

struct SkipOptions {
  bool cullLights = true;         // no shadow ray for a light sample that cannot reach the point
  bool fog = true;                // no fog blend when the fog leaves every colour unchanged
  bool reduceWavelengths = true;  // shade one wavelength when the scene is spectrally separable
  // The global models (recursive_tracer.h):
  bool transmission = true;  // no refraction ray from a surface whose k_t is 0 (off: one is traced
                             // from every surface, with weight 0)
  bool dispersion = true;    // all wavelengths stay on one path through an interface whose n does
                             // not vary with λ (off: every refraction ends the secondary wavelengths)
  bool oneLane = true;       // a branch that carries one wavelength (after a dispersive refraction)
                             // is shaded at that wavelength alone (off: at all N, the others weighted 0)

  // Every skip off (spectral render --no-skips: what the skips save and cost).
  static SkipOptions allOff() { return {false, false, false, false, false, false}; }
};

}  // namespace spectral
