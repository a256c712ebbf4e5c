#include "pov_physical.h"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>
#include <string>

#include "spectral/scene/physical_sources.h"

namespace spectral::compare {

bool isPhysicalAlgorithm(spectral::GlobalAlgorithm a) {
  // By name, so that "radiosity" counts as soon as the enum has it (global_settings.h).
  const std::string n = spectral::globalAlgorithmName(a);
  return n == "path" || n == "radiosity";
}

spectral::Scene povPhysicalScene(const spectral::Scene& scene) {
  spectral::Scene s = scene;
  std::erase_if(s.lights, [](const spectral::Light& l) { return l.is<spectral::AmbientLight>(); });
  for (spectral::Light& l : s.lights) l.intensity = l.intensity.scaled(std::numbers::inv_pi_v<float>);
  for (spectral::Material& m : s.materials) {
    m.ka = spectral::Spectrum::constant(0.0f);
    m.kaTexture.reset();
    m.ks = spectral::Spectrum::constant(0.0f);  // Lambertian transport: the diffuse part only
  }
  return s;
}

std::vector<bool> povPhysicalNoRadiosity(const spectral::Scene& scene, FidelityTable& fid) {
  std::vector<bool> no(scene.shapes.size(), false);
  const std::vector<int> standIn = spectral::areaLightStandIns(scene);
  for (size_t i = 0; i < standIn.size(); ++i)
    if (standIn[i] >= 0) {
      no[static_cast<size_t>(standIn[i])] = true;
      fid.add(fmt::format("{} stand-in", scene.shapes[static_cast<size_t>(standIn[i])].name), Fidelity::Exact,
              fmt::format("no_radiosity: the emitting shape of area light '{}' is seen by the camera but not gathered "
                          "(the light is counted once, by its lightlets)",
                          scene.lights[i].name));
    }
  fid.add("physical units", Fidelity::Exact,
          "lights × 1/π (POV-Ray's diffuse·I·cos θ has no 1/π); the radiosity gather (cosine-weighted mean radiance "
          "× diffuse) and emission unscaled; ambient light and k_a removed, k_s dropped (Lambertian transport)");
  return no;
}

PovRadiosity convergedPovRadiosity(const spectral::Scene& scene) {
  PovRadiosity r;
  // Measured on refscenes/cornell_path.json (refscenes/README.md, "Physical scenes").
  // These against count 1000, error_bound 0.3, pretrace_end 0.004, nearest_count 10,
  // minimum_reuse 0.005 (22× the time): mean ΔE00 0.26, p99 1.3 at 80 × 80 pixels.
  r.count = 200;
  r.errorBound = 0.5;
  r.pretraceStart = 0.08;
  r.pretraceEnd = 0.01;
  r.nearestCount = 5;
  r.lowErrorFactor = 0.5;
  r.minimumReuse = 0.015;
  // Ours counts the direct light as bounce 1; POV-Ray's recursion_limit counts the gathers
  // beyond it (1: one indirect bounce). At most 20 in POV-Ray.
  r.recursionLimit = std::clamp(scene.render.maxDepth - 1, 1, 20);
  return r;
}

}  // namespace spectral::compare
