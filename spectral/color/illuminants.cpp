// Named illuminants: the CIE tables, CIE daylight at any CCT, the ACES white, Planck.
//
// Sources and choices:
// - A, D65, F1–F12: the embedded CIE tables (cie_tables.cpp, from colord-data), ×100 to the scale
//   the CIE publishes them on (colord stores them divided by 100). A and D65 cover 300–830 nm.
//   F1–F12 are defined by the CIE only from 380 to 780 nm: zero outside, explicitly.
// - D50, D55: colord ships them only from 380 to 780 nm and rounded to one (D50) or two (D55)
//   decimals, while the CIE defines them from 300 to 830 nm. They are computed here from the
//   daylight basis exactly as the CIE computed its tables (CIE 015:2004 §3.1): at the nominal CCT
//   times 1.4388/1.4380 (the correction for the change of the radiation constant c2 from
//   1.4380·10⁻² to 1.4388·10⁻² m·K) with M1, M2 rounded to three decimals. The same recipe
//   reproduces the D65 table to 1e-3 (tests/color/daylight_test.cpp); D50 and D55 agree with the
//   colord tables to their printed digits.
// - D<nn> (two or three digits, e.g. D75, D93): the CIE's naming, the same recipe at nn·100 K.
//   D<CCT> (four or five digits, e.g. D6500) and daylight:<K>: CIE daylight at exactly that CCT with
//   unrounded M1, M2.
// - ACES: the white of the ACES encodings. Academy TB-2018-001 ("Derivation of the ACES white point
//   CIE chromaticity coordinates") derives x, y = 0.32168, 0.33767 from the CIE daylight spectrum at
//   6000 K; that spectrum (unrounded M1, M2) is used, and the test checks its chromaticity.
// - E: the equal-energy illuminant, constant 100 at every wavelength.
// - blackbody:<K>: Planck's law normalised to 100 at 560 nm.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <stdexcept>

#include "../core/text.h"
#include "cie_tables.h"
#include "colorimetry.h"

namespace spectral {

namespace {

// The CIE's correction of nominal daylight CCTs for the 1968 value of c2.
constexpr double kC2Ratio = 1.4388 / 1.4380;

Spectrum fromTable(const cie::IlluminantTable& t) {
  std::vector<float> lambda(static_cast<size_t>(t.count)), value(static_cast<size_t>(t.count));
  for (int i = 0; i < t.count; ++i) {
    lambda[static_cast<size_t>(i)] = static_cast<float>(t.firstNm + t.stepNm * i);
    value[static_cast<size_t>(i)] = static_cast<float>(100.0 * t.values[i]);
  }
  return Spectrum::table(std::move(lambda), std::move(value), /*zeroOutside=*/true);
}

const cie::IlluminantTable& table(std::string_view name) {
  for (int i = 0; i < cie::kIlluminantTableCount; ++i)
    if (name == cie::kIlluminantTables[i].name) return cie::kIlluminantTables[i];
  throw std::logic_error(fmt::format("no embedded CIE table for illuminant {}", name));
}

const std::vector<std::string>& fixedNames() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v{"A", "D50", "D55", "D65", "E"};
    for (int i = 1; i <= 12; ++i) v.push_back(fmt::format("F{}", i));
    v.push_back("ACES");
    return v;
  }();
  return n;
}

// The fixed illuminants, built once (keys in upper case).
const std::map<std::string, Spectrum>& fixedIlluminants() {
  static const std::map<std::string, Spectrum> m = [] {
    std::map<std::string, Spectrum> r;
    r["A"] = fromTable(table("A"));
    r["D65"] = fromTable(table("D65"));
    for (int i = 1; i <= 12; ++i) r[fmt::format("F{}", i)] = fromTable(table(fmt::format("F{}", i)));
    r["D50"] = daylight(5000.0 * kC2Ratio, DaylightRounding::CieTables);
    r["D55"] = daylight(5500.0 * kC2Ratio, DaylightRounding::CieTables);
    r["E"] = Spectrum::constant(100.0f);
    r["ACES"] = daylight(6000.0, DaylightRounding::Exact);
    return r;
  }();
  return m;
}

[[noreturn]] void unknown(std::string_view name, const std::string& why = {}) {
  std::vector<std::string> candidates = fixedNames();
  std::string hint;
  // A misspelt prefix ("daylihgt:5000") gets the whole corrected form.
  if (const size_t colon = name.find(':'); colon != std::string_view::npos) {
    const std::string prefix(name.substr(0, colon));
    const std::string h = suggestName(prefix, {"daylight", "blackbody"});
    if (!h.empty()) {
      const std::string fixed = editDistance(prefix, "daylight") <= editDistance(prefix, "blackbody") ? "daylight"
                                                                                                     : "blackbody";
      hint = fmt::format(" (did you mean '{}:{}'?)", fixed, name.substr(colon + 1));
    }
  } else {
    hint = suggestName(name, candidates);
  }
  throw std::invalid_argument(fmt::format(
      "unknown illuminant '{}'{}{}; known: {}, D<CCT> (e.g. D75, D6500), daylight:<K>, blackbody:<K>", name,
      why.empty() ? "" : ": " + why, hint, fmt::join(candidates, ", ")));
}

}  // namespace

std::vector<std::string> illuminantNames() { return fixedNames(); }

Spectrum illuminant(std::string_view name) {
  const std::string_view trimmed = trim(name);
  const std::string u = upper(trimmed);

  const auto& fixed = fixedIlluminants();
  if (const auto it = fixed.find(u); it != fixed.end()) return it->second;
  if (u == "ACES WHITE" || u == "ACES_WHITE") return fixed.at("ACES");

  double v = 0.0;
  if (u.rfind("DAYLIGHT:", 0) == 0) {
    if (!parseNumber(std::string_view(u).substr(9), v)) unknown(name, "expected daylight:<kelvin>");
    return daylight(v);
  }
  if (u.rfind("BLACKBODY:", 0) == 0) {
    if (!parseNumber(std::string_view(u).substr(10), v) || !(v > 0.0))
      unknown(name, "expected blackbody:<kelvin> with a positive temperature");
    const double at560 = planck(560.0, v);
    if (!(at560 > 0.0) || !std::isfinite(at560))
      throw std::invalid_argument(fmt::format("blackbody at {} K has no usable power at 560 nm", v));
    return Spectrum::blackbody(static_cast<float>(v)).scaled(static_cast<float>(100.0 / at560));
  }
  if (u.size() >= 3 && u[0] == 'D' && std::all_of(u.begin() + 1, u.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    parseNumber(std::string_view(u).substr(1), v);
    if (u.size() <= 4) return daylight(v * 100.0 * kC2Ratio, DaylightRounding::CieTables);  // D75, D93, D100
    return daylight(v);                                                                       // D6500
  }
  unknown(name);
}

int editDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment distance: insertions, deletions, substitutions and transpositions of
  // adjacent characters ("ACSE" → "ACES") each cost 1.
  const auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string suggestName(std::string_view name, const std::vector<std::string>& candidates) {
  const int limit = std::max(1, static_cast<int>(name.size()) / 3);
  int best = limit + 1;
  const std::string* pick = nullptr;
  for (const auto& c : candidates) {
    const int d = editDistance(name, c);
    if (d < best) {
      best = d;
      pick = &c;
    }
  }
  return pick ? fmt::format(" (did you mean '{}'?)", *pick) : std::string();
}

}  // namespace spectral
