#include "bench_page.h"

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <nlohmann/json.hpp>

#include "bench_plot.h"
#include "report_template.h"

namespace spectral::compare {

using nlohmann::json;

namespace {

const char* kColours[] = {"#1f77b4", "#2ca02c", "#9467bd", "#d62728", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

std::string secondsText(double s) { return s >= 10 ? fmt::format("{:.1f} s", s) : s >= 0.1 ? fmt::format("{:.2f} s", s) : fmt::format("{:.3f} s", s); }

std::string reachText(const std::optional<Reach>& r) {
  if (!r) return "not reached";
  return (r->atFirst ? "≤ " : "") + secondsText(r->seconds);
}

std::string ratioText(double v) { return std::isfinite(v) ? fmt::format("{:.2f}×", v) : "—"; }

std::string num(double v) { return v < 0 || !std::isfinite(v) ? "—" : fmt::format("{:.4g}", v); }

std::string sortValue(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string(); }

// The plot of mean ΔE00 against one clock: a line per series (POV-Ray against our reference dashed).
std::string plotOf(const std::vector<BenchPoint>& points, BenchClock clock) {
  LogLogPlot plot;
  plot.title = clock == BenchClock::Process ? "mean ΔE00 against the whole process's wall time"
                                            : "mean ΔE00 against the render alone";
  plot.xLabel = clock == BenchClock::Process ? "whole process, wall seconds (log)" : "render alone, wall seconds (log)";
  plot.yLabel = "mean ΔE00 (log)";
  plot.guides = kBenchThresholds;
  std::map<std::string, size_t> index;
  for (const auto& p : points) {
    const double t = clock == BenchClock::Process ? p.processSeconds : p.renderSeconds;
    if (!index.count(p.series)) {
      const size_t at = plot.series.size();
      const std::string colour = kColours[index.size() % 8];  // a series and its dashed twin share it
      plot.series.push_back({p.series, colour, false, {}});
      if (p.renderer == "POV-Ray") plot.series.push_back({"↳ the same, against ours", colour, true, {}});
      index[p.series] = at;
    }
    const size_t k = index[p.series];
    plot.series[k].points.push_back({t, p.own.mean});
    if (p.renderer == "POV-Ray") plot.series[k + 1].points.push_back({t, p.ours.mean});
  }
  return logLogSvg(plot);
}

}  // namespace

double reachRatio(const std::vector<BenchPoint>& points, double threshold, BenchClock clock) {
  const auto ours = rendererReach(points, "ours", threshold, clock);
  const auto pov = rendererReach(points, "POV-Ray", threshold, clock);
  if (!ours || !pov) return std::nan("");
  return pov->seconds / ours->seconds;
}

std::string benchPageHtml(const SceneBenchResult& r, const std::string& description, const std::vector<std::string>& settings) {
  json reach = json::array();
  for (double t : kBenchThresholds) {
    json row = {{"threshold", fmt::format("{:g}", t)}};
    for (BenchClock c : {BenchClock::Process, BenchClock::Render}) {
      const std::string k = c == BenchClock::Process ? "process" : "render";
      row[k + "_ours"] = reachText(rendererReach(r.points, "ours", t, c));
      row[k + "_pov"] = reachText(rendererReach(r.points, "POV-Ray", t, c));
      row[k + "_ratio"] = ratioText(reachRatio(r.points, t, c));
    }
    reach.push_back(row);
  }
  json points = json::array();
  for (const auto& p : r.points)
    points.push_back({{"series", p.series},
                      {"setting", p.setting},
                      {"process", secondsText(p.processSeconds)},
                      {"render", secondsText(p.renderSeconds)},
                      {"mean", num(p.own.mean)},
                      {"p99", num(p.own.p99)},
                      {"relmse", num(p.own.relMse)},
                      {"mean_ours", p.renderer != "POV-Ray" ? "=" : num(p.ours.mean)},
                      {"p99_ours", p.renderer != "POV-Ray" ? "=" : num(p.ours.p99)}});
  // What the skips buy: each spp of our first series against the same with every skip off.
  json skipRows = json::array();
  for (const auto& off : r.points) {
    if (off.renderer != kOursNoSkips) continue;
    for (const auto& on : r.points)
      if (on.renderer == "ours" && on.cost == off.cost && off.series.rfind(on.series, 0) == 0)
        skipRows.push_back({{"spp", fmt::format("{:g}", on.cost)},
                            {"on", secondsText(on.processSeconds)},
                            {"off", secondsText(off.processSeconds)},
                            {"render_on", secondsText(on.renderSeconds)},
                            {"render_off", secondsText(off.renderSeconds)},
                            {"saved", fmt::format("{:.0f} %", 100.0 * (1.0 - on.renderSeconds / off.renderSeconds))},
                            {"mean_on", num(on.own.mean)},
                            {"mean_off", num(off.own.mean)}});
  }
  const json view = {{"doc_title", r.name + " · run time against error"},
                     {"title", r.name},
                     {"description", description},
                     {"csv", r.name + ".bench.csv"},
                     {"settings", settings},
                     {"notes", r.notes},
                     {"reach", reach},
                     {"points", points},
                     {"skips", r.skips},
                     {"skip_rows", skipRows},
                     {"has_skip_rows", !skipRows.empty()},
                     {"plot_process", plotOf(r.points, BenchClock::Process)},
                     {"plot_render", plotOf(r.points, BenchClock::Render)},
                     {"css", readTemplate("report.css")},
                     {"js", ""}};
  return renderTemplate("bench.html", view);
}

std::string benchIndexHtml(const std::vector<SceneBenchResult>& scenes, const std::vector<std::pair<std::string, std::string>>& failed,
                           const std::vector<std::string>& settings) {
  json rows = json::array();
  std::vector<std::vector<double>> ratios(kBenchThresholds.size() * 2);
  for (const auto& s : scenes) {
    json cells = json::array();
    size_t k = 0;
    for (BenchClock c : {BenchClock::Process, BenchClock::Render})
      for (double t : kBenchThresholds) {
        const double ratio = reachRatio(s.points, t, c);
        ratios[k++].push_back(ratio);
        const auto ours = rendererReach(s.points, "ours", t, c);
        cells.push_back({{"v", sortValue(ratio)},
                         {"text", ratioText(ratio)},
                         {"title", fmt::format("ours {}, POV-Ray {}", reachText(ours), reachText(rendererReach(s.points, "POV-Ray", t, c)))}});
      }
    rows.push_back({{"name", s.name}, {"href", s.href}, {"status", "pass"}, {"message", nullptr}, {"cells", cells},
                    {"points", std::to_string(s.points.size())}});
  }
  for (const auto& [name, message] : failed)
    rows.push_back({{"name", name}, {"href", nullptr}, {"status", "error"}, {"message", message}, {"cells", json::array()},
                    {"points", "0"}});
  json means = json::array();
  size_t k = 0;
  for (BenchClock c : {BenchClock::Process, BenchClock::Render})
    for (double t : kBenchThresholds) {
      const auto& v = ratios[k++];
      int n = 0;
      for (double x : v) n += std::isfinite(x) && x > 0;
      means.push_back({{"clock", c == BenchClock::Process ? "whole process" : "render alone"},
                       {"threshold", fmt::format("{:g}", t)},
                       {"mean", ratioText(geometricMean(v))},
                       {"scenes", std::to_string(n)}});
    }
  const json view = {{"doc_title", "run time against error"}, {"title", "run time against error"},
                     {"count", std::to_string(scenes.size() + failed.size())},
                     {"settings", settings}, {"means", means}, {"rows", rows},
                     {"css", readTemplate("report.css")}, {"js", readTemplate("index.js")}};
  return renderTemplate("bench_index.html", view);
}

}  // namespace spectral::compare
