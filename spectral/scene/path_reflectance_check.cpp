#include "path_reflectance_check.h"

#include <fmt/format.h>

#include "json_locator.h"
#include "json_reader.h"
#include "scene_error.h"

namespace spectral {
namespace {

// The largest value over 360–830 nm at 1 nm, and where.
std::pair<float, float> peak(const Spectrum& s) {
  float best = -1.0f, at = kLambdaMin;
  for (int l = 0; l <= static_cast<int>(kLambdaRange); ++l) {
    const float lambda = kLambdaMin + static_cast<float>(l);
    const float v = s(lambda);
    if (v > best) best = v, at = lambda;
  }
  return {best, at};
}

}  // namespace

void checkPhysicalReflectances(const Scene& scene) {
  for (const Material& m : scene.materials) {
    // Named materials are called by their key; an inline one by its JSON pointer.
    const std::string kd = (!m.name.empty() && m.name[0] == '/' ? m.name : jsonPointerAppend("/materials", m.name)) + "/kd";
    std::vector<std::pair<const Spectrum*, const char*>> parts{{&m.kd, ""}};
    if (m.kdTexture && m.kdTexture->kind == SurfaceTexture::Kind::Checker) {
      parts = {{&m.kdTexture->a, " (checker colour a)"}, {&m.kdTexture->b, " (checker colour b)"}};
    }
    for (const auto& [s, which] : parts) {
      const auto [v, lambda] = peak(*s);
      if (v > 1.0f)
        failAt(kd, fmt::format("material '{}': k_d{} reaches {:.4g} at {:.0f} nm; the path tracer takes k_d as the diffuse "
                               "reflectance ρ(λ), which must be at most 1 at every wavelength (FORMAT.md, \"Physical units\")",
                               m.name, which, v, lambda));
    }
  }
}

}  // namespace spectral
