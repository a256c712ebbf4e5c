// The radiosity solver's elements: the scene's surfaces as triangles of bounded size, each with
// its reflectance ρ(λ) and the exitance it emits, per wavelength bin (spectral_bins.h).
//   quad      an n₁ × n₂ grid of cells (n = ⌈|edge| / h⌉), two triangles per cell;
//   mesh, box, sphere, plane  the raster path's triangles (spectral/raster/tessellation.h: a
//             sphere's UV tessellation, a plane's part the camera sees), each cut uniformly into
//             n² triangles, n = ⌈longest edge of the shape's triangles / h⌉ (at most 256);
//   area light without a stand-in shape (physical_sources.h): its quad (as a quad) or its disc
//             (a 48-gon fan) as emitting elements of no reflectance that block nothing (an area
//             light has no geometry on the ray-traced path either).
// h, the largest element edge: render.radiosity.max_edge, or √(2·total area / elements) when
// `elements` is given (whichever is smaller; then corrected until the count is within 0.75–1.33 ×
// the target), or 1/8 of the longest patch edge when neither is.
// Vertices are shared where the tessellation shares them (and along the subdivision's edges), so
// a vertex's radiosity is the area-weighted mean of its elements' (Gouraud display).
// Sides: 0 is the front (the triangle's winding normal), 1 the back; box and sphere elements
// have the front only (their inside is never seen), every other element both.
// Units (FORMAT.md, "Physical units"): a material's `emission` is radiance L_e from the front,
// exitance π·L_e; an area light's M is exitance, from its front (both sides if two_sided), and
// replaces its stand-in shape's own emission (one source, never two).
// Zero-area triangles (after subdivision, relative to the scene's size) are dropped.
#pragma once
#include <Imath/ImathVec.h>

#include <array>
#include <vector>

#include "spectral/scene/scene.h"
#include "spectral_bins.h"

namespace spectral::radiosity {

struct Element {
  std::array<int, 3> v{};  // into ElementMesh::positions, counter-clockwise seen from the front
  Imath::V3f normal{0, 0, 1};  // unit, front side
  Imath::V3f centroid{0, 0, 0};
  float area = 0.0f;
  float diameter = 0.0f;  // longest edge
  int shape = -1;         // Scene::shapes index; −1: an area light's own element
  int light = -1;         // Scene::lights index of the area light it emits for, or −1
  int sides = 2;          // 1: front only
  bool occluder = true;   // blocks visibility rays
};

struct ElementMesh {
  std::vector<Imath::V3f> positions;
  std::vector<Element> elements;
  std::vector<BinSpectrum> rho;                   // per element: diffuse reflectance ρ (≤ 1)
  std::vector<std::array<BinSpectrum, 2>> emit;   // per element and side: emitted exitance
  float maxEdge = 0.0f;                           // h
  bool active(size_t e, int side) const { return side == 0 || elements[e].sides == 2; }
};

// Throws std::invalid_argument naming the scene and setting when the elements would exceed
// kMaxElements, and SceneError (checkPhysicalMaterials) for a k_d above 1.
inline constexpr size_t kMaxElements = 2000000;
ElementMesh buildElements(const Scene& scene, const RadiositySettings& settings);

// Every material of a drawn shape must have k_d(λ) ≤ 1 at every wavelength (a diffuse
// reflectance): else a SceneError at the material's kd key in the scene file (line and column
// when the file can be read again), naming the material.
void checkPhysicalMaterials(const Scene& scene);

}  // namespace spectral::radiosity
