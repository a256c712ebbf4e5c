// Run time against error's arithmetic (compare/lib/bench_curve.h) and its plot (bench_plot.h):
// the time to reach an error, interpolated on log–log axes; the fastest series; the geometric
// mean; the CSV; the SVG's escaping and its points.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "compare/lib/bench_curve.h"
#include "compare/lib/bench_plot.h"

namespace {

using namespace spectral::compare;

BenchPoint point(const std::string& series, double seconds, double mean) {
  BenchPoint p;
  p.renderer = "ours";
  p.series = series;
  p.setting = series;
  p.processSeconds = seconds;
  p.renderSeconds = seconds / 2;
  p.own.mean = mean;
  return p;
}

// Monte-Carlo error falls as 1/√t: a power law is a line on log–log axes, so the interpolated
// time is exact: t = (c/e)² for e = c/√t.
TEST(BenchCurve, InterpolatesAPowerLawExactly) {
  std::vector<BenchPoint> s;
  for (double t : {0.1, 0.4, 1.6, 6.4}) s.push_back(point("a", t, 0.3 / std::sqrt(t)));
  const auto r = timeToReach(s, 0.25, BenchClock::Process);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->atFirst);
  EXPECT_NEAR(r->seconds, std::pow(0.3 / 0.25, 2), 1e-12);
  const auto render = timeToReach(s, 0.25, BenchClock::Render);  // the render clock is half the process's
  ASSERT_TRUE(render);
  EXPECT_NEAR(render->seconds, 0.5 * std::pow(0.3 / 0.25, 2), 1e-12);
}

TEST(BenchCurve, FirstPointAlreadyBelowIsAnUpperBound) {
  std::vector<BenchPoint> s{point("a", 2.0, 0.1), point("a", 1.0, 0.2)};  // out of order on purpose
  const auto r = timeToReach(s, 0.5, BenchClock::Process);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->atFirst);
  EXPECT_DOUBLE_EQ(r->seconds, 1.0);
}

TEST(BenchCurve, NotReachedAndUnmeasuredPoints) {
  std::vector<BenchPoint> s{point("a", 1.0, 2.0), point("a", 2.0, 1.5), point("a", 3.0, -1)};  // -1: not measured
  EXPECT_FALSE(timeToReach(s, 1.0, BenchClock::Process));
  EXPECT_FALSE(timeToReach({}, 1.0, BenchClock::Process));
}

// A noisy sweep that rises again after the crossing: the first crossing counts.
TEST(BenchCurve, FirstCrossingCounts) {
  std::vector<BenchPoint> s{point("a", 1.0, 1.0), point("a", 4.0, 0.25), point("a", 16.0, 0.4)};
  const auto r = timeToReach(s, 0.5, BenchClock::Process);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->seconds, 2.0, 1e-12);  // halfway in log error (1 → 0.25) is halfway in log time (1 → 4)
}

TEST(BenchCurve, RendererReachIsItsFastestSeries) {
  std::vector<BenchPoint> pts{point("slow", 1.0, 1.0), point("slow", 100.0, 0.01), point("fast", 1.0, 1.0), point("fast", 4.0, 0.25)};
  BenchPoint other = point("pov", 0.1, 0.01);
  other.renderer = "POV-Ray";
  pts.push_back(other);
  const auto r = rendererReach(pts, "ours", 0.5, BenchClock::Process);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->seconds, 2.0, 1e-12);  // "fast"; "slow" needs 10 s
  EXPECT_FALSE(rendererReach(pts, "nobody", 0.5, BenchClock::Process));
}

TEST(BenchCurve, GeometricMeanAndMedian) {
  EXPECT_NEAR(geometricMean({2.0, 8.0}), 4.0, 1e-12);
  EXPECT_NEAR(geometricMean({2.0, std::nan(""), 8.0, 0.0, -1.0}), 4.0, 1e-12);  // only finite positive values count
  EXPECT_TRUE(std::isnan(geometricMean({std::nan("")})));
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_THROW(median({}), std::invalid_argument);
}

TEST(BenchCurve, CsvQuotesFieldsWithCommas) {
  BenchPoint p = point("ours, N = 8", 1.5, 0.25);
  p.setting = "say \"hi\"";
  const std::string csv = benchCsv({p});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "renderer,series,setting,cost,process_s,render_s,repeats,mean_de00_own,p99_de00_own,relmse_own,"
            "mean_de00_ours_ref,p99_de00_ours_ref,relmse_ours_ref");
  EXPECT_NE(csv.find("ours,\"ours, N = 8\",\"say \"\"hi\"\"\",0,1.500000,0.750000,1,0.25,"), std::string::npos) << csv;
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(BenchPlot, EscapesTextAndDrawsEveryValidPoint) {
  LogLogPlot p;
  p.title = "a <b> & c";
  p.guides = {1.0, 0.5};
  p.series = {{"<ours>", "#123456", false, {{0.1, 1.0}, {1.0, 0.1}, {10.0, 0.01}}},
              {"pov", "#654321", true, {{0.5, 0.2}, {0.0, 0.3}, {2.0, std::nan("")}}}};  // two invalid points left out
  const std::string svg = logLogSvg(p);
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; c"), std::string::npos);
  EXPECT_NE(svg.find("&lt;ours&gt;"), std::string::npos);
  EXPECT_EQ(count(svg, "<circle"), 4u);
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_EQ(count(svg, "stroke-dasharray=\"6 4\""), 2u);  // the dashed series and its legend line
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
}

// No point at all (compare bench --references-only), or none a log axis can show: an empty frame
// with one decade on each axis, every coordinate finite (it was ∞ cast to int).
TEST(BenchPlot, WithoutPointsDrawsAnEmptyFrame) {
  for (const std::vector<std::pair<double, double>>& pts :
       {std::vector<std::pair<double, double>>{}, std::vector<std::pair<double, double>>{{0.0, 1.0}, {-1.0, std::nan("")}}}) {
    LogLogPlot p;
    p.title = "empty";
    p.series = {{"ours", "#123456", false, pts}};
    const std::string svg = logLogSvg(p);
    EXPECT_EQ(count(svg, "<circle"), 0u);
    EXPECT_EQ(svg.find("inf"), std::string::npos) << svg;
    EXPECT_EQ(svg.find("nan"), std::string::npos) << svg;
    EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
  }
}

}  // namespace
