// Hierarchical radiosity: Hanrahan, Salzman & Aupperle, "A rapid hierarchical radiosity
// algorithm", SIGGRAPH 1991, with the power-based ("BF") refinement of its section 4.
//   Nodes   every root element (elements.h, cut to the edge h·2^levels) is the top of a quadtree of
//           triangles: a node splits at its edge midpoints into four (midpoints shared between
//           neighbours), down to the area h²/2 of the uniform mesh's triangles at edge h (a
//           quad's cells of edge h cut in two), so the finest level has the uniform mesh's count.
//   Links   a link carries light from a source node-side to a receiver node-side with the form
//           factor F of form_factor.h (the analytic polygon kernel, Embree visibility). From each
//           pair of root sides that can see each other, refine(r, s): with the oracle
//           F̃ = max over the receiver's centroid and corners of the unoccluded point-to-polygon
//           form factor, while ρ_r·F̃·∫B_s dλ·A_r > bf_epsilon × the emitted power, the larger of
//           the two nodes that may still split (edge > h) is split and each child pair refined;
//           otherwise the link is made. So links sit at the level the power they carry allows:
//           fine near the lamp, shadow edges and corners, coarse between dim distant patches.
//   Solve   Jacobi sweeps: every node-side gathers G = Σ_links F·B_source (per bin); push-pull
//           hands each node's G down to its leaves, where B = E + ρ·(G of the leaf and its
//           ancestors), and pulls B up as the area mean, until a sweep changes the power by
//           less than threshold × the emitted power.
//   Passes  refine, solve, refine again with the solved B (links whose power grew are split
//           further), `passes` times; form factors already computed are kept.
// Point, spot, directional and goniometric lights enter as each leaf's first bounce
// (solver.h, directFirstBounce), recomputed on the leaves of each pass.
// The result is the leaves as an element mesh with their B, drawn like any solution (T-junctions
// where neighbours end at different levels: their vertices are averaged over the finer side only).
// Not built: clustering (Smits, Arvo & Greenberg 1994) — the root pairs are all linked, so the
// cost keeps an O(roots²) term; with roots at h·2^levels it is small against the links.
#pragma once
#include "solver.h"

namespace spectral::radiosity {

struct HierarchicalOptions {
  float finestEdge = 0.0f;   // h: a node splits only while its area is above h²/2
  double bfEpsilon = 2e-5;   // refinement threshold, over the emitted power
  int passes = 3;
  double threshold = 1e-3;   // the sweeps' stop: change of power over emitted power
  int maxIterations = 100000;
  FormFactorOptions formFactors;
};

// `roots` and `vis` (its visibility, the occluders) as solveScene builds them; returns the leaves
// and their solution (Solution::B per leaf side; ambient zero; energy and stats filled).
SolvedScene solveHierarchical(const Scene& scene, const ElementMesh& roots, const Visibility& vis, const HierarchicalOptions& opt);

}  // namespace spectral::radiosity
