// A self-contained SVG plot on log–log axes (run time against error): one polyline with markers
// per series, dashed horizontal guides at given errors. Text is escaped; nothing is fetched.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace spectral::compare {

struct PlotSeries {
  std::string name;
  std::string colour;   // any SVG colour ("#1f77b4")
  bool dashed = false;  // drawn dashed (e.g. a renderer against another's reference)
  std::vector<std::pair<double, double>> points;  // (x, y), both > 0; others are left out
};

struct LogLogPlot {
  std::string title, xLabel, yLabel;
  std::vector<double> guides;  // y values drawn as dashed horizontal lines, labelled
  std::vector<PlotSeries> series;
  int width = 860, height = 400;  // the legend takes the right 300 px
};

// The <svg> element. Axes span the data (and the guides) widened to whole decades' 1-2-5 ticks.
std::string logLogSvg(const LogLogPlot& plot);

}  // namespace spectral::compare
