// The render settings of the finite-element radiosity solver (FORMAT.md, "render.radiosity"):
// how finely the patches are cut into elements, which solver runs and when it stops.
#pragma once

namespace spectral {

// progressive: Cohen, Chen, Wallace & Greenberg 1988 (shoot the most unshot power first);
// gauss-seidel / jacobi: the full matrix B = E + ρ·F·B iterated (small scenes only);
// hierarchical: Hanrahan, Salzman & Aupperle 1991 (links between element quadtrees at the level
// the transported power allows; spectral/radiosity/hierarchical.h).
enum class RadiositySolver { Progressive, GaussSeidel, Jacobi, Hierarchical };

// The solver's name in scene and solution files; every place that reads or writes one uses these.
inline constexpr const char* kRadiositySolverNames[] = {"progressive", "gauss-seidel", "jacobi", "hierarchical"};
inline const char* radiositySolverName(RadiositySolver s) { return kRadiositySolverNames[static_cast<int>(s)]; }

// How the solution is drawn: Gouraud interpolation of the vertex radiances on the raster path,
// or the ray-traced final gather (spectral/radiosity/final_gather.h).
enum class RadiosityDisplay { Gouraud, Gather };
inline constexpr const char* kRadiosityDisplayNames[] = {"gouraud", "gather"};

struct RadiositySettings {
  // Target element count (0: use max_edge alone). When given, the largest element edge is chosen
  // as √(total area / elements), or max_edge if that is smaller.
  int elements = 0;
  // Largest element edge in scene units (0: no limit of its own; with elements = 0 too, 1/8 of
  // the largest patch edge of the scene).
  float maxEdge = 0.0f;
  // Stop when the unshot power (progressive) or the change of one sweep (Gauss–Seidel, Jacobi),
  // over the emitted power, falls below this.
  float threshold = 1e-3f;
  int maxIterations = 100000;
  RadiositySolver solver = RadiositySolver::Progressive;
  // The ambient term of Cohen et al. (1988) added to the displayed radiosity (progressive).
  bool ambient = true;
  // Hierarchical: the finest element edge is h (from elements / max_edge as above); the patches
  // are cut into roots of edge h·2^levels, whose quadtrees go down to h where a link needs it.
  int levels = 4;
  // Hierarchical: a link from source s to receiver r is refined while the power it carries,
  // ρ_r·F̃_rs·∫B_s dλ·A_r (F̃ the oracle's estimate), exceeds bf_epsilon × the emitted power.
  float bfEpsilon = 2e-5f;
  // Hierarchical: refine-and-solve passes (the first refines by the emitters' power alone).
  int passes = 3;
  RadiosityDisplay display = RadiosityDisplay::Gouraud;
  int gatherRays = 16;  // the final gather's rays per camera sample (and as many light samples)
};

}  // namespace spectral
