// The physical algorithms ("path"; "radiosity" once it exists) against POV-Ray's radiosity
// (FORMAT.md, "Physical units"). The conversion of units:
// - POV-Ray's direct light on a diffuse finish is diffuse·I·cos θ (with fade_power 2: /r²), the
//   lecture's k_d·E without the 1/π of a physical Lambertian surface (ρ·E/π). Its light sources
//   are therefore given 1/π of their intensity, so that its direct light is physical.
// - Its radiosity gather (Ward's irradiance caching) sends `count` rays over the hemisphere with
//   a cosine-weighted distribution and takes the mean of the radiance they see: that mean is
//   (1/π)·∫L·cos θ dω = E/π, multiplied by diffuse·pigment, which is already ρ·E/π. It is not
//   scaled (brightness 1).
// - Emission (finish emission) is radiance as seen, as ours: unscaled.
// - Ambient light is not a physical source: removed (ambient_light 0, k_a 0).
// - An area light's stand-in shape (scene/physical_sources.h) keeps its emission for the camera
//   but gets no_radiosity, so that the gather does not count the lamp a second time beside the
//   area light's lightlets.
#pragma once
#include <vector>

#include "fidelity.h"
#include "pov_translate.h"
#include "spectral/scene/scene.h"

namespace spectral::compare {

// Whether the algorithm is one of the physical ones ("path", "radiosity").
bool isPhysicalAlgorithm(spectral::GlobalAlgorithm a);

// The scene as POV-Ray must see it for a physical comparison (above).
spectral::Scene povPhysicalScene(const spectral::Scene& scene);

// Per shape: whether it gets no_radiosity (area-light stand-ins); fidelity rows for the conversion.
std::vector<bool> povPhysicalNoRadiosity(const spectral::Scene& scene, FidelityTable& fid);

// The radiosity settings measured to make POV-Ray's result stable on the Cornell box
// (refscenes/README.md, "Physical scenes"), recursion_limit from the scene's max_depth.
PovRadiosity convergedPovRadiosity(const spectral::Scene& scene);

}  // namespace spectral::compare
