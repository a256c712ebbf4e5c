// The light sources of the physical algorithms (radiosity and the path tracer: FORMAT.md,
// "Physical units"): emitting surfaces and area lights, each counted once.
//
// A material's `emission` is the radiance L_e(λ) a surface sends from its front side. An area
// light of exitance M(λ) sends the radiance M/π. FORMAT.md tells users to add an emitting quad
// where an area light is, for the camera to see (the Cornell box's lamp panel): such a quad is the
// light's *stand-in*, and the physical algorithms take the two as one source — the quad's patches
// or hits, emitting the area light's M/π, on the light's side(s). Ambient lights have no place in
// a physical light transport and are left out; point, spot, directional and goniometric lights
// have no area: they reach a surface directly (its first bounce) and are then reflected like any
// other light.
#pragma once
#include <vector>

#include "scene.h"

namespace spectral {

// For each light of scene.lights: the index of the shape that stands in for it, or −1. A shape
// stands in for a quad area light when it is a quad (or a two-triangle mesh) whose four corners
// are the light's four corners, in any order, within 1e-4 of the light's diagonal. Disc lights
// and every other type have none.
std::vector<int> areaLightStandIns(const Scene& scene);

}  // namespace spectral
