// The parsers of the scene file's parts (lights, materials, textures, fog, indices of
// refraction), each in its own file outside the loader's Builder (internal to the scene layer:
// brings in nlohmann/json.hpp through json_reader.h). Every error is a JsonPathError.
#pragma once
#include <string>
#include <vector>

#include "json_reader.h"
#include "scene.h"
#include "spectrum_json.h"

namespace spectral {

// What every part parser needs: the spectrum parser (named spectra, RGB lift) and the folder
// that relative file paths ("ies", "texture") start from.
struct PartContext {
  SpectrumParser& spectra;
  std::string baseDir;
};

// A light of any type (FORMAT.md, "Lights"); index names it "lights[i]" by default.
Light parseLight(const Json& j, const std::string& pointer, size_t index, PartContext& ctx);

// A material (FORMAT.md, "Materials"): the keys of every group in materialKeyGroups().
Material parseMaterial(const Json& j, const std::string& pointer, std::string name, PartContext& ctx);

// A k_a or k_d value: a spectrum, {"texture": ...} or {"checker": ...}. Sets `value` (a textured
// coefficient gets its mean) and `texture` (null for a plain spectrum).
void parseTexturedCoefficient(const Json& j, const std::string& pointer, PartContext& ctx, Spectrum& value,
                              std::shared_ptr<const SurfaceTexture>& texture);

// The top-level "fog" block (FORMAT.md, "Fog").
Fog parseFog(const Json& j, const std::string& pointer, PartContext& ctx);

// An index of refraction: a number, an IOR spec string (spectral/color/ior_catalog.h: a name
// such as "N-BK7" or "gold", "cauchy:…", "sellmeier:…", "conductor:n,k", ...).
Ior parseIorValue(const Json& j, const std::string& pointer);

}  // namespace spectral
