// Self-contained HTML reports: one page per comparison (two renders, their error, metrics,
// fidelity table, settings, run times, messages) and an index page with one row per scene.
//
// Pages embed everything (PNG images as data: URIs, the linear pixel values as base64 Float32
// arrays, CSS and JS inline) and read nothing at view time, so they work offline and can be mailed.
// The pages are mustache templates read at run time from reports/templates/ in the source tree
// (report_template.h), filled from a JSON view built here: this file holds data, the templates
// hold the markup. Every string that comes from outside (scene names, settings, notes, renderer
// messages) is HTML-escaped by the template engine; callers pass plain text.
#pragma once
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "fidelity.h"
#include "image_metrics.h"
#include "report_template.h"  // escapeHtml, templatesDir

namespace spectral::compare {

// One render of the pair: what made it, how, how long it took, what it said.
struct RenderInfo {
  std::string label;    // e.g. "ours (spectral)", "POV-Ray 3.7"
  std::string source;   // image file shown
  std::string command;  // command line or argument vector, as text (optional)
  std::vector<std::pair<std::string, std::string>> settings;  // shown in this order
  // Wall-clock time of the render alone, measured alike for both (ours: scene load, acceleration
  // structure, any radiosity solve and the render, in process; POV-Ray: the parse, bounding,
  // photon, radiosity and trace times it prints, pov_times.h); < 0: not measured.
  double seconds = -1;
  std::string messages;  // the renderer's output (POV-Ray's messages), shown verbatim
};

struct ReportPage {
  std::string title;        // the scene's name
  std::string sceneFile;    // optional, shown under the title
  std::string description;  // optional: what the scene tests
  RenderInfo test;          // image A, "ours"
  RenderInfo reference;     // image B, "POV-Ray"
  FidelityTable fidelity;             // empty: the section says there is no table
  std::string fidelityOf = "POV-Ray";  // whose translation the table rates ("OpenGL", …)
  std::string referenceName = "POV-Ray";  // the reference's short name, for the index
  std::vector<std::string> notes;     // warnings worth a reader's eye
  std::string indexHref;              // link back to the index page ("" = none)
};

struct ReportOptions {
  double displayExposure = 0.0;  // stops, for the shown PNGs only (the metrics have their own)
  double heatMax = 0.0;          // ΔE00 at the top of the colour bar; 0: the ΔE histogram's upper edge
  bool embedPixelValues = true;  // embed the linear floats for the pixel inspector (37 bytes/pixel)…
  std::uint64_t maxEmbeddedPixels = 2'000'000;  // … unless the image has more pixels than this
};

// The comparison page. `test`/`reference` are the images that were compared (before exposure).
std::string comparisonPageHtml(const ReportPage& page, const RgbImage& test, const RgbImage& reference,
                               const ImageComparison& c, const Agreement& agreement, const Verdict& verdict,
                               const ReportOptions& options = {});

enum class RowStatus { Pass, Fail, Unchecked, Error };
const char* rowStatusName(RowStatus s);  // "pass", "fail", "unchecked", "error"

struct IndexRow {
  std::string name;     // scene name
  std::string href;     // its page, relative to the index ("" = no page)
  RowStatus status = RowStatus::Unchecked;
  std::string message;  // failures or the error, one line
  double meanDeltaE = std::numeric_limits<double>::quiet_NaN();
  double p99DeltaE = std::numeric_limits<double>::quiet_NaN();
  double maxDeltaE = std::numeric_limits<double>::quiet_NaN();
  double fractionOver = std::numeric_limits<double>::quiet_NaN();  // of pixels with ΔE00 > threshold
  double threshold = std::numeric_limits<double>::quiet_NaN();
  double psnr = std::numeric_limits<double>::quiet_NaN();
  double ssim = std::numeric_limits<double>::quiet_NaN();
  double relMse = std::numeric_limits<double>::quiet_NaN();
  double secondsTest = -1, secondsReference = -1;
  std::string reference;  // the reference's short name ("POV-Ray", "OpenGL", "path tracer", …)
};

IndexRow indexRow(const ReportPage& page, const ImageComparison& c, const Agreement& agreement,
                  const Verdict& verdict, std::string href);
IndexRow errorRow(std::string name, std::string message, std::string href = {});

// The index: one row per scene, sortable by any column.
std::string indexPageHtml(const std::string& title, const std::vector<IndexRow>& rows,
                          const std::string& testLabel = "ours", const std::string& referenceLabel = "the reference");

// What `compare run` / `compare suite` do per scene: compare, judge, write DIR/<stem>.html (the page)
// and DIR/<stem>.json (comparisonJson), and return everything plus the scene's index row (href
// "<stem>.html"). Nothing is written when anything fails before the files.
struct SceneReport {
  ImageComparison comparison;
  Verdict verdict;
  IndexRow row;
};
SceneReport writeSceneReport(const std::filesystem::path& dir, const std::string& stem, const ReportPage& page,
                             const RgbImage& test, const RgbImage& reference, const CompareOptions& compare,
                             const Agreement& agreement, const ReportOptions& options = {});

}  // namespace spectral::compare
