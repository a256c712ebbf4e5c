// `compare run SCENE -o DIR` and `compare suite DIR -o DIR`: both renderers, the metrics, the report.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <numeric>
#include <optional>

#include "compare/lib/html_report.h"
#include "compare/lib/index_row_codec.h"
#include "compare/lib/text_files.h"
#include "compare/lib/gl_translate.h"
#include "compare/lib/pov_translate.h"
#include "compare/lib/scene_compare.h"
#include "compare/lib/scene_folder.h"
#include "spectral/mpi/process_group.h"
#include "spectral/mpi/work_queue.h"
#include "spectral/scene/scene_loader.h"

namespace spectral::compare::cli {

extern int gExitCode;
namespace fs = std::filesystem;

namespace {

struct RunArgs {
  std::string scene, out = "reports";
  SceneCompareOptions opt;
};

void printRow(const IndexRow& row, double ours, const std::string& refName, double ref) {
  std::printf("%-28s %-9s mean ΔE00 %7.3f  p99 %7.3f  max %7.3f  PSNR %6.2f dB  SSIM %.4f  (ours %.2f s, %s %.2f s)\n",
              row.name.c_str(), rowStatusName(row.status), row.meanDeltaE, row.p99DeltaE, row.maxDeltaE, row.psnr,
              row.ssim, ours, refName.c_str(), ref);
  if (!row.message.empty()) std::printf("    %s\n", row.message.c_str());
}

void writeIndex(const fs::path& dir, const std::string& title, const std::vector<IndexRow>& rows) {
  writeFileAtomically(dir / "index.html", indexPageHtml(title, rows));
}

int runOne(const RunArgs& a) {
  SceneCompareOptions opt = a.opt;
  opt.outDir = a.out;
  const SceneCompareResult r = compareScene(a.scene, opt);
  std::vector<IndexRow> rows{r.report.row};
  if (r.pathReport) rows.push_back(r.pathReport->row);
  writeIndex(opt.outDir, fs::path(a.scene).stem().string(), rows);
  if (!opt.quiet) {
    std::printf("fidelity of the %s reference (%s):\n%s\n", r.referenceName.c_str(),
                r.povFile.empty() ? "our own renderer" : r.povFile.c_str(), r.fidelity.format(r.referenceName).c_str());
    printRow(r.report.row, r.secondsOurs, r.referenceName, r.secondsPov);
    if (r.pathReport) printRow(r.pathReport->row, r.secondsOurs, "path tracer", r.secondsPathReference);
    std::printf("report: %s\n", (fs::path(opt.outDir) / "index.html").string().c_str());
  }
  bool fail = false;
  for (const auto& row : rows) fail |= row.status == RowStatus::Fail;
  return fail ? 3 : 0;
}

// What a scene costs to compare, roughly: pixels × samples (the order a distributed suite deals
// scenes in, costliest first, so that no rank starts a long scene last). 0 when it does not load.
double sceneCost(const fs::path& file, const SceneCompareOptions& opt) {
  try {
    const Scene s = loadScene(file.string());
    const int spp = opt.spp > 0 ? opt.spp : s.comparison && s.comparison->spp > 0 ? s.comparison->spp : s.render.spp;
    return static_cast<double>(s.camera.width) * s.camera.height * spp;
  } catch (const std::exception&) {
    return 0.0;  // its error is reported when it is compared
  }
}

std::string suiteTitle(int finished, int total) {
  return finished == total ? std::string("reference suite")
                           : fmt::format("reference suite (partial: {} of {} scenes finished)", finished, total);
}

int runSuite(const RunArgs& a) {
  const std::vector<fs::path> scenes = sceneFilesIn(a.scene);
  const int n = static_cast<int>(scenes.size());

  // One process: the scenes in name order. Under mpirun (spectral/mpi/work_queue.h): dealt out
  // one per request, costliest first; every rank writes its scenes' pages, rank 0 the index.
  const ProcessGroup& group = processGroup();
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  if (group.distributed()) {
    std::vector<double> cost;
    for (const auto& s : scenes) cost.push_back(sceneCost(s, a.opt));
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return cost[static_cast<size_t>(x)] > cost[static_cast<size_t>(y)]; });
  }
  std::vector<std::optional<std::vector<IndexRow>>> rows(static_cast<size_t>(n));
  int finished = 0;
  bool anyFail = false;
  runWorkQueue(
      group, n,
      [&](int k) {
        const fs::path& s = scenes[static_cast<size_t>(order[static_cast<size_t>(k)])];
        SceneCompareOptions opt = a.opt;
        opt.outDir = a.out;
        opt.quiet = true;
        std::vector<IndexRow> sceneRows;  // the scene's row, and a radiosity scene's path-traced one
        try {
          const SceneCompareResult r = compareScene(s, opt);
          sceneRows.push_back(r.report.row);
          if (!a.opt.quiet) printRow(r.report.row, r.secondsOurs, r.referenceName, r.secondsPov);
          if (r.pathReport) {
            sceneRows.push_back(r.pathReport->row);
            if (!a.opt.quiet) printRow(r.pathReport->row, r.secondsOurs, "path tracer", r.secondsPathReference);
          }
        } catch (const std::exception& e) {
          sceneRows = {errorRow(s.stem().string(), e.what())};
          if (!a.opt.quiet) std::printf("%-28s error     %s\n", s.stem().string().c_str(), e.what());
        }
        std::fflush(stdout);
        return encodeIndexRows(sceneRows);
      },
      [&](int k, int, const std::string& bytes) {
        std::vector<IndexRow> sceneRows = decodeIndexRows(bytes);
        for (const auto& row : sceneRows) anyFail |= row.status == RowStatus::Fail || row.status == RowStatus::Error;
        rows[static_cast<size_t>(order[static_cast<size_t>(k)])] = std::move(sceneRows);
        ++finished;
        std::vector<IndexRow> done;  // in name order, as a single process writes them
        for (const auto& r : rows)
          if (r) done.insert(done.end(), r->begin(), r->end());
        writeIndex(a.out, suiteTitle(finished, n), done);  // kept current as the suite runs
      });
  if (group.rank != 0) return 0;  // rank 0 has the verdicts
  if (!a.opt.quiet) std::printf("report: %s\n", (fs::path(a.out) / "index.html").string().c_str());
  return anyFail ? 3 : 0;
}

void addOptions(CLI::App* cmd, RunArgs* a) {
  cmd->add_option("-o,--out", a->out, "report folder")->capture_default_str();
  cmd->add_option("--spp", a->opt.spp, "samples per pixel for both renderers (0: the scene's compare.spp or render.spp)")
      ->check(CLI::Range(0, kMaxSpp));
  cmd->add_option("--threads", a->opt.threads, fmt::format("threads for both renderers, 0 (all) to {}", kMaxThreads))
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--pov-timeout", a->opt.povTimeoutSeconds, "seconds POV-Ray or glref may take per scene (a positive number)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& s) {
            double v = 0;
            size_t used = 0;
            try {
              v = std::stod(s, &used);
            } catch (const std::exception&) {
              used = 0;
            }
            if (used != s.size() || !std::isfinite(v) || !(v > 0.0))
              return "expected a positive number of seconds, got '" + s + "'";
            return std::string();
          },
          "SECONDS"));
  cmd->add_option("--povray", a->opt.povray, "the POV-Ray program")->capture_default_str();
  cmd->add_option("--glref", a->opt.glref, "the OpenGL reference program (default: the glref next to compare, else on PATH)");
  cmd->add_option_function<std::string>(
         "--reference",
         [a](const std::string& v) {
           if (v == "povray") a->opt.reference = ComparisonReference::PovRay;
           else if (v == "opengl") a->opt.reference = ComparisonReference::OpenGL;
           else a->opt.reference = ComparisonReference::RayTracer;
         },
         "the reference renderer, overriding the scene's compare.reference: povray, opengl (glref: OSMesa fixed function) "
         "or raytracer (ours, algorithm local)")
      ->check(CLI::IsMember({"povray", "opengl", "raytracer"}));
  cmd->add_option("--path-spp", a->opt.pathSpp,
                  "samples per pixel of a radiosity scene's path-traced reference (0: its compare.path_reference.spp, default 256)")
      ->check(CLI::Range(0, kMaxSpp));
  cmd->add_flag("--jitter", a->opt.jitter, "jittered sub-pixel samples in both renderers (default: the same fixed grid)");
  cmd->add_flag("-q,--quiet", a->opt.quiet, "print nothing");
  cmd->footer("Exit status: 0 every agreement reached, 1 error, 2 usage, 3 a scene missed its agreement or failed.");
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Render SCENE with ours and with its reference (POV-Ray, OpenGL or our ray tracer), compare, write DIR/index.html");
  cmd->add_option("scene", a->scene, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  addOptions(cmd, a.get());
  cmd->callback([a] {
    try {
      gExitCode = runOne(*a);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "compare: error: %s\n", e.what());
      gExitCode = 1;
    }
  });
}

// `compare translate SCENE [-o FILE]`: the POV-Ray scene and its fidelity table, nothing run.
void addTranslateCommand(CLI::App& app) {
  struct Args {
    std::string scene, out, colorSpace;
    int spp = 0;
    bool radiosity = false, opengl = false, flat = false;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("translate", "Write the POV-Ray 3.7 scene (or with --opengl the GL scene file) of SCENE and print its fidelity table");
  cmd->add_option("scene", a->scene, "scene file (JSON)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", a->out, "the .pov file to write (default: print it)");
  cmd->add_option("--color-space", a->colorSpace, "working space of the RGB colours (default: the scene's)");
  cmd->add_option("--spp", a->spp, "samples per pixel for the render options (0: the scene's)");
  cmd->add_flag("--radiosity", a->radiosity, "add POV-Ray radiosity to global_settings (diffuse interreflection)");
  cmd->add_flag("--opengl", a->opengl, "write the GL scene file of the OpenGL reference (glref) instead");
  cmd->callback([a] {
    try {
      const Scene scene = loadScene(a->scene);
      if (a->opengl) {
        GlTranslateOptions go;
        go.colorSpace = a->colorSpace;
        go.spp = a->spp;
        go.flat = std::string(globalAlgorithmName(scene.render.algorithm)) == "flat";
        const GlTranslation t = translateToGl(scene, go);
        if (a->out.empty()) {
          std::fputs(t.json.c_str(), stdout);
          std::fputs(t.fidelity.format("OpenGL").c_str(), stderr);
        } else {
          writeFileAtomically(a->out, t.json);
          std::printf("%s (%d triangles, %d lights; render it: glref %s -o OUT.exr)\n%s", a->out.c_str(), t.triangles, t.lights,
                      a->out.c_str(), t.fidelity.format("OpenGL").c_str());
        }
        gExitCode = 0;
        return;
      }
      PovTranslateOptions po;
      po.colorSpace = a->colorSpace;
      po.spp = a->spp;
      if (a->radiosity) po.radiosity = PovRadiosity{};
      const PovTranslation t = translateToPov(scene, po);
      std::string args;
      for (const auto& s : t.renderArgs) args += " " + s;
      if (a->out.empty()) {
        if (!t.images.empty())
          throw std::runtime_error(fmt::format("{}: the POV-Ray scene reads {} texture image(s); give -o FILE.pov so that "
                                               "they can be written next to it", a->scene, t.images.size()));
        std::fputs(t.sdl.c_str(), stdout);
        std::fprintf(stderr, "// povray options:%s\n%s", args.c_str(), t.fidelity.format().c_str());
      } else {
        writePovImages(t, fs::path(a->out).parent_path().empty() ? fs::path(".") : fs::path(a->out).parent_path());
        writeFileAtomically(a->out, t.sdl);
        std::printf("%s (povray options:%s)\n%s", a->out.c_str(), args.c_str(), t.fidelity.format().c_str());
      }
      gExitCode = 0;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "compare: error: %s\n", e.what());
      gExitCode = 1;
    }
  });
}

void addSuiteCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("suite", "Compare every scene of a folder; DIR/index.html has one row per scene");
  cmd->add_option("folder", a->scene, "folder of scene files")->required()->check(CLI::ExistingDirectory);
  addOptions(cmd, a.get());
  cmd->callback([a] {
    try {
      gExitCode = runSuite(*a);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "compare: error: %s\n", e.what());
      gExitCode = 1;
    }
  });
}

}  // namespace spectral::compare::cli
