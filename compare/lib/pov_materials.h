// A material as POV-Ray texture, finish and interior for one object, with the fidelity of each
// part: reflectances and highlights by local model, the global models' reflection (Whitted:
// k_s; Hall: k_s·R_f, `fresnel`), transmission (pigment transmit) and media (interior ior,
// dispersion, Beer absorption as fade_power ≥ 1000), transparency modes, checker textures.
#pragma once
#include <string>

#include <vector>

#include "fidelity.h"
#include "pov_translate.h"
#include "spectral/color/rgb_colorspace.h"
#include "spectral/scene/scene.h"

namespace spectral::compare {

struct PovLook {
  std::string texture;   // texture { … }
  std::string interior;  // interior { … }, or empty
  // The object lets light through in POV-Ray. Our shadow rays stop at every surface, POV-Ray's
  // pass transparent ones; such an object gets `no_shadow` and an opaque twin that casts the
  // shadow but is neither seen nor reflected (`no_image no_reflection`).
  bool transparent = false;
  bool uvMapped = false;  // the texture reads the shape's (u, v): it needs uv_vectors
};

// Whether the translation gives material m a refracting interior (a transmitting material of a
// global algorithm that is not one of the transparency modes): only then does its dispersion
// reach POV-Ray (dispersion bends refracted rays alone).
bool povRefracts(const spectral::Material& m, spectral::GlobalAlgorithm algo);

// Image textures become EXR files in `images` (one per material, shared by its shapes).
// dispersionSamples: POV-Ray's bands for a dispersive interior; 0: max(7, 2·render.wavelengths).
PovLook povLook(const spectral::Material& m, const spectral::Shape& shape, const spectral::Scene& scene,
                const spectral::RgbColorSpace& cs, FidelityTable& fid, std::vector<PovImage>& images,
                int dispersionSamples = 0);

// Shared with the OpenGL translation (gl_materials.cpp): the normal-incidence Fresnel
// reflectance of the material's interface from air, and the (N·H)^e exponent that fits a
// microfacet distribution near its peak.
spectral::Spectrum normalFresnelSpectrum(const spectral::Material& m);
double microfacetExponent(const spectral::BlinnModel& m);

// The texture of the opaque shadow twin (see PovLook::transparent).
std::string povShadowTwinModifiers();

}  // namespace spectral::compare
