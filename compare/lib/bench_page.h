// The pages of `compare bench`: one per scene (the time-against-error plots, the reach table, the
// points, the CSV beside it) and the suite's index (the time ratios and their geometric means).
// Markup in reports/templates/bench.html and bench_index.html (report_template.h).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "scene_bench.h"

namespace spectral::compare {

// POV-Ray's time over ours to reach a mean ΔE00 (each against its own converged render), by the
// clock; NaN unless both reach it.
double reachRatio(const std::vector<BenchPoint>& points, double threshold, BenchClock clock);

std::string benchPageHtml(const SceneBenchResult& r, const std::string& description, const std::vector<std::string>& settings);

// `failed`: (scene, error) for the scenes whose bench did not run.
std::string benchIndexHtml(const std::vector<SceneBenchResult>& scenes, const std::vector<std::pair<std::string, std::string>>& failed,
                           const std::vector<std::string>& settings);

}  // namespace spectral::compare
