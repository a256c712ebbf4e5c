// Writes a complete sample report (two scene pages with every section filled, an error row and the
// index) for the browser test (browser_test.sh), and checks what can be checked without a browser.
// Output folder: $REPORT_SAMPLE_DIR, else <build>/report-sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "compare/lib/html_report.h"
#include "compare/lib/text_files.h"

namespace {

namespace fs = std::filesystem;
using namespace spectral::compare;

fs::path outDir() {
  const char* env = std::getenv("REPORT_SAMPLE_DIR");
  return env && *env ? fs::path(env) : fs::path(SPECTRAL_BINARY_DIR) / "report-sample";
}

// A sphere over a floor under one light, shaded analytically (Lambert + Phong), so the pages show
// something that looks like a render. `exponent` and `gain` let B differ from A like a model would.
RgbImage shaded(int w, int h, double exponent, double gain, double noise, unsigned seed) {
  RgbImage img(w, h);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  const double lx = -0.5, ly = 0.7, lz = -0.5, ll = std::sqrt(lx * lx + ly * ly + lz * lz);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double u = (x + 0.5) / w * 2.0 - 1.0, v = 1.0 - (y + 0.5) / h * 2.0;
      const double su = u * w / h * 1.4, sv = v * 1.4 + 0.1;
      double rgb[3];
      const double r2 = su * su + sv * sv;
      if (r2 < 1.0) {
        const double nz = -std::sqrt(1.0 - r2);
        const double d = std::max(0.0, (su * lx + sv * ly + nz * lz) / ll);
        const double rz = 2.0 * d * nz - lz / ll;  // reflection, z toward the viewer is −1
        const double s = std::pow(std::max(0.0, -rz), exponent);
        rgb[0] = 0.05 + 0.75 * d + 0.6 * s;
        rgb[1] = 0.03 + 0.25 * d + 0.6 * s;
        rgb[2] = 0.02 + 0.15 * d + 0.6 * s;
      } else {
        const double floor = 0.12 + 0.5 * std::max(0.0, -v) * (1.0 - 0.5 * std::exp(-4.0 * (su * su)));
        const double checker = ((static_cast<int>(std::floor(su * 3)) + static_cast<int>(std::floor(v * 9))) & 1) ? 1.0 : 0.8;
        rgb[0] = rgb[1] = rgb[2] = v < -0.35 ? floor * checker : 0.18 + 0.1 * v;
        rgb[2] *= v < -0.35 ? 1.0 : 1.4;
      }
      for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = static_cast<float>(gain * rgb[c] + n(rng));
    }
  return img;
}

TEST(ReportSample, WritesCompleteScenePagesAndIndex) {
  const fs::path dir = outDir();
  fs::create_directories(dir);
  const std::string hostile = "Prism <script>alert('x')</script> & \"glass\"";

  const RgbImage a = shaded(240, 180, 40.0, 1.0, 0.004, 1), b = shaded(240, 180, 32.0, 1.01, 0.0, 2);
  writeRgbImage((dir / "a.exr").string(), a);
  writeRgbImage((dir / "b.exr").string(), b);
  const ImageComparison c = compareImages(a, b);
  Agreement ag;
  ag.maxMeanDeltaE = 1.0;
  ag.maxP99DeltaE = 3.0;
  ag.reason = "Phong and point lights map exactly to POV-Ray; only sampling noise should remain.";
  const Verdict v = judge(c, ag);

  ReportPage page;
  page.title = hostile;
  page.sceneFile = "refscenes/prism <&>.json";
  page.description = "Dispersion through a prism: true spectra against POV-Ray's hue table.";
  page.test = {"ours (spectral)", (dir / "a.exr").string(), "spectral render refscenes/prism.json -o a.exr --spp 16",
               {{"wavelengths", "8 (hero, stratified)"}, {"samples per pixel", "16"}, {"seed", "1"},
                {"working space", "lin_rec709"}, {"<b>not bold</b>", "\"quoted\" & <tagged>"}},
               1.84, "rendered 240×180 at 16 spp in 1.84 s\n"};
  page.reference = {"POV-Ray 3.7", (dir / "b.exr").string(),
                    "povray +Iprism.pov +Ob.exr +FE +W240 +H180 +A0.1 +AM2 +R3 -D",
                    {{"antialias", "+A0.1 +AM2 +R3"}, {"dispersion_samples", "7"}, {"version", "3.7.0.10"}},
                    3.27,
                    "Persistence of Vision(tm) Ray Tracer Version 3.7.0.10.unofficial\n"
                    "Parse Warning: </pre><script>alert('messages')</script>\n"
                    "Render Statistics\nImage Resolution 240 x 180\n"
                    "Pixels:           43200   Samples:           60123   Smpls/Pxl: 1.39\n"
                    "Total Scene Processing Times\n  Parse Time:    0 hours  0 minutes  0 seconds (0.012 seconds)\n"};
  page.fidelity.add("camera (perspective, fov 40°)", Fidelity::Exact, "left-handed axes matched: x is mirrored");
  page.fidelity.add("Phong highlight, m = 40", Fidelity::Exact, "phong_size 40");
  page.fidelity.add("point light, f(r) = 1/(0.1 r² + 1)", Fidelity::Approximate,
                    "no exact POV-Ray form: fade_distance/fade_power fitted");
  page.fidelity.add("dispersion, N-BK7 Sellmeier", Fidelity::Approximate, "POV-Ray's hue table, 7 samples");
  page.fidelity.add("spectral emission D65", Fidelity::None, "reduced to RGB in lin_rec709 <&>");
  page.notes = {"POV-Ray printed 1 warning (see Messages)."};
  page.indexHref = "index.html";
  ReportOptions ro;
  writeFileAtomically(dir / "scene-1.html", comparisonPageHtml(page, a, b, c, ag, v, ro));

  // A second scene that agrees closely, and an error row.
  const RgbImage a2 = shaded(160, 120, 20.0, 1.0, 0.0003, 3), b2 = shaded(160, 120, 20.0, 1.0, 0.0003, 4);
  ReportPage page2;
  page2.title = "lambert-point";
  page2.test = {"ours (spectral)", "", "", {}, 0.42, ""};
  page2.reference = {"POV-Ray 3.7", "", "", {}, 0.61, ""};
  page2.indexHref = "index.html";
  const SceneReport r2 = writeSceneReport(dir, "scene-2", page2, a2, b2, CompareOptions{}, ag, ro);

  const std::vector<IndexRow> rows = {indexRow(page, c, ag, v, "scene-1.html"), r2.row,
                                      errorRow("fog <exp>", "POV-Ray exited with status 1: Parse Error: <fog>")};
  writeFileAtomically(dir / "index.html", indexPageHtml("Reference suite (sample)", rows, "ours", "POV-Ray"));

  for (const char* f : {"index.html", "scene-1.html", "scene-2.html", "a.exr", "b.exr"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "scene-1.html");
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_NE(html.find("Prism &lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;glass&quot;"),
            std::string::npos);
  EXPECT_TRUE(r2.verdict.pass);  // the fixture's second scene is meant to be the passing row
  EXPECT_EQ(r2.row.href, "scene-2.html");
  EXPECT_TRUE(fs::exists(dir / "scene-2.json"));
}

}  // namespace
