// The spectral furnace of the radiosity tests: the closed unit cube seen from inside, every face
// ρ(λ) from 0.2 to 0.9 and L_e(λ) from 2 to 0.5 over 360–830 nm, whose exitance is exactly
// B = π·L_e/(1 − ρ) per wavelength bin; and the worst relative error of a solution against it.
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "spectral/radiosity/elements.h"
#include "tests/support/scene_builder.h"

namespace spectral::radiosity::test {

inline Material furnaceMaterial() {
  Material m = build::lambert(Spectrum::table({360, 830}, {0.2f, 0.9f}), "grey");
  m.emission = Spectrum::table({360, 830}, {2.0f, 0.5f});
  return m;
}

inline Scene spectralFurnace() {
  Scene s;
  s.path = "furnace";
  build::addInwardCube(s, build::addMaterial(s, furnaceMaterial()));
  return s;
}

// max over the elements' front sides and the bins of |B / (π·L_e/(1 − ρ)) − 1|.
inline double worstFurnaceError(const ElementMesh& mesh, const std::vector<BinSpectrum>& B) {
  const Material m = furnaceMaterial();
  const BinSpectrum rho = binMeans(m.kd), Le = binMeans(m.emission);
  double worst = 0.0;
  for (size_t e = 0; e < mesh.elements.size(); ++e)
    for (int b = 0; b < kBins; ++b) {
      const double exact = std::numbers::pi * Le[static_cast<size_t>(b)] / (1.0 - rho[static_cast<size_t>(b)]);
      worst = std::max(worst, std::fabs(B[2 * e][static_cast<size_t>(b)] / exact - 1.0));
    }
  return worst;
}

}  // namespace spectral::radiosity::test
