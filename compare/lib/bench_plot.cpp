#include "bench_plot.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "report_template.h"  // escapeHtml

namespace spectral::compare {

namespace {

struct Axis {
  double lo = 0, hi = 0;  // log10 of the span
  double at(double v, double from, double to) const { return from + (std::log10(v) - lo) / (hi - lo) * (to - from); }
};

Axis axisOf(double minV, double maxV) {
  // No data (min +∞, max 0), or none that a log axis can show: one empty decade.
  if (!(minV > 0 && maxV >= minV && std::isfinite(maxV))) return {0, 1};
  Axis a{std::floor(std::log10(minV)), std::ceil(std::log10(maxV))};
  if (a.hi <= a.lo) a.hi = a.lo + 1;
  return a;
}

// 1, 2, 5 × 10^k inside the axis (only the decades when it spans more than three).
std::vector<double> ticks(const Axis& a) {
  std::vector<double> t;
  const bool decadesOnly = a.hi - a.lo > 3;
  for (int k = static_cast<int>(a.lo); k <= static_cast<int>(a.hi); ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      if (decadesOnly && m != 1.0) continue;
      const double v = m * std::pow(10.0, k);
      if (std::log10(v) <= a.hi + 1e-9) t.push_back(v);
    }
  return t;
}

std::string tickText(double v) { return fmt::format("{:g}", v); }

}  // namespace

std::string logLogSvg(const LogLogPlot& p) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = 0, ymin = xmin, ymax = 0;
  for (const auto& s : p.series)
    for (const auto& [x, y] : s.points)
      if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)) {
        xmin = std::min(xmin, x), xmax = std::max(xmax, x);
        ymin = std::min(ymin, y), ymax = std::max(ymax, y);
      }
  for (double g : p.guides)
    if (g > 0) ymin = std::min(ymin, g), ymax = std::max(ymax, g);
  // A little room around the data, so that no point or guide sits on the frame.
  const Axis ax = axisOf(xmin / 1.15, xmax * 1.15), ay = axisOf(ymin / 1.15, ymax * 1.15);
  const double left = 64, right = p.width - 300.0, top = 30, bottom = p.height - 46.0;
  auto X = [&](double v) { return ax.at(v, left, right); };
  auto Y = [&](double v) { return ay.at(v, bottom, top); };

  std::string o = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<title>{2}</title>\n"
      "<text x=\"{3}\" y=\"18\" font-size=\"13\" font-weight=\"bold\">{2}</text>\n",
      p.width, p.height, escapeHtml(p.title), left);
  for (double v : ticks(ax))
    o += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                     "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
                     X(v), top, bottom, bottom + 14, tickText(v));
  for (double v : ticks(ay))
    o += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>"
                     "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
                     left, Y(v), right, left - 4, Y(v) + 4, tickText(v));
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", left, top,
                   right - left, bottom - top);
  o += fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", 0.5 * (left + right), p.height - 8,
                   escapeHtml(p.xLabel));
  o += fmt::format("<text transform=\"translate(14,{:.1f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
                   0.5 * (top + bottom), escapeHtml(p.yLabel));
  for (double g : p.guides)
    if (g > 0)
      o += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#999\" stroke-dasharray=\"2 3\"/>"
                       "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\" fill=\"#777\">{5:g}</text>\n",
                       left, Y(g), right, right - 3, Y(g) - 3, g);
  double legendY = top + 8;
  for (const auto& s : p.series) {
    std::string pts;
    for (const auto& [x, y] : s.points)
      if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)) pts += fmt::format("{:.1f},{:.1f} ", X(x), Y(y));
    const std::string dash = s.dashed ? " stroke-dasharray=\"6 4\"" : "";
    o += fmt::format("<g><title>{}</title><polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"{}/>\n",
                     escapeHtml(s.name), pts, escapeHtml(s.colour), dash);
    for (const auto& [x, y] : s.points)
      if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y))
        o += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"><title>{}: {:.3g} s, {:.3g}</title></circle>\n",
                         X(x), Y(y), escapeHtml(s.colour), escapeHtml(s.name), x, y);
    o += "</g>\n";
    o += fmt::format("<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"{3}\" stroke-width=\"2\"{4}/>"
                     "<text x=\"{5}\" y=\"{6:.1f}\">{7}</text>\n",
                     right + 10, legendY, right + 34, escapeHtml(s.colour), dash, right + 40, legendY + 4, escapeHtml(s.name));
    legendY += 16;
  }
  return o + "</svg>\n";
}

}  // namespace spectral::compare
