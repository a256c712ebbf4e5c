// Run time against error: the measured points of a settings sweep, the time a renderer needs to
// reach an error, the geometric mean of time ratios, and the CSV written beside a bench page.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace spectral::compare {

// An image's error against a reference (compare/lib/image_metrics.h's figures).
struct BenchError {
  double mean = -1, p99 = -1, relMse = -1;  // mean and 99th percentile of ΔE00; relMSE; < 0: not measured
};

// One setting of one renderer, run `repeats` times: the medians of its times and its error.
struct BenchPoint {
  std::string renderer;  // "ours", "POV-Ray": the curves a reach compares
  std::string series;    // one curve of the plot: "ours, N = 8", "POV-Ray grid", "POV-Ray adaptive"
  std::string setting;   // what was run: "16 spp", "+AM2 +A0.1 +R3"
  double cost = 0;       // the sweep's order within its series (samples per pixel, or POV-Ray's depth)
  double processSeconds = 0;  // wall time of the whole process, start-up and image write included
  double renderSeconds = 0;   // the render alone, as the renderer reports it
  int repeats = 1;
  BenchError own;   // against the renderer's own converged render (its noise alone)
  BenchError ours;  // against our converged reference (noise and model difference); ours: = own
};

// The time a series needs to reach mean ΔE00 ≤ threshold (against its own converged render): the
// points in order of time, interpolated on log time against log error between the last point
// above the threshold and the first at or below it. `atFirst`: the cheapest point is already
// below, so the time is an upper bound. Unset: no point reaches it.
struct Reach {
  double seconds = 0;
  bool atFirst = false;
};
enum class BenchClock { Process, Render };
std::optional<Reach> timeToReach(const std::vector<BenchPoint>& series, double threshold, BenchClock clock);

// The fastest of a renderer's series (all points with that renderer name, grouped by series).
std::optional<Reach> rendererReach(const std::vector<BenchPoint>& points, const std::string& renderer, double threshold,
                                   BenchClock clock);

// exp(mean(log x)) over the finite positive values; NaN when there are none.
double geometricMean(const std::vector<double>& values);

// Median of a non-empty list (the mean of the middle two for an even count).
double median(std::vector<double> values);

// One header line, then one line per point; fields quoted where they hold a comma or quote.
std::string benchCsv(const std::vector<BenchPoint>& points);

}  // namespace spectral::compare
