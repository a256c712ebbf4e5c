#include "scene_analysis.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "../models/fog.h"
#include "../models/local_model.h"
#include "global_analysis.h"
#include "global_integrators.h"  // sceneTransmits
#include "path_emitters.h"

namespace spectral {

namespace {

constexpr int kGridSize = 471;  // 360–830 nm at 1 nm
using Grid = std::array<float, kGridSize>;
// Agreement demanded of a "constant" or "c·S" spectrum, relative to its peak: far below what a
// 16-bit half float output resolves (~1e-3), far above float rounding (~1e-7).
constexpr float kFlatTolerance = 1e-6f;

Grid sampleGrid(const Spectrum& s) {
  Grid g{};
  for (int i = 0; i < kGridSize; ++i) g[i] = s(kLambdaMin + static_cast<float>(i));
  return g;
}
float peakAbs(const Grid& g) {
  float m = 0.0f;
  for (float v : g) m = std::max(m, std::fabs(v));
  return m;
}

std::optional<float> flatValue(const Spectrum& s) {
  if (s.isConstant()) return s.constantValue();
  const Grid g = sampleGrid(s);
  const float tol = kFlatTolerance * peakAbs(g);
  for (float v : g)
    if (!(std::fabs(v - g[0]) <= tol)) return std::nullopt;
  return g[0];
}

// c with e = c·S (S given on the grid with its peak index), or nullopt.
std::optional<float> ratioTo(const Spectrum& e, const Grid& S, int peakIndex) {
  const Grid g = sampleGrid(e);
  const float c = g[peakIndex] / S[peakIndex];
  const float tol = kFlatTolerance * peakAbs(g);
  for (int i = 0; i < kGridSize; ++i)
    if (!(std::fabs(g[i] - c * S[i]) <= tol)) return std::nullopt;
  return c;
}

std::string counted(const std::map<std::string, int>& m) {
  std::vector<std::string> parts;
  for (const auto& [k, n] : m) parts.push_back(fmt::format("{} ×{}", k, n));
  return fmt::format("{}", fmt::join(parts, ", "));
}

}  // namespace

namespace {

// A material's reflectance-like spectra made constants; "" when they all are, else why not.
std::string reduceMaterial(Material& m) {
  auto flat = [](Spectrum& sp) -> bool {
    const auto v = flatValue(sp);
    if (!v) return false;
    sp = Spectrum::constant(*v);
    return true;
  };
  for (auto* tex : {&m.kaTexture, &m.kdTexture}) {
    if (!*tex) continue;
    if ((*tex)->kind == SurfaceTexture::Kind::Image)
      return fmt::format("material '{}' has an image texture ({})", m.name, (*tex)->path);
    SurfaceTexture t = **tex;
    if (!flat(t.a) || !flat(t.b)) return fmt::format("material '{}' has a checker colour that varies with λ", m.name);
    *tex = std::make_shared<const SurfaceTexture>(std::move(t));
  }
  if (!flat(m.ka)) return fmt::format("material '{}' has a k_a that varies with λ ({})", m.name, m.ka.describe());
  if (!flat(m.kd)) return fmt::format("material '{}' has a k_d that varies with λ ({})", m.name, m.kd.describe());
  if (!flat(m.ks)) return fmt::format("material '{}' has a k_s that varies with λ ({})", m.name, m.ks.describe());
  if (m.hasIor && m.ior.isDispersive())
    return fmt::format("material '{}' has an index of refraction that varies with λ ({})", m.name, m.ior.describe());
  return opticsVaryWithWavelength(m);  // global_analysis.h; "" when they do not
}

// Every emitted spectrum of s made its constant c, when each is zero or c·S(λ) for one S (set in
// *shape); "" then, else why not.
std::string reduceEmission(Scene& s, Spectrum* shape) {
  std::vector<std::pair<Spectrum*, std::string>> emitted;
  for (Light& l : s.lights) {
    emitted.emplace_back(&l.intensity, fmt::format("light '{}'", l.name));
    emitted.emplace_back(&l.opengl.ambient, fmt::format("light '{}' (OpenGL ambient)", l.name));
    if (l.opengl.diffuse) emitted.emplace_back(&*l.opengl.diffuse, fmt::format("light '{}' (OpenGL diffuse)", l.name));
    if (l.opengl.specular) emitted.emplace_back(&*l.opengl.specular, fmt::format("light '{}' (OpenGL specular)", l.name));
  }
  for (Material& m : s.materials) emitted.emplace_back(&m.emission, fmt::format("material '{}' (emission)", m.name));
  if (s.fog) emitted.emplace_back(&s.fog->color, "the fog colour");

  Grid S{};
  int peakIndex = -1;
  std::string shapeOwner;
  for (auto& [sp, owner] : emitted) {
    const Grid g = sampleGrid(*sp);
    if (peakAbs(g) == 0.0f) {
      *sp = Spectrum::constant(0.0f);
      continue;
    }
    if (peakIndex < 0) {
      S = g;
      peakIndex = static_cast<int>(std::max_element(S.begin(), S.end(), [](float a, float b) { return std::fabs(a) < std::fabs(b); }) -
                                   S.begin());
      *shape = *sp;
      shapeOwner = owner;
      *sp = Spectrum::constant(1.0f);
      continue;
    }
    const auto c = ratioTo(*sp, S, peakIndex);
    if (!c) return fmt::format("the spectrum of {} is not a multiple of that of {}", owner, shapeOwner);
    *sp = Spectrum::constant(*c);
  }
  return {};
}

}  // namespace

std::optional<SpectralReduction> spectralReduction(const Scene& scene, std::string* whyNot) {
  auto fail = [&](std::string why) -> std::optional<SpectralReduction> {
    if (whyNot) *whyNot = std::move(why);
    return std::nullopt;
  };
  SpectralReduction r{Spectrum::constant(1.0f), scene};
  for (Material& m : r.scene.materials)
    if (std::string why = reduceMaterial(m); !why.empty()) return fail(std::move(why));
  if (std::string why = reduceEmission(r.scene, &r.shape); !why.empty()) return fail(std::move(why));
  if (whyNot) whyNot->clear();
  return r;
}

std::optional<SurfaceReduction> surfaceReduction(const Scene& scene, std::string* whyNot) {
  auto fail = [&](std::string why) -> std::optional<SurfaceReduction> {
    if (whyNot) *whyNot = std::move(why);
    return std::nullopt;
  };
  // Whitted's and Hall's trees end at a surface that neither reflects (k_s = 0) nor transmits:
  // a camera ray that meets one is shaded there alone, as in the local algorithm.
  const GlobalAlgorithm algo = scene.render.algorithm;
  const bool tree = algo == GlobalAlgorithm::Whitted || algo == GlobalAlgorithm::Hall;
  if (algo != GlobalAlgorithm::Local && !tree)
    return fail(fmt::format("the {} algorithm gathers a pixel's light from more than the surface its camera ray meets",
                            globalAlgorithmName(algo)));
  if (!tree && sceneTransmits(scene)) return fail("light passes through surfaces: a pixel sees more than one");
  SurfaceReduction r{Spectrum::constant(1.0f), scene, {}, {}, {}};
  // The fog is blended by the renderer (SurfaceReduction::fog): its colour is not emission here.
  if (r.scene.fog && fogIsActive(*r.scene.fog)) r.fog = r.scene.fog;
  r.scene.fog.reset();
  if (std::string why = reduceEmission(r.scene, &r.shape); !why.empty()) return fail(std::move(why));
  std::vector<char> flatMaterial;
  for (Material& m : r.scene.materials) {
    Material reduced = m;
    const bool flat = reduceMaterial(reduced).empty() && (!tree || (reduced.ks.isZero() && !reduced.optics.transmits()));
    if (flat) {
      m = std::move(reduced);
      r.flatMaterials.push_back(m.name);
    }
    flatMaterial.push_back(flat ? 1 : 0);
  }
  for (const Shape& sh : scene.shapes) r.flatShape.push_back(flatMaterial.at(static_cast<size_t>(sh.material)));
  if (r.flatMaterials.empty())
    return fail(tree ? "no material that ends the ray tree (k_s = 0, no k_t) has only constant reflectances"
                     : "no material's reflectances are all constant");
  if (whyNot) whyNot->clear();
  return r;
}

SceneAnalysis analyseScene(const Scene& scene) {
  SceneAnalysis a;
  std::map<std::string, int> models, lights;
  for (const Material& m : scene.materials) {
    ++models[localModelName(m.model)];
    for (const auto* t : {m.kaTexture.get(), m.kdTexture.get()}) {
      if (!t) continue;
      if (t->kind == SurfaceTexture::Kind::Image) ++a.imageTextures;
      else ++a.checkers;
    }
  }
  int spots = 0, gonio = 0, area = 0, cutoffable = 0;
  for (const Light& l : scene.lights) {
    ++lights[lightTypeName(l)];
    if (lightSampleCount(l) > 0) ++a.directLights;
    if (l.is<SpotLight>()) ++spots;
    if (l.is<GoniometricLight>()) ++gonio;
    if (lightIsExtended(l)) ++area, a.areaSamples += lightSampleCount(l);
    if (lightFadesWithDistance(l)) ++cutoffable;
  }
  a.models.push_back(counted(models));
  a.lights.push_back(counted(lights));
  a.fog = scene.fog.has_value();
  a.fogActive = a.fog && fogIsActive(*scene.fog);

  a.uses.push_back(fmt::format("local models: {}", models.empty() ? "none (no materials)" : counted(models)));
  a.uses.push_back(fmt::format("lights: {}", lights.empty() ? "none" : counted(lights)));
  // The path tracer samples its lights by next-event estimation (path_integrator.h), not by the
  // light loop of the other algorithms: its shadow rays and skips are its own.
  const bool path = scene.render.algorithm == GlobalAlgorithm::Path;
  int pointLike = 0, emitters = 0;
  if (path) {
    for (const Light& l : scene.lights) pointLike += pathSamplesAsPoint(l);
    const PathEmitters sources(scene);
    for (const PathEmitter& e : sources.all()) emitters += e.sampled();
    std::vector<std::string> to;
    if (pointLike > 0) to.push_back(fmt::format("one to each of {} light{} without an area", pointLike, pointLike == 1 ? "" : "s"));
    if (emitters > 0)
      to.push_back(fmt::format("one to a point on each of {} emitter{} with an area (where a bounce can also hit the emitter, "
                               "the two are weighted by multiple importance sampling)",
                               emitters, emitters == 1 ? "" : "s"));
    if (!to.empty())
      a.uses.push_back(fmt::format("shadow rays (next-event estimation): at every path vertex {}", fmt::join(to, " and ")));
  } else if (a.directLights > 0) {
    a.uses.push_back(fmt::format("shadow rays: {} light{} with a direction{}", a.directLights, a.directLights == 1 ? "" : "s",
                                 area > 0 ? fmt::format(" ({} stratified area-light samples per point: soft shadows)", a.areaSamples)
                                          : ""));
  }
  if (a.imageTextures + a.checkers > 0)
    a.uses.push_back(fmt::format("textures: {} image, {} checker", a.imageTextures, a.checkers));
  if (a.fog) {
    const Fog& f = *scene.fog;
    a.uses.push_back(fmt::format("fog: k from {} (l ≤ {}) to {} (l ≥ {}), linear between", f.kMax, f.nearDistance, f.kMin,
                                 f.farDistance));
  }

  // What the renderer skips.
  if (!a.fog) a.skips.push_back("fog: none in the scene, no fog blend");
  else if (!a.fogActive) a.skips.push_back("fog: k_min = k_max = 1 changes nothing, no fog blend");
  else a.skips.push_back("fog: blended at every camera ray (active)");
  if (path) {
    if (pointLike + emitters > 0)
      a.skips.push_back("shadow rays skipped for: lights and emitter points behind the surface (N·L ≤ 0), the back of a "
                        "one-sided emitter and light samples of factor 0 (render.light_cutoff does not apply: the path "
                        "tracer drops no light for being faint)");
    else
      a.skips.push_back("shadow rays: none (no light with a direction and no emitter with an area)");
  } else if (a.directLights == 0) {
    a.skips.push_back("shadow rays: none (no light with a direction)");
  } else {
    std::vector<std::string> why{"lights behind the surface (N·L ≤ 0)"};
    if (spots) why.push_back(fmt::format("points outside the cone of {} spot light{}", spots, spots == 1 ? "" : "s"));
    if (gonio) why.push_back("directions outside a goniometric table's range (or where it is 0)");
    if (area) why.push_back("points behind an area light or with the whole light below their tangent plane");
    if (scene.render.lightCutoff > 0.0f && cutoffable)
      why.push_back(fmt::format("lights whose f(r)·s·max I(λ) is below the cut-off {}", scene.render.lightCutoff));
    else if (cutoffable)
      why.push_back("(render.light_cutoff is 0: no light is dropped for being faint)");
    a.skips.push_back(fmt::format("shadow rays skipped for: {}", fmt::join(why, "; ")));
  }
  describeGlobalModels(scene, a.uses, a.skips);  // global_analysis.h
  std::string why;
  const auto red = spectralReduction(scene, &why);
  a.separable = red.has_value();
  if (red) {
    a.separableShape = red->shape.describe();
    a.skips.push_back(fmt::format("wavelengths: shaded at 1 instead of {} (the scene is spectrally separable: every "
                                  "reflectance is constant, all emission is c·S(λ), S = {})",
                                  scene.render.wavelengths, a.separableShape));
  } else if (const auto surf = surfaceReduction(scene)) {
    a.notSeparable = why;
    a.skips.push_back(fmt::format("wavelengths: shaded at 1 instead of {} where a camera ray meets {} (constant reflectances "
                                  "under emission c·S(λ), S = {}{}: those pixels' colour is exact); the rest all {} ({})",
                                  scene.render.wavelengths, fmt::join(surf->flatMaterials, ", "), surf->shape.describe(),
                                  surf->fog ? ", the fog blended with its exact colour; also where it meets nothing" : "",
                                  scene.render.wavelengths, why));
  } else {
    a.notSeparable = why;
    a.skips.push_back(fmt::format("wavelengths: all {} shaded ({})", scene.render.wavelengths, why));
  }
  return a;
}

std::string formatAnalysis(const Scene& scene, const SceneAnalysis& a) {
  std::string out = fmt::format("scene: {}\n", scene.path.empty() ? "(in memory)" : scene.path);
  if (!scene.description.empty()) out += fmt::format("description: {}\n", scene.description);
  out += fmt::format("image: {} × {}, {} samples per pixel, {} wavelengths\n", scene.camera.width, scene.camera.height,
                     scene.render.spp, scene.render.wavelengths);
  out += "materials:\n";
  for (const Material& m : scene.materials) {
    std::string extra = std::visit([&](const auto& model) { return model.describe(m); }, m.model);
    if (m.kdTexture) extra += m.kdTexture->kind == SurfaceTexture::Kind::Image ? ", k_d image texture" : ", k_d checker";
    if (m.kaTexture) extra += m.kaTexture->kind == SurfaceTexture::Kind::Image ? ", k_a image texture" : ", k_a checker";
    out += fmt::format("  {}: {}{}\n", m.name, localModelName(m.model), extra);
  }
  out += "lights:\n";
  for (const Light& l : scene.lights)
    out += fmt::format("  {}: {}, {}{}\n", l.name, lightTypeName(l), l.intensity.describe(), describeLight(l));
  out += "uses:\n";
  for (const auto& u : a.uses) out += "  " + u + "\n";
  out += "the renderer skips:\n";
  for (const auto& s : a.skips) out += "  " + s + "\n";
  return out;
}

}  // namespace spectral
