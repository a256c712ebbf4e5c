#include "ior_catalog.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fmt/format.h>
#include <stdexcept>

#include "../core/text.h"
#include "ior_metals.h"

namespace spectral {

const std::vector<SellmeierMaterial>& sellmeierMaterials() {
  // Coefficients as spectral/data/sellmeier_coefficients.csv gives them (a test checks each value
  // against that file); diamond is not in the file.
  static const std::vector<SellmeierMaterial> m = {
      {"N-BK7", "N-BK7",
       {1.03961212, 0.231792344, 1.01046945, 0.0}, {0.00600069867, 0.0200179144, 103.560653, 0.0}, 3,
       0.3, 2.5, 1.5168, 64.17,
       "SCHOTT Zemax catalog 2017-01-20b, via refractiveindex.info database data-nk/glass/schott/N-BK7.yml "
       "(index relative to air, 20 °C)"},
      {"N-SF11", "N-SF11",
       {1.73759695, 0.313747346, 1.89878101, 0.0}, {0.013188707, 0.0623068142, 155.23629, 0.0}, 3,
       0.37, 2.5, 1.78472, 25.68,
       "SCHOTT Zemax catalog 2017-01-20b, via refractiveindex.info database data-nk/glass/schott/N-SF11.yml "
       "(index relative to air, 20 °C)"},
      {"fused_silica", "fused silica (Malitson 1965)",
       {0.6961663, 0.4079426, 0.8974794, 0.0}, {0.00467914825849, 0.013512063073959999, 97.93400253792099, 0.0},
       3, 0.21, 6.7, 1.45846, 67.82,
       "I. H. Malitson, Interspecimen comparison of the refractive index of fused silica, JOSA 55, 1205 (1965), "
       "via refractiveindex.info database data-nk/main/SiO2/Malitson.yml (C_i = squares of Malitson's λ_i)"},
      {"water", "water 20C (Daimon & Masumura 2007), ABSOLUTE (vacuum) index",
       {0.5684027565, 0.1726177391, 0.02086189578, 0.1130748688},
       {0.005101829712, 0.01821153936, 0.02620722293, 10.69792721}, 4, 0.182, 1.129, 1.3334, 55.76,
       "M. Daimon and A. Masumura, Appl. Opt. 46, 3811 (2007), water at 20 °C, absolute (vacuum) index, via "
       "refractiveindex.info database data-nk/main/H2O/Daimon-20.0C.yml"},
      // F. Peter, Z. Phys. 15, 358-368 (1923), formula 1 of refractiveindex.info data-nk/main/C/Peter.yml:
      // n² − 1 = 0.3306 λ²/(λ² − 0.1750²) + 4.3356 λ²/(λ² − 0.1060²), 226–760 nm. The published n_d here
      // is the lecture's table value 2.417 (its table of indices); no V_d is published with the fit.
      {"diamond", "",
       {0.3306, 4.3356, 0.0, 0.0}, {0.1750 * 0.1750, 0.1060 * 0.1060, 0.0, 0.0}, 2, 0.226, 0.760, 2.417, 0.0,
       "F. Peter, Z. Phys. 15, 358-368 (1923), via refractiveindex.info database data-nk/main/C/Peter.yml"},
  };
  return m;
}

namespace {

std::string normalise(std::string_view s) {
  std::string r;
  for (char ch : s) {
    if (ch == ' ' || ch == '-' || ch == '_' || ch == '.') continue;
    r += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return r;
}

struct Alias {
  const char* alias;      // normalised form
  const char* canonical;  // canonical name
};
// Every accepted spelling, normalised (lower case, without ' ', '-', '_', '.').
constexpr Alias kAliases[] = {
    {"nbk7", "N-BK7"},         {"bk7", "N-BK7"},
    {"nsf11", "N-SF11"},       {"sf11", "N-SF11"},
    {"fusedsilica", "fused_silica"}, {"silica", "fused_silica"}, {"sio2", "fused_silica"},
    {"fusedquartz", "fused_silica"},
    {"water", "water"},        {"h2o", "water"},
    {"diamond", "diamond"},
    {"air", "air"},            {"airciddor", "air"},
    {"airlecture", "air_lecture"},
    {"vacuum", "vacuum"},
    {"gold", "gold"},          {"au", "gold"},
    {"silver", "silver"},      {"ag", "silver"},
    {"copper", "copper"},      {"cu", "copper"},
    {"aluminium", "aluminium"}, {"aluminum", "aluminium"}, {"al", "aluminium"},
};

size_t nameDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

Ior makeNamed(std::string_view canonical) {
  for (const SellmeierMaterial& m : sellmeierMaterials()) {
    if (m.name != canonical) continue;
    Ior r = Ior::sellmeier(std::vector<double>(m.b.begin(), m.b.begin() + m.terms),
                           std::vector<double>(m.c.begin(), m.c.begin() + m.terms), std::string(m.name),
                           m.minUm * 1000.0, m.maxUm * 1000.0);
    r.setSource(std::string(m.source));
    return r;
  }
  for (const MetalNkTable& t : metalNkTables()) {
    if (t.name != canonical) continue;
    Ior r = Ior::conductor(t.lambdaNm, t.n, t.k, std::string(t.name));
    r.setSource(std::string(t.source));
    return r;
  }
  if (canonical == "air") {
    // P. E. Ciddor, Refractive index of air: new equations for the visible and near infrared,
    // Appl. Opt. 35, 1566-1573 (1996): standard air (dry, 15 °C, 101.325 kPa, 450 ppm CO2),
    // n − 1 = 0.05792105/(238.0185 − λ⁻²) + 0.00167917/(57.362 − λ⁻²), λ in µm, 230–1690 nm
    // (formula 6 of refractiveindex.info data-nk/other/mixed gases/air/Ciddor.yml).
    Ior r = Ior::gas({0.05792105, 0.00167917}, {238.0185, 57.362}, "air", 230.0, 1690.0);
    r.setSource("P. E. Ciddor, Appl. Opt. 35, 1566-1573 (1996), standard air: dry, 15 °C, 101.325 kPa, 450 ppm CO2");
    return r;
  }
  if (canonical == "air_lecture") {
    Ior r = Ior::constant(1.0003, "air_lecture");
    r.setSource("the lecture's table of indices (air 1.0003), constant over λ");
    return r;
  }
  if (canonical == "vacuum") {
    Ior r = Ior::constant(1.0, "vacuum");
    r.setSource("definition");
    return r;
  }
  throw std::logic_error(fmt::format("IOR catalogue: alias table names unknown material '{}'", canonical));
}

double requireNumber(std::string_view text, std::string_view spec, std::string_view what) {
  double v = 0.0;
  if (!parseNumber(trim(text), v, /*allowPlus=*/false))
    throw std::invalid_argument(
        fmt::format("IOR '{}': {} must be a finite number, got '{}'", spec, what, std::string(text)));
  return v;
}

std::vector<double> parseList(std::string_view body, std::string_view spec, std::string_view form) {
  std::vector<double> v;
  if (trim(body).empty())
    throw std::invalid_argument(fmt::format("IOR '{}': expected {}, got no values", spec, form));
  for (std::string_view part : split(body, ',')) v.push_back(requireNumber(part, spec, "each value"));
  return v;
}

std::string knownNamesText() {
  std::string s;
  for (const std::string& n : iorNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::vector<std::string> iorNames() {
  std::vector<std::string> names;
  for (const Alias& a : kAliases)
    if (std::find(names.begin(), names.end(), a.canonical) == names.end()) names.emplace_back(a.canonical);
  return names;
}

std::string suggestIorName(std::string_view name) {
  const std::string n = normalise(name);
  if (n.empty()) return {};
  size_t best = std::string::npos;
  std::string bestName;
  for (const Alias& a : kAliases) {
    const size_t d = nameDistance(n, a.alias);
    if (d < best) {
      best = d;
      bestName = a.canonical;
    }
  }
  // Close enough to be a misspelling: at most one edit per three characters, at least one.
  const size_t limit = std::max<size_t>(1, n.size() / 3);
  return best <= limit ? bestName : std::string();
}

bool findNamedIor(std::string_view name, Ior& out) {
  const std::string n = normalise(name);
  for (const Alias& a : kAliases)
    if (n == a.alias) {
      out = makeNamed(a.canonical);
      return true;
    }
  return false;
}

Ior namedIor(std::string_view name) {
  Ior r;
  if (findNamedIor(name, r)) return r;
  const std::string suggestion = suggestIorName(name);
  throw std::invalid_argument(fmt::format(
      "unknown material '{}'{}; known materials: {} (or a form constant:N, cauchy:A,B[,C], "
      "sellmeier:B1,C1[,...], pov:IOR,DISPERSION, table:L1:N1,..., conductor:N,K)",
      std::string(name), suggestion.empty() ? "" : fmt::format(" (did you mean '{}'?)", suggestion),
      knownNamesText()));
}

Ior parseIorSpec(std::string_view specIn) {
  const std::string_view spec = trim(specIn);
  if (spec.empty()) throw std::invalid_argument("IOR: empty specification (expected a material name or a number)");
  const size_t colon = spec.find(':');
  if (colon == std::string_view::npos) {
    // A bare number is a constant index; anything else is a name.
    const char c0 = spec.front();
    if (std::isdigit(static_cast<unsigned char>(c0)) || c0 == '.' || c0 == '+' || c0 == '-')
      return Ior::constant(requireNumber(spec, spec, "a constant index"), std::string(spec));
    return namedIor(spec);
  }
  const std::string key = lower(trim(spec.substr(0, colon)));
  const std::string_view body = spec.substr(colon + 1);
  const std::string name(spec);
  auto wrap = [&](auto&& make) -> Ior {
    try {
      return make();
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      if (msg.rfind("IOR '", 0) == 0) throw;
      throw std::invalid_argument(fmt::format("IOR '{}': {}", name, msg));
    }
  };
  if (key == "constant") {
    return wrap([&] { return Ior::constant(requireNumber(body, spec, "the constant index"), name); });
  }
  if (key == "cauchy") {
    const auto v = parseList(body, spec, "cauchy:A,B[,C] (λ in µm)");
    if (v.size() < 2 || v.size() > 3)
      throw std::invalid_argument(
          fmt::format("IOR '{}': expected cauchy:A,B[,C] (λ in µm), got {} value{}", name, v.size(),
                      v.size() == 1 ? "" : "s"));
    return wrap([&] { return Ior::cauchy(v[0], v[1], v.size() > 2 ? v[2] : 0.0, name); });
  }
  if (key == "sellmeier") {
    const auto v = parseList(body, spec, "sellmeier:B1,C1[,B2,C2[,B3,C3[,B4,C4]]]");
    if (v.size() < 2 || v.size() > 8 || v.size() % 2 != 0)
      throw std::invalid_argument(fmt::format(
          "IOR '{}': expected sellmeier:B1,C1[,B2,C2[,B3,C3[,B4,C4]]] (one to four B,C pairs, C in µm²), "
          "got {} values",
          name, v.size()));
    std::vector<double> b, c;
    for (size_t i = 0; i < v.size(); i += 2) {
      b.push_back(v[i]);
      c.push_back(v[i + 1]);
    }
    return wrap([&] { return Ior::sellmeier(b, c, name); });
  }
  if (key == "pov" || key == "povray") {
    const auto v = parseList(body, spec, "pov:IOR,DISPERSION");
    if (v.size() != 2)
      throw std::invalid_argument(
          fmt::format("IOR '{}': expected pov:IOR,DISPERSION (POV-Ray's interior ior and dispersion), got {} "
                      "value{}",
                      name, v.size(), v.size() == 1 ? "" : "s"));
    return wrap([&] { return Ior::povray(v[0], v[1], name); });
  }
  if (key == "conductor") {
    const auto v = parseList(body, spec, "conductor:N,K");
    if (v.size() != 2)
      throw std::invalid_argument(
          fmt::format("IOR '{}': expected conductor:N,K, got {} value{}", name, v.size(), v.size() == 1 ? "" : "s"));
    return wrap([&] { return Ior::conductor(v[0], v[1], name); });
  }
  if (key == "table") {
    std::vector<float> l, n;
    if (trim(body).empty())
      throw std::invalid_argument(fmt::format("IOR '{}': expected table:L1:N1,L2:N2,... (λ in nm), got no rows", name));
    int row = 0;
    for (std::string_view pair : split(body, ',')) {
      ++row;
      const auto ln = split(pair, ':');
      if (ln.size() != 2)
        throw std::invalid_argument(fmt::format(
            "IOR '{}': table row {} is '{}', expected WAVELENGTH_NM:N", name, row, std::string(trim(pair))));
      l.push_back(static_cast<float>(requireNumber(ln[0], spec, fmt::format("the wavelength of row {}", row))));
      n.push_back(static_cast<float>(requireNumber(ln[1], spec, fmt::format("n of row {}", row))));
    }
    return wrap([&] { return Ior::table(std::move(l), std::move(n), name); });
  }
  Ior named;
  if (findNamedIor(spec, named)) return named;  // a name that happens to contain ':'
  throw std::invalid_argument(fmt::format(
      "IOR '{}': unknown form '{}:'; expected one of constant:, cauchy:, sellmeier:, pov:, table:, conductor: "
      "or a material name ({})",
      name, key, knownNamesText()));
}

}  // namespace spectral
