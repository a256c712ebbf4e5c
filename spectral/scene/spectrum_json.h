// The spectrum forms of the scene file (FORMAT.md, "Spectra"): a number, {"illuminant": ...},
// {"blackbody": K}, {"daylight": K}, {"rgb": [r, g, b]}, {"samples": [[nm, v], ...]},
// {"file": "x.csv"}, the name of an entry in "spectra" (or {"spectrum": name}), each with an
// optional "scale".
#pragma once
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../color/rgb_to_spectrum.h"
#include "../core/spectrum.h"

namespace spectral {

// How many named spectra one reference may go through ("a" → "b" → ...): each costs a level of
// recursion, so a chain built by a program must end in an error, not in a stack overflow.
inline constexpr size_t kMaxSpectrumReferenceDepth = 64;

// Parses spectrum values, resolving names against the scene's "spectra" section. A named entry
// is parsed at each use with that use's RGB lift (reflectance for surface coefficients,
// illuminant for lights) unless it says "lift" itself. Errors throw JsonPathError.
class SpectrumParser {
 public:
  // baseDir: the folder relative "file" paths start from. spectra: the "spectra" object, or null.
  SpectrumParser(std::string baseDir, const nlohmann::ordered_json* spectra, std::string spectraPointer = "/spectra");

  // `rgbKind` is how an "rgb" form without "lift" is lifted at this use.
  Spectrum parse(const nlohmann::ordered_json& j, const std::string& pointer, RgbSpectrumKind rgbKind);

  // Every entry of "spectra", each as parsed at its first use (or with the unbounded lift when
  // nothing uses it), so that unused entries are validated too.
  std::map<std::string, Spectrum> allNamed();

  std::vector<std::string> names() const;

 private:
  Spectrum named(const std::string& name, const std::string& pointer, RgbSpectrumKind kind);
  Spectrum parseObject(const nlohmann::ordered_json& j, const std::string& pointer, RgbSpectrumKind kind);

  std::string baseDir_;
  const nlohmann::ordered_json* spectra_;
  std::string spectraPointer_;
  std::map<std::pair<std::string, int>, Spectrum> cache_;
  std::map<std::string, Spectrum> firstUse_;
  std::vector<std::string> resolving_;  // names being resolved, to find cycles
};

}  // namespace spectral
