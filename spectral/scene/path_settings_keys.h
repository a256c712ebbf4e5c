// The render block's "path" key (path_settings.h), read by parseAlgorithmRenderKeys. Internal
// to the scene layer.
#pragma once
#include "json_reader.h"
#include "scene.h"

namespace spectral {

// Reads render.path (r is the render block) into rs.path, and applies the reference preset's
// spp, max_depth and wavelengths where the block does not give them (JsonPathError on bad values).
void parsePathRenderKeys(const ObjectReader& r, RenderSettings& rs);

}  // namespace spectral
