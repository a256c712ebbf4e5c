// What the global models and transmission add to scene_analysis.h: the lines `spectral info`
// prints about them, and the test that a material's transmission spectra allow the spectral
// reduction (they must be constant over λ, as every reflectance must).
#pragma once
#include <string>
#include <vector>

#include "../scene/scene.h"

namespace spectral {

// "" when k_t, a, F_r and F_t of the material are constant over 360–830 nm (to 1e-6 of their
// peak, scene_analysis.h's rule); else why not.
std::string opticsVaryWithWavelength(const Material& m);

// Appends to `uses` the algorithm, transmission, media, dispersion, filter and termination
// settings, and to `skips` what the global models skip for this scene.
void describeGlobalModels(const Scene& scene, std::vector<std::string>& uses, std::vector<std::string>& skips);

}  // namespace spectral
