// What a scene uses (models, lights, effects) and therefore what the renderer skips, for
// `spectral info` and for the renderer itself.
//
// The skips (each can be turned off with SkipOptions to measure it; RayCounters counts them):
//  - shadow rays: a light sample gets none where it cannot reach the point (direct_lighting.h:
//    outside a spot's cone, outside a goniometric table's range, behind the surface, behind a
//    one-sided area light, a whole area light below the tangent plane, or f(r)·s·max I(λ) below
//    render.light_cutoff);
//  - fog: no fog blend without a fog block, or with k_min = k_max = 1 (k ≡ 1 changes nothing);
//  - wavelengths: the scene is shaded at one wavelength instead of N when it is spectrally
//    separable, and the result is scaled by the emission's shape S(λ) at each of the N
//    wavelengths. The rule (exact, no approximation): every reflectance-like spectrum (k_a, k_d,
//    k_s, checker colours, n and k of every IOR) is constant over 360–830 nm, no image texture
//    is used, and every emitted spectrum (light I, E_a, M and OpenGL colours, material emission,
//    fog colour) is zero or c·S(λ) for one common S. Then radiance is linear in the emission with
//    λ-independent weights, so L(λ) = L₁·S(λ) with L₁ the radiance of the scene in which each
//    emitted spectrum is replaced by its constant c. A spectrum counts as constant (or as c·S)
//    when its values at every nanometre of 360–830 nm agree with that to 1e-6 of its peak.
//    The film then takes each sample's exact colour L₁·∫S·cmf dλ (CmfLookup::integral) instead
//    of the N-wavelength estimate, so a separable scene has no colour noise at all.
//    Scenes with smooth but non-constant reflectances keep all N wavelengths: no approximate
//    reduction (e.g. by a bound on total variation) is made, as it would bias the colour.
//  - wavelengths, per surface: in a scene of the local algorithm where light passes through no
//    surface, a pixel sample's radiance comes from the one surface its camera ray meets; so it
//    does under Whitted's and Hall's models where that surface neither reflects (k_s = 0) nor
//    transmits (the tree ends there, its shadow rays see or do not see the light). When all
//    emission is c·S(λ) (the rule above) and that surface's material has only constant
//    reflectances, the sample is L₁·S(λ) exactly as in a separable scene, and is shaded at one
//    wavelength with its exact colour; samples on other materials keep all N. (The colour noise
//    of a grey floor under D65 beside a coloured object goes; surfaceReduction.) Fog is linear
//    in its colour with a weight that does not depend on λ, so it is blended into that exact
//    colour whatever its colour's spectrum; camera rays that meet nothing are exact too.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "../core/spectrum.h"
#include "../scene/scene.h"

namespace spectral {

struct SceneAnalysis {
  std::vector<std::string> models;  // "phong ×2", ...
  std::vector<std::string> lights;  // "point ×1", ...
  int directLights = 0;             // lights with a direction (shadow rays)
  int areaSamples = 0;              // Σ samples per point over area lights
  bool fog = false, fogActive = false;
  int imageTextures = 0, checkers = 0;
  bool separable = false;
  std::string separableShape;  // S(λ) when separable
  std::string notSeparable;    // why not, when not
  std::vector<std::string> uses;   // lines: what the scene uses
  std::vector<std::string> skips;  // lines: what the renderer therefore skips (or does not)
};

SceneAnalysis analyseScene(const Scene& scene);

// The text `spectral info` prints.
std::string formatAnalysis(const Scene& scene, const SceneAnalysis& a);

// The spectral reduction of a separable scene (see above): S(λ), and the scene with every
// emitted spectrum replaced by its constant c and every constant-valued spectrum by a constant.
// nullopt (with the reason in *whyNot) when the scene is not separable.
struct SpectralReduction {
  Spectrum shape;
  Scene scene;
};
std::optional<SpectralReduction> spectralReduction(const Scene& scene, std::string* whyNot = nullptr);

// The per-surface reduction (see above): S(λ), the scene with every emitted spectrum replaced by
// its constant and the materials with constant reflectances made constants, and which shapes
// have such a material (under Whitted and Hall: such a material with k_s = 0 and no k_t).
// nullopt (the reason in *whyNot) for other algorithms, transmitting scenes of the local
// algorithm, emission that is not c·S(λ), or no such material.
struct SurfaceReduction {
  Spectrum shape;
  Scene scene;
  std::vector<char> flatShape;             // by Scene::shapes index: 1 when its material reduces
  std::vector<std::string> flatMaterials;  // their names
  // The scene's fog, taken out of `scene` (its colour need not be c·S(λ)): such a sample is
  // k·L₁·S(λ) + (1 − k)·I_N(λ), k the fog weight at the hit's distance, and its exact colour
  // k·L₁·∫S·cmf + (1 − k)·∫I_N·cmf. A camera ray that meets nothing is (1 − k_min)·I_N(λ).
  std::optional<Fog> fog;
};
std::optional<SurfaceReduction> surfaceReduction(const Scene& scene, std::string* whyNot = nullptr);

}  // namespace spectral
