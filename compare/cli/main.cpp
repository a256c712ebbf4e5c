// compare: measures how far two renders are apart and writes a self-contained HTML report.
//
// Subcommands register here, one line each. `images` lives in this file; `run SCENE -o DIR` and
// `suite DIR -o DIR` go in cmd_run.cpp / cmd_suite.cpp (defining spectral::compare::cli::addRunCommand /
// addSuiteCommand) and are registered below.
//
// Exit codes: 0 the agreement is reached (or no limit was given), 1 error, 2 usage,
// 3 the comparison ran but missed the agreement.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>

#include "spectral/cli/run_app.h"
#include "compare/lib/html_report.h"
#include "compare/lib/text_files.h"
#include "compare/lib/image_metrics.h"
#include "spectral/io/signal_cleanup.h"
#include "spectral/mpi/process_group.h"

namespace spectral::compare::cli {

constexpr int kExitMissed = 3;
int gExitCode = 0;

void addImagesCommand(CLI::App& app);
void addRunCommand(CLI::App& app);    // cmd_run.cpp
void addSuiteCommand(CLI::App& app);  // cmd_run.cpp
void addTranslateCommand(CLI::App& app);  // cmd_run.cpp
void addBenchCommand(CLI::App& app);      // cmd_bench.cpp

void registerCommands(CLI::App& app) {
  addImagesCommand(app);
  addRunCommand(app);
  addSuiteCommand(app);
  addTranslateCommand(app);
  addBenchCommand(app);
}

namespace {

struct ImagesArgs {
  std::string a, b, out;
  CompareOptions compare;
  std::optional<double> maxMean, maxP99, maxMax, maxFraction, minSsim, minPsnr;
  double displayExposure = 0.0;
  std::string labelA, labelB, title;
  bool json = false, quiet = false, noPixels = false;
};

void printSummary(const ImageComparison& c, const RgbImage& a, const RgbImage& b, const Agreement& ag,
                  const Verdict& v) {
  auto stat = [](const char* name, const ErrorStats& s) {
    fmt::print("{:<9} mean {:<9.4g} p50 {:<9.4g} p95 {:<9.4g} p99 {:<9.4g} max {:<9.4g} > {:g}: {:.3g} %\n", name,
               s.mean, s.p50, s.p95, s.p99, s.max, s.threshold, 100.0 * s.fractionOver);
  };
  fmt::print("A  {}  {}×{}  {}\n", a.source, a.width, a.height, a.encoding);
  fmt::print("B  {}  {}×{}  {}\n", b.source, b.width, b.height, b.encoding);
  fmt::print("space {} (white {}), exposure {:+g} stops; {} pixels, {} NaN/∞\n", c.colorSpace, c.whiteName,
             c.exposure, c.pixels, c.nonFinitePixels);
  stat("ΔE00", c.deltaE);
  stat("absolute", c.absolute);
  stat("relative", c.relative);
  fmt::print("MSE {:.4g}  relMSE {:.4g}  PSNR {} dB  SSIM {:.5f}\n", c.mse, c.relMse,
             std::isinf(c.psnr) ? std::string("∞") : fmt::format("{:.4g}", c.psnr), c.ssim);
  if (!ag.any()) {
    fmt::print("agreement: no limits given\n");
    return;
  }
  fmt::print("agreement: {}\n", v.pass ? "PASS" : "FAIL");
  for (const auto& check : v.checks) fmt::print("  {}\n", check);
}

void runImages(const ImagesArgs& args) {
  Agreement ag;
  ag.maxMeanDeltaE = args.maxMean;
  ag.maxP99DeltaE = args.maxP99;
  ag.maxMaxDeltaE = args.maxMax;
  ag.maxFractionOver = args.maxFraction;
  ag.minSsim = args.minSsim;
  ag.minPsnr = args.minPsnr;

  const RgbImage a = readRgbImage(args.a);
  const RgbImage b = readRgbImage(args.b);
  const ImageComparison c = compareImages(a, b, args.compare);
  const Verdict v = judge(c, ag);

  if (!args.out.empty()) {
    namespace fs = std::filesystem;
    const fs::path dir(args.out);
    if (fs::exists(dir) && !fs::is_directory(dir))
      throw std::runtime_error(fmt::format("-o '{}' exists and is not a folder", args.out));
    ReportPage page;
    page.title = args.title.empty() ? fmt::format("{} vs {}", fs::path(args.a).filename().string(),
                                                  fs::path(args.b).filename().string())
                                    : args.title;
    page.test.label = args.labelA.empty() ? fs::path(args.a).filename().string() : args.labelA;
    page.reference.label = args.labelB.empty() ? fs::path(args.b).filename().string() : args.labelB;
    page.test.source = args.a;
    page.reference.source = args.b;
    page.test.settings = a.metadata;
    page.reference.settings = b.metadata;
    ReportOptions ro;
    ro.displayExposure = args.displayExposure;
    ro.embedPixelValues = !args.noPixels;
    // Build everything first, then write: a failure leaves no half-written report.
    const std::string html = comparisonPageHtml(page, a, b, c, ag, v, ro);
    const std::string json = comparisonJson(c, ag, v);
    writeFilesAtomically({{dir / "metrics.json", json}, {dir / "index.html", html}});
  }
  if (args.json)
    fmt::print("{}", comparisonJson(c, ag, v));
  else if (!args.quiet)
    printSummary(c, a, b, ag, v);
  if (!args.out.empty() && !args.quiet && !args.json)
    fmt::print("report: {}\n", (std::filesystem::path(args.out) / "index.html").string());
  if (ag.any() && !v.pass) gExitCode = kExitMissed;
}

}  // namespace

void addImagesCommand(CLI::App& app) {
  auto args = std::make_shared<ImagesArgs>();
  auto* cmd = app.add_subcommand("images", "Compare two images (A = test, B = reference) and optionally write a report");
  cmd->add_option("A", args->a, "test image (ours), any format OpenImageIO reads")->required();
  cmd->add_option("B", args->b, "reference image (POV-Ray)")->required();
  cmd->add_option("-o,--out", args->out, "write DIR/index.html (the report) and DIR/metrics.json");
  cmd->add_option("--threshold", args->compare.thresholdDeltaE,
                  "ΔE00 above which a pixel counts as over the threshold")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-mean-de", args->maxMean, "fail when the mean ΔE00 is above X")->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-p99-de", args->maxP99, "fail when the 99th percentile of ΔE00 is above Y")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-de", args->maxMax, "fail when any pixel's ΔE00 is above Z")->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-fraction-over", args->maxFraction,
                  "fail when more than this fraction of pixels is over --threshold")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--min-ssim", args->minSsim, "fail when the SSIM is below S")->check(CLI::Range(-1.0, 1.0));
  cmd->add_option("--min-psnr", args->minPsnr, "fail when the PSNR is below P dB");
  cmd->add_option("--space", args->compare.colorSpace, "linear working space of both images")->capture_default_str();
  cmd->add_option("--exposure", args->compare.exposure, "stops applied to both images before comparing")
      ->capture_default_str();
  cmd->add_option("--display-exposure", args->displayExposure, "stops applied to the report's shown images")
      ->capture_default_str();
  cmd->add_option("--title", args->title, "report title");
  cmd->add_option("--label-a", args->labelA, "name of A in the report");
  cmd->add_option("--label-b", args->labelB, "name of B in the report");
  cmd->add_flag("--no-pixel-values", args->noPixels, "do not embed the linear values (smaller report, no inspector)");
  cmd->add_flag("--json", args->json, "print the metrics as JSON");
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing");
  cmd->footer("Exit status: 0 agreement reached or no limit given, 1 error, 2 usage, 3 agreement missed.");
  cmd->callback([args] { runImages(*args); });
}

}  // namespace spectral::compare::cli

int main(int argc, char** argv) {
  spectral::installSignalCleanup();  // temporaries of the files being written go on SIGINT/SIGTERM
  // Under mpirun the ranks share a suite's scenes (spectral/mpi/work_queue.h); a plain run is one.
  spectral::initProcessGroup(argc, argv);
  const spectral::ProcessGroup& group = spectral::processGroup();
  const std::string program = group.distributed() ? "compare (" + group.label() + ")" : "compare";
  CLI::App app{"compare: measures how far two renders are apart and writes a self-contained HTML report"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "compare 0.1.0");
  spectral::compare::cli::registerCommands(app);
  const auto status = spectral::cli::runApp(app, program.c_str(), argc, argv);
  const int rc = status ? *status : spectral::compare::cli::gExitCode;
  // An error (1) on one rank ends the whole job, so that no rank waits for it; a missed agreement
  // (3) is a result, returned after a normal end.
  if (rc == 1 && group.distributed()) spectral::abortProcessGroup(rc);
  spectral::finalizeProcessGroup();
  return rc;
}
