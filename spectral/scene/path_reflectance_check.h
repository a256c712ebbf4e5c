// The physical algorithms' check of reflectances (FORMAT.md, "Physical units"): for "path" a
// material's k_d is the diffuse reflectance ρ(λ), which must not exceed 1 at any wavelength
// (a surface cannot reflect more than it receives; a closed box would not converge).
#pragma once
#include "scene.h"

namespace spectral {

// Throws JsonPathError at the material's "kd" (/materials/NAME/kd, or the inline material's
// place + /kd) naming the material, the largest value and its wavelength, when k_d (or a
// checker colour of its texture) exceeds 1. Image textures are lifted reflectances (≤ 1).
void checkPhysicalReflectances(const Scene& scene);

}  // namespace spectral
