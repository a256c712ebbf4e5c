// The HTML report: escaping of everything that comes from a scene, self-containedness, index rows.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare/lib/html_report.h"
#include "compare/lib/text_files.h"

namespace {

using namespace spectral::compare;

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

const std::string kHostile = "<script>alert('pwned')</script>\"><img src=x onerror=alert(1)>{{css}}&amp;";

TEST(HtmlReport, EscapesMarkupQuotesAndAmpersands) {
  EXPECT_EQ(escapeHtml("<a href=\"x\">Tom & Jerry's</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; Jerry&#39;s&lt;/a&gt;");
  EXPECT_EQ(escapeHtml("ΔE00 ≤ 1, λ = 555 nm"), "ΔE00 ≤ 1, λ = 555 nm");  // valid UTF-8 is kept
  EXPECT_EQ(escapeHtml("a\xff" "b\xc0\xaf" "c"), "a\xef\xbf\xbd" "b\xef\xbf\xbd\xef\xbf\xbd" "c");  // invalid → U+FFFD
  EXPECT_EQ(escapeHtml(std::string("x\0y\x1b" "z\tw\n", 9)), "xyz\tw\n");  // control characters dropped
}

struct Fixture {
  RgbImage a{12, 10}, b{12, 10};
  ImageComparison c;
  Agreement ag;
  Verdict v;
  ReportPage page;
  Fixture() {
    for (size_t i = 0; i < a.rgb.size(); ++i) {
      a.rgb[i] = 0.1f + 0.8f * static_cast<float>(i % 7) / 7.0f;
      b.rgb[i] = a.rgb[i] * (i % 5 == 0 ? 1.2f : 1.0f);
    }
    c = compareImages(a, b);
    ag.maxMeanDeltaE = 1.0;
    ag.reason = kHostile;
    v = judge(c, ag);
    page.title = kHostile;
    page.sceneFile = "refscenes/" + kHostile + ".json";
    page.description = kHostile;
    page.test = {kHostile, "ours.exr", "spectral render " + kHostile, {{kHostile, kHostile}}, 1.5, kHostile};
    page.reference = {"POV-Ray", "pov.exr", "povray +I" + kHostile, {{"Antialias", "On"}}, 2.5,
                      "Parse Warning: </pre></details></script><script>alert(2)</script>"};
    page.fidelity.add(kHostile, Fidelity::Exact, kHostile);
    page.fidelity.add("spot light", Fidelity::Approximate, "radius = falloff");
    page.fidelity.add("attenuation c0 r²", Fidelity::None, "no POV-Ray form");
    page.notes = {kHostile};
    page.indexHref = "index.html?" + kHostile;
  }
};

TEST(HtmlReport, HostileSceneStringsCannotInjectMarkupOrScript) {
  Fixture f;
  const std::string html = comparisonPageHtml(f.page, f.a, f.b, f.c, f.ag, f.v);
  // The hostile text never appears raw …
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_EQ(html.find("</script><script>"), std::string::npos);
  EXPECT_EQ(html.find("'pwned'"), std::string::npos);
  // … but escaped, where it was put (title, headings, tables, messages, notes).
  EXPECT_GE(countOf(html, "&lt;script&gt;alert(&#39;pwned&#39;)&lt;/script&gt;"), 10u);
  EXPECT_NE(html.find("&lt;/pre&gt;&lt;/details&gt;&lt;/script&gt;"), std::string::npos);
  // Exactly our two script elements (the data block and the viewer) open and close.
  EXPECT_EQ(countOf(html, "<script"), 2u);
  EXPECT_EQ(countOf(html, "</script>"), 2u);
  // Placeholder syntax in a name is text, not a template slot: the CSS is inserted once, in <style>.
  EXPECT_EQ(countOf(html, "<style>"), 1u);
  EXPECT_NE(html.find("{{css}}"), std::string::npos);
  // The fidelity table: one badge per level and the counts.
  EXPECT_NE(html.find("1 exact</span>"), std::string::npos);
  EXPECT_NE(html.find("<span class=\"badge approximate\">approximate</span>"), std::string::npos);
}

TEST(HtmlReport, PageIsSelfContained) {
  Fixture f;
  const std::string html = comparisonPageHtml(f.page, f.a, f.b, f.c, f.ag, f.v);
  EXPECT_EQ(countOf(html, "src=\"data:image/png;base64,"), 3u);  // A, B, heat map
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("{{"), html.find("{{css}}"));  // no template slot was left unfilled
  EXPECT_NE(html.find("\"pixelsA\":\""), std::string::npos);
  // 12×10 pixels × 3 floats × 4 bytes = 1440 bytes → 1920 base64 characters.
  const size_t at = html.find("\"pixelsA\":\"") + 11;
  EXPECT_EQ(html.find('"', at) - at, 1920u);
  // Without pixel values the inspector data is left out.
  ReportOptions o;
  o.embedPixelValues = false;
  EXPECT_EQ(comparisonPageHtml(f.page, f.a, f.b, f.c, f.ag, f.v, o).find("\"pixelsA\":"), std::string::npos);
  o.embedPixelValues = true;
  o.maxEmbeddedPixels = 119;  // the image has 120
  const std::string big = comparisonPageHtml(f.page, f.a, f.b, f.c, f.ag, f.v, o);
  EXPECT_EQ(big.find("\"pixelsA\":"), std::string::npos);
  EXPECT_NE(big.find("more than 119 pixels"), std::string::npos);
}

TEST(HtmlReport, RefusesImagesThatWereNotCompared) {
  Fixture f;
  RgbImage other(5, 5);
  EXPECT_THROW(comparisonPageHtml(f.page, other, f.b, f.c, f.ag, f.v), std::invalid_argument);
}

TEST(HtmlReport, IndexEscapesNamesAndSortsNumbersWithMissingLast) {
  Fixture f;
  std::vector<IndexRow> rows = {indexRow(f.page, f.c, f.ag, f.v, kHostile + ".html"),
                                errorRow("bad <scene>", "POV-Ray failed: <stderr>")};
  EXPECT_EQ(rows[0].status, f.v.pass ? RowStatus::Pass : RowStatus::Fail);
  EXPECT_EQ(rows[0].secondsTest, 1.5);
  const std::string html = indexPageHtml(kHostile, rows);
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(html.find("<img src=x"), std::string::npos);
  EXPECT_NE(html.find("bad &lt;scene&gt;"), std::string::npos);
  EXPECT_NE(html.find("POV-Ray failed: &lt;stderr&gt;"), std::string::npos);
  EXPECT_EQ(countOf(html, "<script"), 1u);
  EXPECT_EQ(countOf(html, "<tr class="), 2u);
  // The error row has no metrics: its numeric cells carry an empty sort value.
  EXPECT_NE(html.find("<td class=\"n\" data-v=\"\">—</td>"), std::string::npos);
}

TEST(HtmlReport, SceneReportWritesPageAndMetricsOrNothing) {
  Fixture f;
  const auto dir = std::filesystem::path(SPECTRAL_BINARY_DIR) / "test-compare-report" / "scene";
  std::filesystem::remove_all(dir);
  const SceneReport r = writeSceneReport(dir, "prism", f.page, f.a, f.b, CompareOptions{}, f.ag);
  EXPECT_TRUE(std::filesystem::exists(dir / "prism.html"));
  EXPECT_TRUE(std::filesystem::exists(dir / "prism.json"));
  EXPECT_EQ(r.row.href, "prism.html");
  EXPECT_EQ(r.row.meanDeltaE, r.comparison.deltaE.mean);
  EXPECT_EQ(r.row.status, r.verdict.pass ? RowStatus::Pass : RowStatus::Fail);
  RgbImage other(3, 3);
  EXPECT_THROW(writeSceneReport(dir, "sizes", f.page, f.a, other, CompareOptions{}, f.ag), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "sizes.html"));
  EXPECT_THROW(writeSceneReport(dir, "../escape", f.page, f.a, f.b, CompareOptions{}, f.ag), std::invalid_argument);
}

TEST(HtmlReport, WritesFilesWholeOrNotAtAll) {
  const auto dir = std::filesystem::path(SPECTRAL_BINARY_DIR) / "test-compare-report" / "nested";
  std::filesystem::remove_all(dir);
  writeFileAtomically(dir / "page.html", "hello");
  std::ifstream in(dir / "page.html");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "hello");
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);  // no temporary left behind
  EXPECT_THROW(writeFileAtomically(dir / "page.html" / "below-a-file.html", "x"), std::runtime_error);
  // Two files, the second impossible: neither is written, no temporary stays.
  EXPECT_THROW(writeFilesAtomically({{dir / "one.html", "1"}, {dir / "page.html" / "two.html", "2"}}),
               std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "one.html"));
  files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
}

}  // namespace
