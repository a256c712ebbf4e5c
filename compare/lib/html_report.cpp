#include "html_report.h"

#include <fmt/format.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "report_template.h"
#include "text_files.h"

namespace spectral::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// ---------------------------------------------------------------------------------------------
// Text

std::string num(double v, int precision = 3) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  return fmt::format("{:.{}g}", v, precision);
}

std::string percent(double fraction) {
  if (std::isnan(fraction)) return "—";
  return fmt::format("{:.3g} %", fraction * 100.0);
}

std::string seconds(double s) {
  if (!(s >= 0.0)) return "—";
  return s < 10.0 ? fmt::format("{:.2f} s", s) : fmt::format("{:.1f} s", s);
}

std::string ssimText(double v, int digits) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : num(v); }

std::string pixels(std::uint64_t n) { return fmt::format("{} pixel{}", n, n == 1 ? "" : "s"); }

// data-v attribute of a sortable cell: the number, or empty (sorts last) when there is none.
std::string sortValue(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "1e308" : "-1e308";
  return fmt::format("{:.9g}", v);
}

// SVG and CSS coordinates.
std::string f1(double v) { return fmt::format("{:.1f}", v); }
std::string f2(double v) { return fmt::format("{:.2f}", v); }

// JSON for a <script type="application/json"> block: nothing in it can close the element.
std::string scriptJson(const json& j) {
  const std::string s = j.dump(-1, ' ', true, json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '<')
      out += "\\u003c";
    else if (c == '>')
      out += "\\u003e";
    else if (c == '&')
      out += "\\u0026";
    else if (c == '\'')
      out += "\\u0027";
    else
      out += c;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Images

std::string pngDataUri(int width, int height, int channels, const std::vector<unsigned char>& pixels) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  auto out = OIIO::ImageOutput::create("png");
  if (!out) throw std::runtime_error(fmt::format("no PNG writer in OpenImageIO: {}", OIIO::geterror()));
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  out->set_ioproxy(&proxy);
  if (!out->open("report.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !out->close())
    throw std::runtime_error(fmt::format("cannot encode a PNG for the report: {}", out->geterror()));
  const std::string_view raw(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return "data:image/png;base64," + OIIO::Strutil::base64_encode(raw);
}

unsigned char toByte(double v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// Linear → sRGB display encoding (IEC 61966-2-1), after exposure, clipped. NaN/∞ show magenta.
std::string displayPng(const RgbImage& img, double exposure) {
  const double s = std::exp2(exposure);
  std::vector<unsigned char> px(img.pixelCount() * 3);
  for (size_t p = 0; p < img.pixelCount(); ++p) {
    const float* v = &img.rgb[p * 3];
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
      px[p * 3] = 255, px[p * 3 + 1] = 0, px[p * 3 + 2] = 255;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      const double x = v[c] * s;
      px[p * 3 + c] = toByte(x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055);
    }
  }
  return pngDataUri(img.width, img.height, 3, px);
}

// The heat map's colours: OpenImageIO's "inferno" map (Smith & van der Walt's matplotlib map),
// tabulated at 256 levels. Its values are display-encoded already.
const std::vector<std::array<unsigned char, 3>>& heatLut() {
  static const std::vector<std::array<unsigned char, 3>> lut = [] {
    OIIO::ImageBuf ramp(OIIO::ImageSpec(256, 1, 1, OIIO::TypeDesc::FLOAT));
    for (int i = 0; i < 256; ++i) {
      const float v = static_cast<float>(i) / 255.0f;
      ramp.setpixel(i, 0, &v, 1);
    }
    OIIO::ImageBuf mapped = OIIO::ImageBufAlgo::color_map(ramp, 0, "inferno");
    if (mapped.has_error() || mapped.nchannels() < 3)
      throw std::runtime_error("OpenImageIO has no 'inferno' colour map: " + mapped.geterror());
    std::vector<std::array<unsigned char, 3>> t(256);
    for (int i = 0; i < 256; ++i) {
      float c[3];
      mapped.getpixel(i, 0, c, 3);
      t[i] = {toByte(c[0]), toByte(c[1]), toByte(c[2])};
    }
    return t;
  }();
  return lut;
}

std::array<unsigned char, 3> heatColor(double fraction) {
  const int i = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 255.0));
  return heatLut()[static_cast<size_t>(i)];
}

std::string cssColor(const std::array<unsigned char, 3>& c) { return fmt::format("#{:02x}{:02x}{:02x}", c[0], c[1], c[2]); }

// NaN pixels (left out of the statistics) are shown in cyan, which inferno never reaches.
std::string heatPng(const ImageComparison& c, double heatMax) {
  std::vector<unsigned char> px(static_cast<size_t>(c.width) * c.height * 3);
  for (size_t p = 0; p < c.deltaEMap.size(); ++p) {
    const float v = c.deltaEMap[p];
    const std::array<unsigned char, 3> col =
        std::isfinite(v) ? heatColor(v / heatMax) : std::array<unsigned char, 3>{0, 255, 255};
    std::memcpy(&px[p * 3], col.data(), 3);
  }
  return pngDataUri(c.width, c.height, 3, px);
}

std::string floatsBase64(const std::vector<float>& v) {
  return OIIO::Strutil::base64_encode(
      std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float)));
}

std::string colorBarGradient() {
  std::string g = "linear-gradient(to right";
  for (int i = 0; i <= 16; ++i) g += fmt::format(", {} {}%", cssColor(heatColor(i / 16.0)), i * 100 / 16);
  return g + ")";
}

// ---------------------------------------------------------------------------------------------
// The views the templates are filled from (reports/templates/*.html): data only, no markup.

json verdictView(const Agreement& a, const Verdict& v) {
  if (!a.any()) return {{"class", "unchecked"}, {"text", "NO LIMITS"}};
  return {{"class", v.pass ? "pass" : "fail"}, {"text", v.pass ? "PASS" : "FAIL"}};
}

json chipsView(const ImageComparison& c, const Agreement& a) {
  json chips = json::array();
  auto chip = [&](const std::string& name, const std::string& value, const std::optional<double>& limit, bool atMost,
                  double raw) {
    json j = {{"name", name}, {"value", value}};
    if (limit) {
      const bool ok = std::isfinite(raw) ? (atMost ? raw <= *limit : raw >= *limit) : (!atMost && raw > 0);
      j[ok ? "ok" : "bad"] = true;
      j["limit"] = fmt::format("{} {}", atMost ? "≤" : "≥", num(*limit, 4));
    }
    chips.push_back(std::move(j));
  };
  chip("mean ΔE00", num(c.deltaE.mean), a.maxMeanDeltaE, true, c.deltaE.mean);
  chip("p99 ΔE00", num(c.deltaE.p99), a.maxP99DeltaE, true, c.deltaE.p99);
  chip("max ΔE00", num(c.deltaE.max), a.maxMaxDeltaE, true, c.deltaE.max);
  chip("ΔE00 > " + num(c.deltaE.threshold), percent(c.deltaE.fractionOver), a.maxFractionOver, true,
       c.deltaE.fractionOver);
  chip("PSNR", num(c.psnr, 4) + " dB", a.minPsnr, false, c.psnr);
  chip("SSIM", ssimText(c.ssim, 4), a.minSsim, false, c.ssim);
  chip("relMSE", num(c.relMse), std::nullopt, true, c.relMse);
  return chips;
}

json errorStatsView(const ImageComparison& c) {
  json rows = json::array();
  auto row = [&](const char* name, auto get) {
    rows.push_back({{"name", name}, {"de", get(c.deltaE)}, {"abs", get(c.absolute)}, {"rel", get(c.relative)}});
  };
  row("mean", [](const ErrorStats& s) { return num(s.mean, 4); });
  row("p50", [](const ErrorStats& s) { return num(s.p50, 4); });
  row("p95", [](const ErrorStats& s) { return num(s.p95, 4); });
  row("p99", [](const ErrorStats& s) { return num(s.p99, 4); });
  row("max", [](const ErrorStats& s) { return num(s.max, 4); });
  row("threshold", [](const ErrorStats& s) { return num(s.threshold, 4); });
  row("pixels over", [](const ErrorStats& s) { return percent(s.fractionOver); });
  return rows;
}

json imageStatsView(const ImageComparison& c) {
  return json::array({
      {{"name", "MSE"}, {"value", num(c.mse, 4)}},
      {{"name", "relMSE"}, {"value", num(c.relMse, 4)}},
      {{"name", "PSNR"}, {"value", num(c.psnr, 5) + " dB" + (std::isinf(c.psnr) ? " (identical)" : "")}},
      {{"name", "SSIM"}, {"value", ssimText(c.ssim, 5)}},
      {{"name", "pixels"}, {"value", fmt::format("{} × {} = {}", c.width, c.height, c.pixels)}},
      {{"name", "NaN / ∞ pixels"}, {"value", std::to_string(c.nonFinitePixels)}, {"bad", c.nonFinitePixels > 0}},
  });
}

json checksView(const Verdict& v) {
  json checks = json::array();
  for (const auto& c : v.checks) {
    // judge() ends each check with " ✓" or " ✗"; the list draws its own marks.
    const bool bad = c.ends_with(" ✗");
    const bool marked = bad || c.ends_with(" ✓");
    checks.push_back({{"bad", bad}, {"text", marked ? c.substr(0, c.size() - std::strlen(" ✗")) : c}});
  }
  return checks;
}

json histogramView(const ErrorStats& s, double heatMax) {
  const Histogram& h = s.histogram;
  const int n = static_cast<int>(h.counts.size());
  constexpr double W = 620, H = 210, ml = 52, mr = 46, mt = 12, mb = 38;
  const double pw = W - ml - mr, ph = H - mt - mb;
  std::uint64_t top = h.overflow;
  for (auto v : h.counts) top = std::max(top, v);
  const double logTop = std::log10(1.0 + static_cast<double>(std::max<std::uint64_t>(top, 1)));
  auto yOf = [&](std::uint64_t count) { return mt + ph - ph * std::log10(1.0 + static_cast<double>(count)) / logTop; };
  const double bw = pw / (n + 1.5);  // the last 1.5 slots: a gap and the overflow bar
  auto xOf = [&](double value) { return ml + (value - h.lo) / (h.hi - h.lo) * bw * n; };

  json v = {{"w", fmt::format("{}", W)}, {"h", fmt::format("{}", H)}};
  json& grid = v["grid"] = json::array();  // y grid: powers of ten
  for (double p = 1; p <= static_cast<double>(top) * 1.0001; p *= 10) {
    const double y = yOf(static_cast<std::uint64_t>(p));
    grid.push_back({{"x1", f1(ml)}, {"x2", f1(ml + pw)}, {"y", f1(y)}, {"tx", f1(ml - 6)}, {"ty", f1(y + 4)},
                    {"text", p >= 1e6 ? fmt::format("1e{}", static_cast<int>(std::lround(std::log10(p))))
                                      : fmt::format("{:g}", p)}});
  }
  json& bars = v["bars"] = json::array();
  for (int i = 0; i < n; ++i) {
    const double lo = h.lo + i * h.binWidth(), hi = lo + h.binWidth();
    const std::uint64_t cnt = h.counts[static_cast<size_t>(i)];
    const double y = yOf(cnt);
    bars.push_back({{"x", f2(ml + i * bw + 0.5)}, {"y", f2(y)}, {"w", f2(std::max(bw - 1.0, 0.5))},
                    {"h", f2(mt + ph - y)}, {"fill", cssColor(heatColor((lo + hi) * 0.5 / heatMax))},
                    {"lo", num(lo)}, {"hi", num(hi)}, {"count", pixels(cnt)}});
  }
  const double yo = yOf(h.overflow);
  v["overflow"] = {{"x", f2(ml + (n + 0.5) * bw)}, {"y", f2(yo)}, {"w", f2(bw)}, {"h", f2(mt + ph - yo)},
                   {"hi", num(h.hi)}, {"count", pixels(h.overflow)}, {"tx", f1(ml + (n + 1.0) * bw)},
                   {"ty", f1(std::min(yo, mt + ph) - 4)}};
  v["axis"] = {{"x1", f1(ml)}, {"x2", f1(ml + pw)}, {"y", f1(mt + ph)}};
  json& xticks = v["xticks"] = json::array();  // five ticks
  for (int i = 0; i <= 5; ++i) {
    const double x = h.lo + (h.hi - h.lo) * i / 5.0;
    xticks.push_back({{"x", f1(xOf(x))}, {"y", f1(mt + ph + 16)}, {"text", num(x)}});
  }
  v["labels"] = {{"x", f1(ml + pw / 2)}, {"y", f1(H - 4)}, {"ym", f1(mt + ph / 2)}};
  json& markers = v["markers"] = json::array();
  auto marker = [&](double x, const char* cls, const std::string& text) {
    if (!std::isfinite(x) || x < h.lo || x > h.hi) return;
    markers.push_back({{"cls", cls}, {"x", f1(xOf(x))}, {"y1", f1(mt)}, {"y2", f1(mt + ph)}, {"tx", f1(xOf(x) + 3)},
                       {"ty", f1(mt + 10)}, {"text", text}});
  };
  marker(s.threshold, "thr", "threshold " + num(s.threshold));
  marker(s.p99, "p99", "p99");
  return v;
}

json colorBarView(double heatMax, double threshold) {
  json v = {{"gradient", colorBarGradient()}, {"max", num(heatMax)}, {"ticks", json::array()}};
  for (int i = 0; i <= 4; ++i) v["ticks"].push_back({{"left", std::to_string(i * 25)}, {"text", num(heatMax * i / 4.0)}});
  if (std::isfinite(threshold) && threshold > 0 && threshold < heatMax)
    v["thr"] = {{"left", f2(100.0 * threshold / heatMax)}, {"value", num(threshold)}};
  return v;
}

json fidelityView(const FidelityTable& table) {
  if (table.items.empty()) return nullptr;
  int counts[3] = {0, 0, 0};
  json items = json::array();
  for (const auto& r : table.items) {
    ++counts[std::clamp(static_cast<int>(r.level), 0, 2)];
    items.push_back({{"feature", r.feature}, {"level", fidelityName(r.level)}, {"note", r.note}});
  }
  json summary = json::array();
  for (int i = 0; i < 3; ++i) summary.push_back({{"level", fidelityName(static_cast<Fidelity>(i))}, {"count", counts[i]}});
  return {{"counts", summary}, {"items", items}};
}

json settingsView(const RenderInfo& r, const RgbImage& img, const char* letter) {
  json rows = json::array();
  if (!r.source.empty() || !img.source.empty())
    rows.push_back({{"k", "image"}, {"v", r.source.empty() ? img.source : r.source}, {"path", true}});
  rows.push_back({{"k", "size"}, {"v", fmt::format("{} × {}", img.width, img.height)}});
  if (!img.encoding.empty()) rows.push_back({{"k", "values"}, {"v", img.encoding}});
  for (const auto& [k, v] : r.settings) rows.push_back({{"k", k}, {"v", v}});
  if (!r.command.empty()) rows.push_back({{"k", "command"}, {"v", r.command}, {"code", true}});
  return {{"letter", letter}, {"label", r.label}, {"time", seconds(r.seconds)}, {"rows", rows}};
}

json messagesView(const RenderInfo& a, const RenderInfo& b) {
  json m = json::array();
  for (const RenderInfo* r : {&a, &b}) {
    if (r->messages.empty()) continue;
    const auto lines = std::count(r->messages.begin(), r->messages.end(), '\n');
    m.push_back({{"label", r->label}, {"open", lines <= 40}, {"text", r->messages},
                 {"lines", fmt::format("{} line{}", lines + 1, lines == 0 ? "" : "s")}});
  }
  return m;
}

json nonEmpty(const std::string& s) { return s.empty() ? json(nullptr) : json(s); }

}  // namespace

// ---------------------------------------------------------------------------------------------

const char* rowStatusName(RowStatus s) {
  switch (s) {
    case RowStatus::Pass: return "pass";
    case RowStatus::Fail: return "fail";
    case RowStatus::Unchecked: return "unchecked";
    case RowStatus::Error: return "error";
  }
  return "error";
}

std::string comparisonPageHtml(const ReportPage& page, const RgbImage& test, const RgbImage& reference,
                               const ImageComparison& c, const Agreement& agreement, const Verdict& verdict,
                               const ReportOptions& options) {
  if (test.width != c.width || test.height != c.height || reference.width != c.width || reference.height != c.height)
    throw std::invalid_argument("report: the images are not the ones that were compared (sizes differ)");
  const double heatMax = options.heatMax > 0 ? options.heatMax : c.deltaE.histogram.hi;
  const std::string labelA = page.test.label.empty() ? "A" : page.test.label;
  const std::string labelB = page.reference.label.empty() ? "B" : page.reference.label;

  // The page script's data (comparison.js): sizes, labels, exposure, the linear pixel values.
  json data;
  data["width"] = c.width;
  data["height"] = c.height;
  data["labelA"] = labelA;
  data["labelB"] = labelB;
  data["heatMax"] = heatMax;
  data["displayExposure"] = options.displayExposure;
  data["exposure"] = c.exposure;
  if (!options.embedPixelValues)
    data["valuesNote"] = "The linear values were not embedded (--no-pixel-values).";
  else if (c.pixels > options.maxEmbeddedPixels)
    data["valuesNote"] = fmt::format("The linear values were not embedded: the image has more than {} pixels.",
                                     options.maxEmbeddedPixels);
  else {
    data["pixelsA"] = floatsBase64(test.rgb);
    data["pixelsB"] = floatsBase64(reference.rgb);
    data["deltaE"] = floatsBase64(c.deltaEMap);
  }

  const std::string w = std::to_string(c.width), h = std::to_string(c.height);
  json notes = json::array();
  for (const auto& n : page.notes) notes.push_back({{"text", n}});
  const json view = {
      {"doc_title", page.title + " · compare"},
      {"title", page.title},
      {"index_href", nonEmpty(page.indexHref)},
      {"scene_file", nonEmpty(page.sceneFile)},
      {"description", nonEmpty(page.description)},
      {"verdict", verdictView(agreement, verdict)},
      {"chips", chipsView(c, agreement)},
      {"has_notes", !page.notes.empty()},
      {"notes", notes},
      {"label_a", labelA},
      {"label_b", labelB},
      {"thumbs",
       json::array({
           {{"mode", "a"}, {"letter", "A"}, {"label", labelA}, {"alt", "A: " + labelA}, {"time", seconds(page.test.seconds)},
            {"png", displayPng(test, options.displayExposure)}, {"width", w}, {"height", h}},
           {{"mode", "b"}, {"letter", "B"}, {"label", labelB}, {"alt", "B: " + labelB},
            {"time", seconds(page.reference.seconds)}, {"png", displayPng(reference, options.displayExposure)},
            {"width", w}, {"height", h}},
           {{"mode", "e"}, {"letter", "Δ"}, {"err", true}, {"label", "per-pixel ΔE00"}, {"alt", "ΔE00 heat map"},
            {"png", heatPng(c, heatMax)}, {"width", w}, {"height", h},
            {"colorbar", colorBarView(heatMax, c.deltaE.threshold)}},
       })},
      {"error_stats", errorStatsView(c)},
      {"image_stats", imageStatsView(c)},
      {"agreed", agreement.any()},
      {"checks", checksView(verdict)},
      {"reason", nonEmpty(agreement.reason)},
      {"hist", histogramView(c.deltaE, heatMax)},
      {"fidelity", fidelityView(page.fidelity)},
      {"fidelity_of", page.fidelityOf},
      {"settings", json::array({settingsView(page.test, test, "A"), settingsView(page.reference, reference, "B")})},
      {"messages", messagesView(page.test, page.reference)},
      {"conventions",
       fmt::format("Both images are linear {} (white {}), compared after an exposure of {:+g} stops: "
                   "linear 1 is the diffuse white, XYZ of the white with Y = 1 and L* = 100. ΔE00 is "
                   "CIEDE2000 (kL = kC = kH = 1) of CIELAB relative to that white. SSIM is on "
                   "luminance Y with dynamic range 1 (Wang et al. 2004, 11×11 Gaussian, σ = 1.5). "
                   "PSNR peak = 1. relMSE = mean (A−B)²/(B² + 0.01). Shown images: sRGB encoding "
                   "after {:+g} stops, clipped.",
                   c.colorSpace, c.whiteName, c.exposure, options.displayExposure)},
      {"data", scriptJson(data)},
      {"css", readTemplate("report.css")},
      {"js", readTemplate("comparison.js")},
  };
  return renderTemplate("comparison.html", view);
}

IndexRow indexRow(const ReportPage& page, const ImageComparison& c, const Agreement& agreement,
                  const Verdict& verdict, std::string href) {
  IndexRow r;
  r.name = page.title;
  r.href = std::move(href);
  r.status = !agreement.any() ? RowStatus::Unchecked : verdict.pass ? RowStatus::Pass : RowStatus::Fail;
  for (const auto& f : verdict.failures) r.message += (r.message.empty() ? "" : "; ") + f;
  r.meanDeltaE = c.deltaE.mean;
  r.p99DeltaE = c.deltaE.p99;
  r.maxDeltaE = c.deltaE.max;
  r.fractionOver = c.deltaE.fractionOver;
  r.threshold = c.deltaE.threshold;
  r.psnr = c.psnr;
  r.ssim = c.ssim;
  r.relMse = c.relMse;
  r.secondsTest = page.test.seconds;
  r.secondsReference = page.reference.seconds;
  r.reference = page.referenceName;
  return r;
}

SceneReport writeSceneReport(const fs::path& dir, const std::string& stem, const ReportPage& page,
                             const RgbImage& test, const RgbImage& reference, const CompareOptions& compare,
                             const Agreement& agreement, const ReportOptions& options) {
  if (stem.empty() || stem.find('/') != std::string::npos || stem == "." || stem == "..")
    throw std::invalid_argument(fmt::format("report file stem '{}' must be a plain file name", stem));
  SceneReport r;
  r.comparison = compareImages(test, reference, compare);
  r.verdict = judge(r.comparison, agreement);
  const std::string html = comparisonPageHtml(page, test, reference, r.comparison, agreement, r.verdict, options);
  const std::string json = comparisonJson(r.comparison, agreement, r.verdict);
  writeFilesAtomically({{dir / (stem + ".json"), json}, {dir / (stem + ".html"), html}});
  r.row = indexRow(page, r.comparison, agreement, r.verdict, stem + ".html");
  return r;
}

IndexRow errorRow(std::string name, std::string message, std::string href) {
  IndexRow r;
  r.name = std::move(name);
  r.href = std::move(href);
  r.status = RowStatus::Error;
  r.message = std::move(message);
  return r;
}

std::string indexPageHtml(const std::string& title, const std::vector<IndexRow>& rows, const std::string& testLabel,
                          const std::string& referenceLabel) {
  int counts[4] = {0, 0, 0, 0};
  json body = json::array();
  int order = 0;
  for (const auto& r : rows) {
    ++counts[static_cast<int>(r.status)];
    const int rank = r.status == RowStatus::Error ? 0 : r.status == RowStatus::Fail ? 1
                                                    : r.status == RowStatus::Unchecked ? 2 : 3;
    json cells = json::array();
    auto cell = [&](double v, const std::string& text) { cells.push_back({{"v", sortValue(v)}, {"text", text}}); };
    cell(r.meanDeltaE, num(r.meanDeltaE));
    cell(r.p99DeltaE, num(r.p99DeltaE));
    cell(r.maxDeltaE, num(r.maxDeltaE));
    cell(r.fractionOver, percent(r.fractionOver));
    cell(r.psnr, std::isnan(r.psnr) ? "—" : num(r.psnr, 4) + " dB");
    cell(r.ssim, ssimText(r.ssim, 4));
    cell(r.relMse, num(r.relMse));
    cells.push_back({{"v", r.reference}, {"text", r.reference.empty() ? "—" : r.reference}});
    cell(r.secondsTest >= 0 ? r.secondsTest : std::nan(""), seconds(r.secondsTest));
    cell(r.secondsReference >= 0 ? r.secondsReference : std::nan(""), seconds(r.secondsReference));
    cells.push_back({{"v", std::to_string(order)}, {"text", std::to_string(order + 1)}});
    body.push_back({{"status", rowStatusName(r.status)}, {"name", r.name}, {"href", nonEmpty(r.href)},
                    {"message", nonEmpty(r.message)}, {"rank", std::to_string(rank)}, {"cells", cells}});
    ++order;
  }
  double threshold = std::nan("");
  for (const auto& r : rows)
    if (std::isfinite(r.threshold)) {
      threshold = r.threshold;
      break;
    }
  // pass and fail always, unchecked and error when there are any.
  json summary = json::array();
  for (RowStatus s : {RowStatus::Pass, RowStatus::Fail, RowStatus::Unchecked, RowStatus::Error})
    if (s == RowStatus::Pass || s == RowStatus::Fail || counts[static_cast<int>(s)])
      summary.push_back({{"status", rowStatusName(s)}, {"count", std::to_string(counts[static_cast<int>(s)])}});
  const json view = {
      {"doc_title", title},
      {"title", title},
      {"summary", summary},
      {"count", std::to_string(rows.size())},
      {"label_a", testLabel},
      {"label_b", referenceLabel},
      {"threshold", num(threshold)},
      {"rows", body},
      {"css", readTemplate("report.css")},
      {"js", readTemplate("index.js")},
  };
  return renderTemplate("index.html", view);
}

}  // namespace spectral::compare
