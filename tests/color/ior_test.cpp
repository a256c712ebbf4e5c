#include "spectral/color/ior.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "spectral/color/ior_catalog.h"
#include "spectral/color/ior_metals.h"

using namespace spectral;

namespace {

// Minimal CSV reader for the project's data files: comma-separated, double quotes around fields
// that contain commas ("" inside quotes is a literal quote), LF or CRLF line ends.
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream f(path);
  EXPECT_TRUE(f.good()) << "cannot open " << path;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // the coefficients CSV has CRLF line ends
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted) {
        if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          cell += '"';
          ++i;
        } else if (c == '"') {
          quoted = false;
        } else {
          cell += c;
        }
      } else if (c == '"') {
        quoted = true;
      } else if (c == ',') {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

const std::string kDataDir = std::string(SPECTRAL_SOURCE_DIR) + "/spectral/data/";

double csvNumber(const std::string& s) { return s.empty() ? 0.0 : std::stod(s); }

}  // namespace

// SCHOTT's catalogue lists N-BK7 with n_d = 1.5168 and V_d = 64.17 (data sheet, also in the
// project's CSV). Tolerances: ±1e-4 on n_d (the catalogue's last digit), ±0.05 on V_d.
TEST(Ior, NBK7IndexAndAbbeNumber) {
  const Ior bk7 = namedIor("N-BK7");
  EXPECT_NEAR(bk7.n(587.56), 1.5168, 1e-4);
  const double vd = (bk7.n(587.56) - 1.0) / (bk7.n(486.13) - bk7.n(656.27));
  EXPECT_NEAR(vd, 64.17, 0.05);
  EXPECT_NEAR(abbeNumber(bk7), vd, 1e-12);
  EXPECT_TRUE(bk7.isDispersive());
  EXPECT_FALSE(bk7.isConductor());
  EXPECT_EQ(bk7.k(587.56), 0.0);
  // Normal dispersion: n falls with λ across the visible range.
  EXPECT_GT(bk7.n(400.0), bk7.n(550.0));
  EXPECT_GT(bk7.n(550.0), bk7.n(800.0));
}

// N-SF11: SCHOTT catalogue n_d = 1.78472, V_d = 25.68. Tolerance 1e-5 on n_d: the catalogue
// prints n_d to five decimals (rounding ±5e-6) and SCHOTT's Sellmeier fit reproduces its
// catalogue indices to about 1e-6 (TIE-29), so 1e-5 covers both with margin. V_d: ±0.01, the
// rounding of the printed two decimals plus the fit.
TEST(Ior, NSF11Index) {
  const Ior sf11 = namedIor("sf11");
  EXPECT_NEAR(sf11.n(587.56), 1.78472, 1e-5);
  EXPECT_NEAR(abbeNumber(sf11), 25.68, 0.01);
}

// Fused silica and water n_d against the CSV's published values, each to half a unit in the last
// digit the CSV prints (fused silica 1.45846 → 5e-6, water 1.3334 → 5e-5); V_d likewise (±0.005).
TEST(Ior, FusedSilicaAndWaterAgainstPublished) {
  EXPECT_NEAR(namedIor("fused_silica").n(587.56), 1.45846, 5e-6);
  EXPECT_NEAR(abbeNumber(namedIor("fused silica")), 67.82, 0.005);
  EXPECT_NEAR(namedIor("water").n(587.56), 1.3334, 5e-5);
  EXPECT_NEAR(abbeNumber(namedIor("Water")), 55.76, 0.005);
}

// Every published n_d / V_d in spectral/data/sellmeier_coefficients.csv.
TEST(Ior, EveryCsvMaterialMatchesItsPublishedNdAndVd) {
  const auto rows = readCsv(kDataDir + "sellmeier_coefficients.csv");
  ASSERT_GE(rows.size(), 5u);
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    ASSERT_EQ(row.size(), 14u) << "row " << r;
    const SellmeierMaterial* m = nullptr;
    for (const auto& e : sellmeierMaterials())
      if (e.csvName == row[0]) m = &e;
    ASSERT_NE(m, nullptr) << "CSV material '" << row[0] << "' is not embedded";
    const Ior ior = namedIor(m->name);
    const double nd = csvNumber(row[11]), vd = csvNumber(row[12]);
    // Half a unit of the last printed digit (4 or 5 decimals for n_d, 2 for V_d), plus 1e-6 for the fit.
    const int ndDecimals = static_cast<int>(row[11].size() - row[11].find('.') - 1);
    EXPECT_NEAR(ior.n(587.56), nd, 0.5 * std::pow(10.0, -ndDecimals) + 1e-6) << row[0];
    EXPECT_NEAR(abbeNumber(ior), vd, 0.005 + 1e-3) << row[0];
  }
}

// The embedded coefficients are exactly those of spectral/data/sellmeier_coefficients.csv (and
// that file names the source of every row in its source column).
TEST(Ior, EmbeddedCoefficientsEqualTheCsv) {
  const auto rows = readCsv(kDataDir + "sellmeier_coefficients.csv");
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "material");
  EXPECT_EQ(rows[0][13], "source");
  int matched = 0;
  for (size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    const SellmeierMaterial* m = nullptr;
    for (const auto& e : sellmeierMaterials())
      if (e.csvName == row[0]) m = &e;
    ASSERT_NE(m, nullptr) << row[0];
    ++matched;
    for (int i = 0; i < 4; ++i) {
      // Parsed decimal text vs. the same decimal literal compiled: identical doubles.
      EXPECT_EQ(m->b[i], csvNumber(row[2 + 2 * i])) << row[0] << " B" << i + 1;
      EXPECT_EQ(m->c[i], csvNumber(row[3 + 2 * i])) << row[0] << " C" << i + 1;
    }
    int terms = 0;
    for (int i = 0; i < 4; ++i)
      if (!row[2 + 2 * i].empty()) terms = i + 1;
    EXPECT_EQ(m->terms, terms) << row[0];
    const auto dash = row[10].find('-');
    EXPECT_EQ(m->minUm, std::stod(row[10].substr(0, dash))) << row[0];
    EXPECT_EQ(m->maxUm, std::stod(row[10].substr(dash + 1))) << row[0];
    EXPECT_EQ(m->publishedNd, csvNumber(row[11])) << row[0];
    EXPECT_EQ(m->publishedVd, csvNumber(row[12])) << row[0];
    EXPECT_FALSE(row[13].empty());
  }
  EXPECT_EQ(matched, 4);
}

// Diamond (Peter 1923 Sellmeier): the lecture's table gives 2.417; ±1e-3 covers the rounding of
// that three-decimal value (5e-4) and the difference between the sodium D line it is usually
// quoted at (589.3 nm) and the helium d line (587.56 nm), dn ≈ 1e-4.
TEST(Ior, DiamondLectureValue) {
  const Ior d = namedIor("Diamond");
  EXPECT_NEAR(d.n(587.56), 2.417, 1e-3);
  EXPECT_NEAR(d.n(589.3), 2.417, 1e-3);
}

// Ciddor 1996 standard air at 587.56 nm, worked out by hand from the formula:
// λ⁻² = 2.896646 µm⁻², 0.05792105/235.121854 + 0.00167917/54.465354 = 2.46345e-4 + 3.08301e-5
// = 2.77175e-4; the tolerance 5e-8 is the rounding of that hand value to 2.7718e-4.
TEST(Ior, AirCiddorAndLecture) {
  const Ior air = namedIor("air");
  const double inv2 = 1.0 / (0.58756 * 0.58756);
  const double expected = 1.0 + 0.05792105 / (238.0185 - inv2) + 0.00167917 / (57.362 - inv2);
  EXPECT_NEAR(air.n(587.56), expected, 1e-12);
  EXPECT_NEAR(air.n(587.56) - 1.0, 2.7718e-4, 5e-8);
  EXPECT_TRUE(air.isDispersive());
  const Ior lecture = namedIor("air_lecture");
  EXPECT_EQ(lecture.n(400.0), 1.0003);
  EXPECT_FALSE(lecture.isDispersive());
}

TEST(Ior, ConstantAndCauchy) {
  const Ior c = Ior::constant(1.5);
  EXPECT_EQ(c.n(380.0), 1.5);
  EXPECT_EQ(c.n(800.0), 1.5);
  EXPECT_FALSE(c.isDispersive());
  // Cauchy: A + B/λ² + C/λ⁴ with λ in µm, by hand at 0.5 µm: 1.5 + 0.004/0.25 + 0.0001/0.0625.
  const Ior ca = Ior::cauchy(1.5, 0.004, 0.0001);
  EXPECT_NEAR(ca.n(500.0), 1.5 + 0.016 + 0.0016, 1e-12);
  EXPECT_TRUE(ca.isDispersive());
  EXPECT_FALSE(Ior::cauchy(1.5, 0.0).isDispersive());
}

TEST(Ior, SellmeierSpecMatchesNamed) {
  const Ior spec = parseIorSpec("sellmeier:1.03961212,0.00600069867,0.231792344,0.0200179144,1.01046945,103.560653");
  const Ior named = namedIor("bk7");
  for (double l : {380.0, 486.13, 587.56, 656.27, 800.0}) EXPECT_EQ(spec.n(l), named.n(l));
}

// POV-Ray 3.7 law n = ior·D^(−(λ − 555)/350), checked against values worked out by hand:
// at 555 nm n = ior; at 380 nm n = ior·D^0.5; at 730 nm n = ior·D^−0.5; so n(380)/n(730) = D.
// ior = 1.5, D = 1.21: √1.21 = 1.1, so n(380) = 1.65 and n(730) = 1.5/1.1 = 1.363636...
TEST(Ior, PovRayDispersionLaw) {
  const Ior p = parseIorSpec("pov:1.5,1.21");
  EXPECT_EQ(p.kind(), Ior::Kind::PovRay);
  EXPECT_DOUBLE_EQ(p.n(555.0), 1.5);
  EXPECT_NEAR(p.n(380.0), 1.65, 1e-12);
  EXPECT_NEAR(p.n(730.0), 1.5 / 1.1, 1e-12);
  EXPECT_NEAR(p.n(380.0) / p.n(730.0), 1.21, 1e-12);
  // 1.21^(−0.25) at 642.5 nm = 1/√1.1 = 0.953462589...
  EXPECT_NEAR(p.n(642.5), 1.5 * 0.9534625892455922, 1e-12);
  EXPECT_TRUE(p.isDispersive());
  EXPECT_FALSE(parseIorSpec("pov:1.5,1").isDispersive());
  EXPECT_EQ(p.validMinNm(), 380.0);
  EXPECT_EQ(p.validMaxNm(), 730.0);
}

// POV-Ray's bands for dispersion_samples B: centres 380 + 350·(b + 0.5)/B. For the default 7:
// 405, 455, 505, 555, 605, 655, 705 nm; the middle band refracts with the nominal ior exactly.
TEST(Ior, PovRayBandWavelengths) {
  const float expected7[7] = {405.f, 455.f, 505.f, 555.f, 605.f, 655.f, 705.f};
  for (int b = 0; b < 7; ++b) EXPECT_FLOAT_EQ(povray_dispersion::bandWavelength(b, 7), expected7[b]);
  EXPECT_EQ(povray_dispersion::kDefaultSamples, 7);
  EXPECT_DOUBLE_EQ(povray_dispersion::ior(1.5, 1.1, povray_dispersion::bandWavelength(3, 7)), 1.5);
  // Two bands: 467.5 and 642.5 nm, exponents ±0.25.
  EXPECT_FLOAT_EQ(povray_dispersion::bandWavelength(0, 2), 467.5f);
  EXPECT_NEAR(povray_dispersion::ior(1.5, 1.21, povray_dispersion::bandWavelength(0, 2)), 1.5 * std::sqrt(1.1),
              1e-12);
}

TEST(Ior, TableInterpolatesAndHoldsEnds) {
  const Ior t = parseIorSpec("table:400:1.53,500:1.52,700:1.50");
  EXPECT_EQ(t.kind(), Ior::Kind::Table);
  EXPECT_NEAR(t.n(450.0), 1.525, 1e-6);
  EXPECT_NEAR(t.n(600.0), 1.51, 1e-6);
  EXPECT_NEAR(t.n(300.0), 1.53, 1e-7);
  EXPECT_NEAR(t.n(900.0), 1.50, 1e-7);
  EXPECT_TRUE(t.isDispersive());
  EXPECT_FALSE(t.inRange(399.0));
  EXPECT_FALSE(Ior::table({400.f, 700.f}, {1.5f, 1.5f}).isDispersive());
}

TEST(Ior, MetalsAreConductorsWithTheirTables) {
  for (const char* name : {"gold", "Au", "silver", "copper", "aluminium", "aluminum", "Al"}) {
    const Ior m = namedIor(name);
    EXPECT_TRUE(m.isConductor()) << name;
    EXPECT_TRUE(m.isDispersive()) << name;
    EXPECT_GT(m.k(550.0), 1.0) << name;
    EXPECT_FALSE(m.source().empty()) << name;
    EXPECT_LE(m.validMinNm(), 360.0) << name;
    EXPECT_GE(m.validMaxNm(), 830.0) << name;
  }
  // A knot of Johnson & Christy's gold table: 0.6595 µm, n = 0.14, k = 3.697.
  const Ior au = namedIor("gold");
  EXPECT_NEAR(au.n(659.5), 0.14, 1e-6);
  EXPECT_NEAR(au.k(659.5), 3.697, 1e-6);
}

// The embedded metal rows equal spectral/data/nk_<name>.csv row by row.
TEST(Ior, EmbeddedMetalTablesEqualTheCsvFiles) {
  ASSERT_EQ(metalNkTables().size(), 4u);
  for (const MetalNkTable& t : metalNkTables()) {
    const auto rows = readCsv(kDataDir + "nk_" + std::string(t.name) + ".csv");
    ASSERT_EQ(rows.size(), t.lambdaNm.size() + 1) << t.name;
    EXPECT_EQ(rows[0][0], "wavelength_nm");
    for (size_t i = 0; i < t.lambdaNm.size(); ++i) {
      EXPECT_EQ(t.lambdaNm[i], std::stof(rows[i + 1][0])) << t.name << " row " << i;
      EXPECT_EQ(t.n[i], std::stof(rows[i + 1][1])) << t.name << " row " << i;
      EXPECT_EQ(t.k[i], std::stof(rows[i + 1][2])) << t.name << " row " << i;
    }
  }
}

TEST(Ior, SampledEvaluation) {
  const Ior bk7 = namedIor("bk7");
  const auto w = SampledWavelengths<8>::sampleUniform(0.25f);
  const auto n = bk7.sampleN(w);
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(n[i], static_cast<float>(bk7.n(w.lambda[i])));
  const auto k = namedIor("gold").sampleK(w);
  for (int i = 0; i < 8; ++i) EXPECT_GT(k[i], 0.0f);
  EXPECT_TRUE(bk7.sampleK(w).isZero());
  const auto c = Ior::constant(1.33).sampleN(w);
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(c[i], 1.33f);
}

TEST(Ior, NamesAreCaseInsensitiveWithAliases) {
  for (const char* s : {"N-BK7", "n-bk7", "BK7", "nbk7", "N_BK7"}) EXPECT_EQ(namedIor(s).name(), "N-BK7") << s;
  for (const char* s : {"N-SF11", "sf11", "SF-11"}) EXPECT_EQ(namedIor(s).name(), "N-SF11") << s;
  for (const char* s : {"fused_silica", "Fused Silica", "fused-silica", "SiO2"})
    EXPECT_EQ(namedIor(s).name(), "fused_silica") << s;
  EXPECT_EQ(namedIor("WATER").name(), "water");
  EXPECT_EQ(parseIorSpec("1.5").n(500.0), 1.5);
  EXPECT_EQ(parseIorSpec("constant:1.33").n(500.0), 1.33);
  EXPECT_EQ(parseIorSpec("Cauchy:1.5,0.004").n(1000.0), 1.504);
  const Ior cond = parseIorSpec("conductor:0.2,3.0");
  EXPECT_TRUE(cond.isConductor());
  EXPECT_FALSE(cond.isDispersive());
  EXPECT_EQ(cond.k(300.0), 3.0);
}

TEST(Ior, UnknownMaterialListsKnownNamesAndSuggests) {
  try {
    namedIor("bk8");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown material 'bk8'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'N-BK7'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fused_silica"), std::string::npos) << msg;
    EXPECT_NE(msg.find("gold"), std::string::npos) << msg;
  }
  EXPECT_EQ(suggestIorName("golde"), "gold");
  EXPECT_EQ(suggestIorName("watr"), "water");
  EXPECT_EQ(suggestIorName("unobtainium"), "");
}

TEST(Ior, MalformedSpecsAreClearErrors) {
  auto message = [](const char* spec) {
    try {
      parseIorSpec(spec);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message("cauchy:1.5").find("expected cauchy:A,B[,C]"), std::string::npos) << message("cauchy:1.5");
  EXPECT_NE(message("cauchy:1.5,x").find("finite number"), std::string::npos);
  EXPECT_NE(message("pov:1.5").find("expected pov:IOR,DISPERSION"), std::string::npos);
  EXPECT_NE(message("sellmeier:1,2,3").find("one to four B,C pairs"), std::string::npos);
  EXPECT_NE(message("constant:-1").find("positive"), std::string::npos) << message("constant:-1");
  EXPECT_NE(message("table:500:1.5,400:1.6").find("increase"), std::string::npos) << message("table:500:1.5,400:1.6");
  EXPECT_NE(message("table:500").find("WAVELENGTH_NM:N"), std::string::npos);
  EXPECT_NE(message("foo:1").find("unknown form 'foo:'"), std::string::npos);
  EXPECT_NE(message("").find("empty"), std::string::npos);
  EXPECT_NE(message("1.5abc").find("finite number"), std::string::npos);
}

TEST(Ior, ValidRanges) {
  const Ior bk7 = namedIor("bk7");
  EXPECT_EQ(bk7.validMinNm(), 300.0);
  EXPECT_EQ(bk7.validMaxNm(), 2500.0);
  EXPECT_TRUE(bk7.inRange(587.56));
  EXPECT_FALSE(bk7.inRange(250.0));
  EXPECT_FALSE(namedIor("diamond").inRange(800.0));
  EXPECT_TRUE(Ior::constant(1.5).inRange(1e5));
}
