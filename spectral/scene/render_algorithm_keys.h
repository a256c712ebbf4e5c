// The render block's keys of the algorithm (local, Whitted, Hall; flat, Gouraud, Phong) and of
// antialiasing (FORMAT.md, "render"): algorithm, threshold, filter, dispersion, and the scan-line
// path's tessellation and interpolation (raster_settings.h). Internal to the scene layer (brings in json_reader.h).
#pragma once
#include "json_reader.h"
#include "scene.h"

namespace spectral {

// The keys parseAlgorithmRenderKeys reads, for the render block's list of allowed keys.
inline const std::vector<std::string>& algorithmRenderKeys() {
  static const std::vector<std::string> k{"algorithm", "threshold", "filter", "dispersion", "tessellation", "interpolation", "path", "radiosity"};
  return k;
}

// Reads those keys from the render block r into rs (JsonPathError on bad values).
void parseAlgorithmRenderKeys(const ObjectReader& r, RenderSettings& rs);

}  // namespace spectral
