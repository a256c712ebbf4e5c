// The render settings of the finite-element radiosity solver (FORMAT.md, "render.radiosity"):
// how finely the patches are cut into elements, which solver runs and when it stops.
#pragma once

namespace spectral {

// progressive: Cohen, Chen, Wallace & Greenberg 1988 (shoot the most unshot power first);
// gauss-seidel / jacobi: the full matrix B = E + ρ·F·B iterated (small scenes only).
enum class RadiositySolver { Progressive, GaussSeidel, Jacobi };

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
};

}  // namespace spectral
