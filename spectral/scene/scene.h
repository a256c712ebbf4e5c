// The in-memory scene: what a scene file describes, after parsing and validation.
// Everything λ-dependent is a Spectrum; geometry is in world space (transforms applied).
#pragma once
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../color/colorimetry.h"
#include "../color/ior.h"
#include "../core/spectrum.h"
#include "../core/wavelengths.h"
#include "../models/lights/light.h"
#include "../models/local/local_model.h"
#include "comparison_settings.h"
#include "global_settings.h"
#include "material_optics.h"
#include "path_settings.h"
#include "radiosity_settings.h"
#include "raster_settings.h"
#include "surface_texture.h"

namespace spectral {

using Vec3 = Imath::V3f;

struct Camera {
  Vec3 position{0, 0, -5}, lookAt{0, 0, 0}, up{0, 1, 0};
  float fovDeg = 40.0f;  // full vertical field of view
  int width = 320, height = 240;
};

struct Material {
  std::string name;
  LocalModel model = PhongModel{};  // its own parameters with it (models/local/local_model.h)
  Spectrum ka = Spectrum::constant(0.0f);  // ambient reflectance k_a(λ)
  Spectrum kd = Spectrum::constant(0.0f);  // diffuse reflectance k_d(λ)
  Spectrum ks = Spectrum::constant(0.0f);  // specular coefficient k_s(λ)
  float m = 1.0f;                          // specular exponent
  Spectrum emission = Spectrum::constant(0.0f);
  // k_a / k_d varying over the surface; when set they replace ka / kd, which then hold the
  // texture's mean for whatever needs one spectrum (exporters, `info`).
  std::shared_ptr<const SurfaceTexture> kaTexture, kdTexture;
  // The interface's index of refraction n(λ) (dielectric) or n(λ) + ik(λ) (conductor, "metal"):
  // the Fresnel term F of `blinn`; the global models refract with it too.
  Ior ior;
  bool hasIor = false;  // whether the scene gave one
  // Transmission, interior medium, transparency (material_optics.h).
  MaterialOptics optics;
};

enum class ShapeType { Sphere, Plane, Quad, Mesh };

struct Shape {
  ShapeType type = ShapeType::Sphere;
  // The type as written in the file: a sphere under a non-uniform transform has type Mesh (its
  // tessellation, in world space) but sourceType Sphere, and then center/radius keep the
  // object-space sphere that `transform` maps to the world (for exporters such as POV-Ray's).
  ShapeType sourceType = ShapeType::Sphere;
  int material = 0;  // index into Scene::materials
  std::string name;  // from the scene file, or "objects[i]"
  // Sphere (world space; a sphere under a non-uniform transform becomes a mesh)
  Vec3 center{0, 0, 0};
  float radius = 1.0f;
  // Plane: a point and the unit normal
  Vec3 point{0, 0, 0}, normal{0, 1, 0};
  // Quad: corner + two edges (counter-clockwise seen from the front)
  Vec3 corner{0, 0, 0}, edge1{1, 0, 0}, edge2{0, 0, 1};
  // Mesh: world-space triangles; optional per-vertex normals and texture coordinates
  std::vector<Vec3> positions, normals;
  std::vector<Imath::V2f> uvs;
  std::vector<std::array<int, 3>> triangles;
  // A "box" of the file: its object-space corners (min, max); the shape is its 12-triangle mesh
  // in world space, and `transform` maps these corners to it (for exporters such as POV-Ray's).
  std::optional<std::array<Vec3, 2>> box;
  // Object to world, as given (already applied to the fields above). Imath's row-vector
  // convention: world = object * transform (translation in transform[3][0..2]).
  Imath::M44f transform;
};

struct RenderSettings {
  int wavelengths = 8;  // N: 4, 8 or 16
  int spp = 16;
  unsigned seed = 1;
  WavelengthSampling sampling = WavelengthSampling::Visible;
  int maxDepth = 5;
  std::string colorSpace = "lin_rec709";  // working space of the linear EXR
  Observer observer = Observer::CIE1931_2deg;
  // The scene's adaptation white: when set, colours are adapted from it to the working space's
  // white with `adaptation` (unset: no adaptation, the scene is taken as seen under that white).
  std::optional<Spectrum> white;
  AdaptationMethod adaptation = AdaptationMethod::Bradford;
  // A light whose incidence at a point, f(r)·s·max_λ I(λ), is below this gets no shadow ray
  // there (scene_analysis.h); 0: only lights that cannot reach the point at all are skipped.
  float lightCutoff = 0.0f;
  // Global models and antialiasing (global_settings.h).
  GlobalAlgorithm algorithm = GlobalAlgorithm::Local;  // "local" | "whitted" | "hall"
  float threshold = kDefaultPathThreshold;              // adaptive termination of the ray tree
  PixelFilterSpec filter;                               // reconstruction filter (box 0.5 default)
  DispersionMode dispersion = DispersionMode::Split;    // "split" | "hero" at dispersive refractions
  RasterSettings raster;  // the scan-line path: tessellation, interpolation (raster_settings.h)
  PathSettings path;      // "path": preset, Russian roulette (path_settings.h)
  RadiositySettings radiosity;  // "radiosity": elements, threshold, solver (radiosity_settings.h)
};

// Fog / depth cueing (spectral/models/README.md, "Fog"): I = k·I_o + (1 − k)·I_N, k = k_max up to
// the near distance, k_min from the far distance on, linear in between (OpenGL's GL_LINEAR).
struct Fog {
  Spectrum color = Spectrum::constant(0.0f);  // I_N(λ)
  float nearDistance = 0.0f, farDistance = 1.0f;
  float kMin = 0.0f, kMax = 1.0f;
};

struct Scene {
  std::string path;  // file it came from, for messages
  Camera camera;
  std::vector<Material> materials;
  std::vector<Light> lights;
  std::vector<Shape> shapes;
  RenderSettings render;
  std::optional<Fog> fog;
  std::map<std::string, Spectrum> spectra;  // named spectra from "spectra"
  // The "compare" block: agreement limits and render settings for the compare tool.
  std::optional<ComparisonSettings> comparison;
  std::string description;  // the file's optional "description"
};

}  // namespace spectral
