// Spectrum spec strings: the command line's way of writing any spectrum the scene file accepts.
#include "spectrum_spec.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "../core/text.h"
#include "colorimetry.h"
#include "spectrum_csv.h"

namespace spectral {

namespace {

constexpr const char* kForms =
    "a number (constant), an illuminant name (A, D50, D55, D65, E, F1–F12, ACES, D<CCT>), "
    "blackbody:<K>, daylight:<K>, rgb:r,g,b (linear Rec.709; rgb(acescg):r,g,b for ACEScg), "
    "samples:<nm>=<v>,<nm>=<v>,… or the path of a CSV file (path#column picks a column by number or "
    "header name); any of them may end in *<scale>";

double requireNumber(std::string_view s, std::string_view spec, std::string_view what) {
  double v = 0.0;
  if (!parseNumber(trim(s), v))
    throw std::invalid_argument(fmt::format("spectrum '{}': expected {}, found '{}'", spec, what, trim(s)));
  return v;
}

// Spectra are reflectances, transmittances or emission, never negative (as in the scene file).
double requireNonNegative(std::string_view s, std::string_view spec, std::string_view what) {
  const double v = requireNumber(s, spec, what);
  if (v < 0.0)
    throw std::invalid_argument(fmt::format("spectrum '{}': expected {} ≥ 0, found {} (a spectrum cannot be negative)",
                                            spec, what, trim(s)));
  return v;
}

Spectrum parseRgb(std::string_view spec, std::string_view space, std::string_view body, RgbSpectrumKind kind) {
  const RgbColorSpace& cs = colorSpace(space.empty() ? std::string_view("lin_rec709") : space);
  const auto parts = split(body, ',');
  if (parts.size() != 3)
    throw std::invalid_argument(
        fmt::format("spectrum '{}': expected three comma-separated numbers after 'rgb:', found {}", spec, parts.size()));
  Imath::V3d rgb;
  for (int i = 0; i < 3; ++i) rgb[i] = requireNonNegative(parts[static_cast<size_t>(i)], spec, "an rgb component");
  return rgbToSpectrum(rgb, kind, cs);
}

Spectrum parseSamples(std::string_view spec, std::string_view body, bool zeroOutside) {
  std::vector<float> lambda, value;
  for (std::string_view entry : split(body, ',')) {
    const size_t eq = entry.find('=');
    if (eq == std::string_view::npos)
      throw std::invalid_argument(
          fmt::format("spectrum '{}': expected <nm>=<value> in 'samples:', found '{}'", spec, trim(entry)));
    const double l = requireNumber(entry.substr(0, eq), spec, "a wavelength in nm");
    const double v = requireNonNegative(entry.substr(eq + 1), spec, "a value");
    if (!(l > 0.0)) throw std::invalid_argument(fmt::format("spectrum '{}': wavelengths must be positive", spec));
    lambda.push_back(static_cast<float>(l));
    value.push_back(static_cast<float>(v));
  }
  try {
    return Spectrum::table(std::move(lambda), std::move(value), zeroOutside);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("spectrum '{}': {}", spec, e.what()));
  }
}

Spectrum parseFile(std::string_view path, bool zeroOutside) {
  std::string p(path);
  std::string column;
  if (const size_t hash = p.rfind('#'); hash != std::string::npos && !std::filesystem::exists(p)) {
    column = p.substr(hash + 1);
    p.resize(hash);
  }
  if (column.empty()) return readSpectrumCsv(p, 1, zeroOutside);
  double c = 0.0;
  if (parseNumber(trim(column), c) && c == std::floor(c) && c >= 1.0 && c < 1e6)
    return readSpectrumCsv(p, static_cast<int>(c), zeroOutside);
  return readSpectrumCsvColumn(p, column, zeroOutside);
}

bool looksLikePath(std::string_view s) {
  if (s.find('/') != std::string_view::npos) return true;
  const std::string l = lower(s);
  for (const char* ext : {".csv", ".txt", ".tsv", ".dat", ".spd"}) {
    const std::string e(ext);
    if (l.size() > e.size() && l.compare(l.size() - e.size(), e.size(), e) == 0) return true;
    if (l.find(e + "#") != std::string::npos) return true;
  }
  return false;
}

Spectrum parseBase(std::string_view spec, std::string_view s, RgbSpectrumKind rgbKind) {
  const bool emissive = rgbKind == RgbSpectrumKind::Illuminant;
  double v = 0.0;
  if (parseNumber(trim(s), v)) return Spectrum::constant(static_cast<float>(requireNonNegative(s, spec, "a constant")));

  const size_t colon = s.find(':');
  if (colon != std::string_view::npos) {
    const std::string prefix = lower(trim(s.substr(0, colon)));
    const std::string_view body = trim(s.substr(colon + 1));
    if (prefix == "blackbody") {
      const double t = requireNumber(body, spec, "a temperature in kelvin after 'blackbody:'");
      return Spectrum::blackbody(static_cast<float>(t));
    }
    if (prefix == "daylight") return daylight(requireNumber(body, spec, "a CCT in kelvin after 'daylight:'"));
    if (prefix == "rgb") return parseRgb(spec, "", body, rgbKind);
    if (prefix.rfind("rgb(", 0) == 0 && prefix.back() == ')')
      return parseRgb(spec, std::string_view(prefix).substr(4, prefix.size() - 5), body, rgbKind);
    if (prefix == "samples") return parseSamples(spec, body, emissive);
    if (prefix == "illuminant") return illuminant(body);
    if (prefix == "file") return parseFile(body, emissive);
  }

  // An illuminant name (matched case-insensitively by illuminant()).
  std::string illuminantError;
  try {
    return illuminant(s);
  } catch (const std::invalid_argument& e) {
    illuminantError = e.what();
  }
  std::error_code ec;
  if (std::filesystem::exists(std::string(s), ec) || looksLikePath(s)) return parseFile(s, emissive);
  // A name of the illuminant family that is out of range (D39: below 4000 K) says so.
  if (illuminantError.rfind("unknown illuminant", 0) != 0) throw std::invalid_argument(illuminantError);

  // Nothing fits: suggest the nearest known form.
  std::vector<std::string> candidates = illuminantNames();
  std::string hint;
  if (colon != std::string_view::npos) {
    const std::string prefix(trim(s.substr(0, colon)));
    const std::vector<std::string> prefixes{"blackbody", "daylight", "rgb", "samples", "illuminant", "file"};
    int best = 1 << 30;
    std::string pick;
    for (const auto& p : prefixes)
      if (const int d = editDistance(prefix, p); d < best) {
        best = d;
        pick = p;
      }
    if (best <= std::max<int>(1, static_cast<int>(prefix.size()) / 3))
      hint = fmt::format(" (did you mean '{}:{}'?)", pick, trim(s.substr(colon + 1)));
  } else {
    hint = suggestName(s, candidates);
  }
  throw std::invalid_argument(fmt::format("unknown spectrum '{}'{}: expected {}", spec, hint, kForms));
}

}  // namespace

Spectrum parseSpectrumSpec(std::string_view spec, RgbSpectrumKind rgbKind) {
  const std::string_view s = trim(spec);
  if (s.empty()) throw std::invalid_argument(fmt::format("empty spectrum: expected {}", kForms));
  // A trailing *<scale>, unless the whole string names an existing file.
  const size_t star = s.rfind('*');
  std::error_code ec;
  if (star != std::string_view::npos && !std::filesystem::exists(std::string(s), ec)) {
    const double scale = requireNonNegative(s.substr(star + 1), spec, "a scale factor after '*'");
    const std::string_view base = trim(s.substr(0, star));
    if (base.empty()) throw std::invalid_argument(fmt::format("spectrum '{}': nothing before '*'", spec));
    return parseBase(spec, base, rgbKind).scaled(static_cast<float>(scale));
  }
  return parseBase(spec, s, rgbKind);
}

}  // namespace spectral
