// The ray-traced final gather of a radiosity solution (render.radiosity.display "gather"; the
// second pass of two-pass methods, e.g. Reichert 1992, Lischinski et al. 1993): the renderer's
// camera rays hit the solution's own triangles (the drawn elements in an EmbreeScene of one
// mesh), and at the hit x, seen from side s with normal n,
//   L(x) = L_e(x) + (ρ(x)/π)·[ Σ_e ∫_{A_e} L_e(y)·cos θ_x·cos θ_y / r² dA_y  +  ∫_Ω L_r(y)·cos θ_x dω ]
// the first term (direct light) by next-event estimation on the emitting elements — per gather
// ray one emitter side chosen by its power, a point uniform on it, an Embree shadow ray, combined
// with the gather rays that land on an emitter by the power heuristic (Veach 1997; without it the
// area sampling of emitters next to x, as in a furnace, has unbounded variance) — the
// second (indirect) by `gather_rays` cosine-weighted rays, L_r(y) the solution's reflected
// radiance where they land (the vertex radiances interpolated by the hit's barycentrics, less
// the element's own emission), and the point, spot, directional and goniometric lights'
// irradiance at x with a shadow ray each (point_lights.h; in the solution they are the first
// bounce, so here they are the direct term). ρ, L_e and L_r are the solver's bin values (spectral_bins.h) read
// at each of the ray's wavelengths. Shadows, the lamp's fall-off and the light across an element
// are then computed per pixel sample, not interpolated from its vertices; the indirect light is
// the solution's. Units as the solver's (FORMAT.md, "Physical units").
#pragma once
#include <memory>

#include "solution_file.h"
#include "spectral/render/integrator.h"

namespace spectral::radiosity {

// The integrators of the gather for the solved `mesh` of `scene`, drawn as `display` (its
// vertices, triangles with their elements, and vertex radiances: displaySolution of the same mesh
// and its solution). The scene must outlive them (its lights are read). Throws
// std::invalid_argument when there is nothing to draw or `display` has no elementOf.
std::shared_ptr<const IntegratorSource> finalGather(const Scene& scene, const ElementMesh& mesh, const DisplaySolution& display,
                                                    int gatherRays);

}  // namespace spectral::radiosity
