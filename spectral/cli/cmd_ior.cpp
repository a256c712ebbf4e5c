// `spectral ior MATERIAL --wavelength NM [--json]`: the index of refraction n (and the extinction
// coefficient k of conductors) of a named material or an IOR form at one wavelength.
//
// MATERIAL is any form parseIorSpec accepts (spectral/color/ior_catalog.h): a name (N-BK7, bk7,
// N-SF11, fused_silica, water, diamond, air, air_lecture, vacuum, gold, silver, copper,
// aluminium, ...) or constant:N, cauchy:A,B[,C], sellmeier:B1,C1[,...], pov:IOR,DISPERSION,
// table:L1:N1,..., conductor:N,K, or a bare number.
// A wavelength outside the model's valid range is a warning on stderr (the formula is
// extrapolated, a table holds its end value) and the value is still printed, exit 0; JSON then
// has "in_range": false and the warning text. A wavelength where the formula has no real index
// (at or beyond a Sellmeier pole) is an error, exit 1. Unknown materials: error, exit 1, with the
// known names and a suggestion. A wavelength outside 1–100000 nm (vacuum ultraviolet to far
// infrared; no model here means anything beyond): error, exit 2 (usage).
// The valid range printed is the model's stated one, cut to where n is real: a formula with a pole
// (sellmeier:1,2 has one at √2 µm) is real only on parts of it, and those parts are listed.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "spectral/color/ior_catalog.h"

namespace spectral::cli {
namespace {

struct IorOptions {
  std::string material;
  double wavelength = 0.0;
  bool json = false;
};

// The wavelengths the command takes: beyond them no model of the catalogue means anything, and a
// typo (1e39) is a usage error rather than an extrapolation.
constexpr double kMinNm = 1.0, kMaxNm = 100000.0;

bool realAt(const Ior& ior, double nm) {
  const double n = ior.n(nm);
  return std::isfinite(n) && n > 0.0;
}

using Intervals = std::vector<std::pair<double, double>>;

// The parts of the model's stated range, within kMinNm–kMaxNm, where n is real (finite, > 0):
// n sampled at 4000 wavelengths evenly spaced in log λ (0.29 % apart), each change between real
// and not real then bisected to 1e-12 relative; a part narrower than one step may be missed.
Intervals realIntervals(const Ior& ior) {
  const double lo = std::max(kMinNm, ior.validMinNm()), hi = std::min(kMaxNm, ior.validMaxNm());
  Intervals out;
  if (!(lo <= hi)) return out;
  const int steps = 4000;
  auto at = [&](int i) { return i == steps ? hi : lo * std::pow(hi / lo, static_cast<double>(i) / steps); };
  auto edge = [&](double a, double b) {  // realAt(a) != realAt(b): the wavelength where it changes
    const bool ra = realAt(ior, a);
    for (int it = 0; it < 200 && b - a > 1e-12 * b; ++it) {
      const double m = std::sqrt(a * b);
      (realAt(ior, m) == ra ? a : b) = m;
    }
    return ra ? a : b;  // the real side
  };
  bool inside = realAt(ior, lo);
  double start = lo;
  for (int i = 1; i <= steps; ++i) {
    const double a = at(i - 1), b = at(i);
    if (realAt(ior, b) == inside) continue;
    const double e = edge(a, b);
    if (inside) out.emplace_back(start, e);
    else start = e;
    inside = !inside;
  }
  if (inside) out.emplace_back(start, hi);
  return out;
}

std::string rangeText(const Ior& ior, const Intervals& real) {
  const double lo = std::max(kMinNm, ior.validMinNm()), hi = std::min(kMaxNm, ior.validMaxNm());
  if (real.size() == 1 && real[0].first == lo && real[0].second == hi) {  // real over all of it
    if (std::isinf(ior.validMaxNm())) return fmt::format("≥ {:g} nm", ior.validMinNm());
    return fmt::format("{:g}–{:g} nm", ior.validMinNm(), ior.validMaxNm());
  }
  if (real.empty()) return fmt::format("none: n is not real anywhere in {:g}–{:g} nm", lo, hi);
  std::string parts;
  for (const auto& [a, b] : real) parts += fmt::format("{}{:g}–{:g} nm", parts.empty() ? "" : ", ", a, b);
  return parts + " (where n is real; the formula has a pole or n² ≤ 0 elsewhere)";
}

int runIor(const IorOptions& o) {
  if (!std::isfinite(o.wavelength) || !(o.wavelength >= kMinNm && o.wavelength <= kMaxNm)) {
    fmt::print(stderr, "spectral: error: --wavelength must be from {:g} to {:g} nm (vacuum ultraviolet to far infrared), got {:g}\n",
               kMinNm, kMaxNm, o.wavelength);
    return 2;
  }
  const Ior ior = parseIorSpec(o.material);
  const Intervals real = realIntervals(ior);
  const double n = ior.n(o.wavelength), k = ior.k(o.wavelength);
  if (!std::isfinite(n) || !(n > 0.0))
    throw std::runtime_error(fmt::format(
        "{} has no real index of refraction at {:g} nm (the {} formula has a pole or n² ≤ 0 there); valid range {}",
        ior.name(), o.wavelength, Ior::kindName(ior.kind()), rangeText(ior, real)));
  std::string warning;
  if (!ior.inRange(o.wavelength))
    warning = fmt::format("{:g} nm is outside the valid range of {} ({}); {}", o.wavelength, ior.name(),
                          rangeText(ior, real),
                          (ior.kind() == Ior::Kind::Table || ior.kind() == Ior::Kind::Conductor)
                              ? "the table's end value is held"
                              : "the formula is extrapolated");
  if (!warning.empty()) fmt::print(stderr, "spectral: warning: {}\n", warning);

  if (o.json) {
    nlohmann::json j;
    j["material"] = ior.name();
    j["kind"] = Ior::kindName(ior.kind());
    j["model"] = ior.describe();
    j["source"] = ior.source();
    j["wavelength_nm"] = o.wavelength;
    j["n"] = n;
    j["k"] = k;
    j["conductor"] = ior.isConductor();
    j["dispersive"] = ior.isDispersive();
    j["valid_range_nm"] = {ior.validMinNm(), std::isinf(ior.validMaxNm()) ? nlohmann::json(nullptr)
                                                                          : nlohmann::json(ior.validMaxNm())};
    nlohmann::json parts = nlohmann::json::array();
    for (const auto& [a, b] : real) parts.push_back({a, b});
    j["real_ranges_nm"] = parts;
    j["in_range"] = warning.empty();
    if (!warning.empty()) j["warning"] = warning;
    fmt::print("{}\n", j.dump(2));
    return 0;
  }
  fmt::print("material:   {}\n", ior.name());
  fmt::print("model:      {}\n", ior.describe());
  if (!ior.source().empty()) fmt::print("source:     {}\n", ior.source());
  fmt::print("wavelength: {:g} nm\n", o.wavelength);
  fmt::print("n:          {:.6f}\n", n);
  if (ior.isConductor()) fmt::print("k:          {:.6f}\n", k);
  fmt::print("dispersive: {}\n", ior.isDispersive() ? "yes" : "no");
  fmt::print("valid:      {}{}\n", rangeText(ior, real), warning.empty() ? "" : " (outside: see warning)");
  return 0;
}

}  // namespace

void addIorCommand(CLI::App& app) {
  auto opts = std::make_shared<IorOptions>();
  CLI::App* sub = app.add_subcommand(
      "ior", "Index of refraction n (and k for metals) of a material at one wavelength");
  sub->add_option("MATERIAL", opts->material,
                  "A named material (N-BK7, N-SF11, fused_silica, water, diamond, air, air_lecture, vacuum, "
                  "gold, silver, copper, aluminium; aliases such as bk7, sf11, au) or a form: 1.5, constant:N, "
                  "cauchy:A,B[,C] (λ in µm), sellmeier:B1,C1[,B2,C2,...] (C in µm²), pov:IOR,DISPERSION "
                  "(POV-Ray 3.7 law), table:L1:N1,L2:N2,... (nm), conductor:N,K")
      ->required();
  sub->add_option("-w,--wavelength", opts->wavelength, "Wavelength in nm, 1 to 100000")->required();
  sub->add_flag("--json", opts->json, "Print JSON (keys: material, kind, model, source, wavelength_nm, n, k, "
                                      "conductor, dispersive, valid_range_nm, real_ranges_nm (the parts of the "
                                      "valid range within 1–100000 nm where n is real), in_range[, warning])");
  sub->callback([opts] {
    try {
      setExitCode(runIor(*opts));
    } catch (const std::exception& e) {
      std::fflush(stdout);
      fmt::print(stderr, "spectral: error: {}\n", e.what());
      setExitCode(1);
    }
  });
}

}  // namespace spectral::cli
