#include "bench_curve.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <stdexcept>

namespace spectral::compare {

namespace {

double timeOf(const BenchPoint& p, BenchClock clock) {
  return clock == BenchClock::Process ? p.processSeconds : p.renderSeconds;
}

// log of an error or a time, with zero (a render identical to its reference) kept finite.
double safeLog(double v) { return std::log(std::max(v, 1e-12)); }

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

std::optional<Reach> timeToReach(const std::vector<BenchPoint>& series, double threshold, BenchClock clock) {
  std::vector<const BenchPoint*> pts;
  for (const auto& p : series)
    if (p.own.mean >= 0 && timeOf(p, clock) > 0) pts.push_back(&p);
  std::sort(pts.begin(), pts.end(), [&](const BenchPoint* a, const BenchPoint* b) { return timeOf(*a, clock) < timeOf(*b, clock); });
  for (size_t i = 0; i < pts.size(); ++i) {
    if (pts[i]->own.mean > threshold) continue;
    if (i == 0) return Reach{timeOf(*pts[0], clock), true};
    const double e0 = safeLog(pts[i - 1]->own.mean), e1 = safeLog(pts[i]->own.mean);
    const double t0 = safeLog(timeOf(*pts[i - 1], clock)), t1 = safeLog(timeOf(*pts[i], clock));
    const double f = e0 > e1 ? std::clamp((e0 - safeLog(threshold)) / (e0 - e1), 0.0, 1.0) : 1.0;
    return Reach{std::exp(t0 + f * (t1 - t0)), false};
  }
  return std::nullopt;
}

std::optional<Reach> rendererReach(const std::vector<BenchPoint>& points, const std::string& renderer, double threshold,
                                   BenchClock clock) {
  std::map<std::string, std::vector<BenchPoint>> bySeries;
  for (const auto& p : points)
    if (p.renderer == renderer) bySeries[p.series].push_back(p);
  std::optional<Reach> best;
  for (const auto& [name, series] : bySeries) {
    const auto r = timeToReach(series, threshold, clock);
    if (r && (!best || r->seconds < best->seconds)) best = r;
  }
  return best;
}

double geometricMean(const std::vector<double>& values) {
  double sum = 0;
  int n = 0;
  for (double v : values)
    if (std::isfinite(v) && v > 0) {
      sum += std::log(v);
      ++n;
    }
  return n ? std::exp(sum / n) : std::numeric_limits<double>::quiet_NaN();
}

double median(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("median of no values");
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string benchCsv(const std::vector<BenchPoint>& points) {
  std::string out =
      "renderer,series,setting,cost,process_s,render_s,repeats,mean_de00_own,p99_de00_own,relmse_own,"
      "mean_de00_ours_ref,p99_de00_ours_ref,relmse_ours_ref\n";
  for (const auto& p : points)
    out += fmt::format("{},{},{},{:g},{:.6f},{:.6f},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", csvField(p.renderer),
                       csvField(p.series), csvField(p.setting), p.cost, p.processSeconds, p.renderSeconds, p.repeats,
                       p.own.mean, p.own.p99, p.own.relMse, p.ours.mean, p.ours.p99, p.ours.relMse);
  return out;
}

}  // namespace spectral::compare
