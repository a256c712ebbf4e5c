// The radiosity solver: B_i(λ) = E_i(λ) + ρ_i(λ)·Σ_j F_ij·B_j(λ) per wavelength bin, over the
// element sides of elements.h (B is exitance; the radiance a side sends is B/π).
//   progressive   Cohen, Chen, Wallace & Greenberg, "A progressive refinement approach to fast
//                 radiosity image generation", SIGGRAPH 1988: the side with the most unshot power
//                 A_i·∫ΔB_i dλ shoots it — every side j receives ΔB_j = ρ_j·F_ji·ΔB_i, F_ji from
//                 form_factor.h (the receiver's view of the shooter, so no reciprocity is
//                 needed) — until the unshot power over the emitted power is below the
//                 threshold. The ambient term for display: B_amb = R·Σ A_i ΔB_i / Σ A_i with
//                 R = 1/(1 − ρ_avg), ρ_avg the area mean of ρ, per bin; shown as B + ρ·B_amb.
//   gauss-seidel, jacobi  the full matrix F (sides² floats; at most kMaxMatrixSides sides) and
//                 sweeps B ← E + ρ·F·B (in place, or from the previous sweep), until a sweep
//                 changes the power by less than the threshold × the emitted power.
// Sources: the elements' emission (materials' emission, area lights), and the first bounce of
// point, spot, directional and goniometric lights: each side's irradiance E_d(λ) =
// factor·I(λ)·cos θ over its quadrature points with Embree shadow rays, reflected as the exitance
// ρ·E_d (radiance ρ·E_d/π), which then counts as emitted. Ambient lights are ignored.
#pragma once
#include <cstdint>
#include <vector>

#include "elements.h"
#include "form_factor.h"

namespace spectral::radiosity {

inline constexpr size_t kMaxMatrixSides = 6000;

struct EnergyBalance {  // power per bin, Σ over sides of A·(exitance), W/nm (scene units² · exitance)
  BinSpectrum emitted{}, absorbed{}, escaped{}, unshot{};
};

struct SolveStats {
  int iterations = 0;           // shots (progressive) or sweeps
  double residual = 0.0;        // unshot (or last change of) power over emitted power, ∫ over λ
  std::vector<double> history;  // the residual before each iteration, and after the last
  double seconds = 0.0, formFactorSeconds = 0.0;
  std::uint64_t formFactors = 0;  // element-side pairs evaluated (progressive: columns computed × sides)
  double secondsTo1Percent = -1.0, secondsTo01Percent = -1.0;  // progressive: first time below 1 %, 0.1 %
  std::uint64_t links = 0;  // hierarchical: links of the last pass
  int passes = 0;           // hierarchical: refine-and-solve passes
};

struct Solution {
  std::vector<BinSpectrum> B;       // per side (index 2·element + side): exitance
  std::vector<BinSpectrum> ambient; // per side: ρ·B_amb (zero unless progressive with ambient on)
  EnergyBalance energy;             // progressive only
  SolveStats stats;
  // The displayed exitance of a side: B + ambient.
  float displayed(size_t side, int bin) const {
    return B[side][static_cast<size_t>(bin)] + ambient[side][static_cast<size_t>(bin)];
  }
};

struct SolveOptions {
  RadiositySolver solver = RadiositySolver::Progressive;
  double threshold = 1e-3;
  int maxIterations = 100000;
  bool ambient = true;
  FormFactorOptions formFactors;
  int threads = 0;  // 0: all
  // Progressive: form-factor columns of sides that shot are kept up to this many bytes, so that
  // a side shooting again costs no new form factors.
  size_t cacheBytes = size_t(512) << 20;
};

// The direct-light first bounce (exitance ρ·E_d per side) of the scene's point-like lights.
std::vector<BinSpectrum> directFirstBounce(const Scene& scene, const ElementMesh& mesh, const Visibility& vis);

// Throws std::invalid_argument for a matrix solver on more than kMaxMatrixSides sides.
Solution solve(const ElementMesh& mesh, const std::vector<BinSpectrum>& firstBounce, const Visibility& vis,
               const SolveOptions& opt);

// Everything: elements, visibility, first bounce, solve, with the scene's render.radiosity.
struct SolvedScene {
  ElementMesh mesh;
  Solution solution;
};
SolvedScene solveScene(const Scene& scene, int threads = 0);

}  // namespace spectral::radiosity
