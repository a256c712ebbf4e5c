// The local models' material keys (FORMAT.md, "Materials"): model, ka, kd, ks, m, emission, and
// for the blinn model distribution, roughness; the interface's index ior, or n (and k).
#include <fmt/format.h>

#include <cmath>

#include "../color/ior_catalog.h"
#include "json_locator.h"
#include "material_keys.h"
#include "scene_parts.h"

namespace spectral {

namespace {

const std::vector<std::string> kModels{"lambert", "phong", "blinn-phong", "blinn", "opengl"};
const std::vector<std::string> kDistributions{"gaussian", "beckmann", "trowbridge-reitz"};

// n(λ) or k(λ) given as a spectrum: tabulated at every nanometre of the visible range.
std::vector<float> tabulate(const Spectrum& s, std::vector<float>& lambda) {
  lambda.clear();
  std::vector<float> v;
  for (float l = kLambdaMin; l <= kLambdaMax + 0.5f; l += 1.0f) {
    lambda.push_back(l);
    v.push_back(s(l));
  }
  return v;
}

void parseLocal(const ObjectReader& r, PartContext& ctx, Material& m) {
  if (const auto* v = r.find("model")) m.model = static_cast<LocalModel>(readChoice(*v, r.path("model"), kModels));
  if (const auto* v = r.find("ka")) parseTexturedCoefficient(*v, r.path("ka"), ctx, m.ka, m.kaTexture);
  if (const auto* v = r.find("kd")) parseTexturedCoefficient(*v, r.path("kd"), ctx, m.kd, m.kdTexture);
  if (const auto* v = r.find("ks")) m.ks = ctx.spectra.parse(*v, r.path("ks"), RgbSpectrumKind::Reflectance);
  if (const auto* v = r.find("m")) m.m = readPositive(*v, r.path("m"));
  if (const auto* v = r.find("emission")) m.emission = ctx.spectra.parse(*v, r.path("emission"), RgbSpectrumKind::Illuminant);

  for (const char* k : {"distribution", "roughness"})
    if (r.has(k) && m.model != LocalModel::Blinn)
      failAt(r.path(k), fmt::format("'{}' belongs to the blinn (Torrance–Sparrow) model; this material's model is {}", k,
                                    kModels[static_cast<size_t>(m.model)]),
             true);
  if (const auto* v = r.find("distribution"))
    m.distribution = static_cast<MicrofacetDistribution>(readChoice(*v, r.path("distribution"), kDistributions));
  if (const auto* v = r.find("roughness")) m.roughness = readPositive(*v, r.path("roughness"));
  if (m.distribution == MicrofacetDistribution::TrowbridgeReitz && m.roughness > 1.0f)
    failAt(r.has("roughness") ? r.path("roughness") : r.pointer(),
           fmt::format("the Trowbridge–Reitz eccentricity must lie in (0, 1], found {}", m.roughness));

  // The interface's index: "ior", or "n" with an optional "k".
  if (r.has("ior")) {
    for (const char* k : {"n", "k"})
      if (r.has(k)) failAt(r.path(k), fmt::format("give the index either as \"ior\" or as \"n\"/\"k\", not both ('{}')", k), true);
    m.ior = parseIorValue(r.require("ior"), r.path("ior"));
    m.hasIor = true;
  } else if (r.has("n")) {
    const Spectrum n = ctx.spectra.parse(r.require("n"), r.path("n"), RgbSpectrumKind::Unbounded);
    if (!(n.maxValue() > 0.0f)) failAt(r.path("n"), "expected a positive index of refraction n(λ)");
    std::vector<float> lambda;
    if (const auto* kv = r.find("k")) {
      const Spectrum k = ctx.spectra.parse(*kv, r.path("k"), RgbSpectrumKind::Unbounded);
      if (n.isConstant() && k.isConstant())
        m.ior = Ior::conductor(n.constantValue(), k.constantValue(), "n + ik");
      else {
        const std::vector<float> nv = tabulate(n, lambda), kk = tabulate(k, lambda);
        m.ior = Ior::conductor(lambda, nv, kk, "n(λ) + ik(λ)");
      }
    } else if (n.isConstant()) {
      m.ior = Ior::constant(n.constantValue(), "n");
    } else {
      const std::vector<float> nv = tabulate(n, lambda);
      m.ior = Ior::table(lambda, nv, "n(λ)");
    }
    m.hasIor = true;
  } else if (r.has("k")) {
    failAt(r.path("k"), "an extinction coefficient \"k\" needs its \"n\" (a conductor's index is n + ik)", true);
  }
  if (m.model == LocalModel::Blinn && !m.hasIor)
    failAt(r.pointer(), "the blinn model takes its Fresnel term F from the facet's index of refraction: add \"ior\" "
                        "(e.g. 1.5, \"N-BK7\", \"gold\") or \"n\" (and \"k\" for a metal)");
}

}  // namespace

Ior parseIorValue(const Json& j, const std::string& pointer) {
  try {
    if (j.is_number()) {
      const float n = readFloat(j, pointer);
      if (!(n > 0.0f)) failAt(pointer, fmt::format("expected a positive index of refraction, found {}", j.dump()));
      return Ior::constant(n);
    }
    if (j.is_string()) {
      Ior ior = parseIorSpec(j.get<std::string>());
      return ior;
    }
  } catch (const std::invalid_argument& e) {
    failAt(pointer, e.what());
  }
  failAt(pointer, fmt::format("expected an index of refraction: a number, a material name (\"N-BK7\", \"water\", \"gold\", "
                              "...) or a spec string (\"cauchy:A,B\", \"sellmeier:B1,C1,...\", \"conductor:n,k\", ...), "
                              "found {}",
                              describeJson(j)));
}

MaterialKeyGroup localModelMaterialKeys() {
  return {"local model",
          {"model", "ka", "kd", "ks", "m", "emission", "distribution", "roughness", "ior", "n", "k"},
          &parseLocal};
}

}  // namespace spectral
