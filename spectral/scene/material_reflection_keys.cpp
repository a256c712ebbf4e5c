// The material keys of reflection (FORMAT.md, "Materials"): model, ka, kd, ks, m, emission, each
// model's own keys (models/local/*.h: blinn's distribution, roughness); the interface's index
// ior, or n (and k).
#include <fmt/format.h>

#include <cmath>

#include "../color/ior_catalog.h"
#include "json_locator.h"
#include "material_keys.h"
#include "part_parsers.h"

namespace spectral {

namespace {

template <size_t I = 0>
void modelNames(std::vector<std::string>& out) {
  if constexpr (I < std::variant_size_v<LocalModel>) {
    out.emplace_back(std::variant_alternative_t<I, LocalModel>::kName);
    modelNames<I + 1>(out);
  }
}

// The keys of every model (e.g. blinn's distribution, roughness), each with its model.
struct ModelKey {
  std::string key;
  size_t model;
  const char* title;
};
template <size_t I = 0>
void modelKeys(std::vector<ModelKey>& out) {
  if constexpr (I < std::variant_size_v<LocalModel>) {
    using T = std::variant_alternative_t<I, LocalModel>;
    for (const std::string& k : T::keys()) out.push_back({k, I, T::kTitle});
    modelKeys<I + 1>(out);
  }
}

template <size_t I = 0>
LocalModel parseModel(size_t index, const ObjectReader& r) {
  if constexpr (I < std::variant_size_v<LocalModel>) {
    if (index == I) return std::variant_alternative_t<I, LocalModel>::parse(r);
    return parseModel<I + 1>(index, r);
  }
  return PhongModel{};
}

const std::vector<std::string>& localModelNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    modelNames(v);
    return v;
  }();
  return names;
}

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
  const std::vector<std::string>& names = localModelNames();
  size_t model = static_cast<size_t>(m.model.index());
  if (const auto* v = r.find("model")) model = readChoice(*v, r.path("model"), names);
  if (const auto* v = r.find("ka")) parseTexturedCoefficient(*v, r.path("ka"), ctx, m.ka, m.kaTexture);
  if (const auto* v = r.find("kd")) parseTexturedCoefficient(*v, r.path("kd"), ctx, m.kd, m.kdTexture);
  if (const auto* v = r.find("ks")) m.ks = ctx.spectra.parse(*v, r.path("ks"), RgbSpectrumKind::Reflectance);
  if (const auto* v = r.find("m")) m.m = readPositive(*v, r.path("m"));
  if (const auto* v = r.find("emission")) m.emission = ctx.spectra.parse(*v, r.path("emission"), RgbSpectrumKind::Illuminant);

  // A key of another model is an error; the model's own keys are its parser's.
  std::vector<ModelKey> keys;
  modelKeys(keys);
  for (const ModelKey& k : keys)
    if (r.has(k.key) && k.model != model)
      failAt(r.path(k.key), fmt::format("'{}' belongs to the {} model; this material's model is {}", k.key, k.title, names[model]),
             true);
  m.model = parseModel(model, r);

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
  if (!m.hasIor)
    if (const char* why = std::visit([](const auto& t) { return std::decay_t<decltype(t)>::kIorRequired; }, m.model))
      failAt(r.pointer(), why);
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

MaterialKeyGroup reflectionMaterialKeys() {
  std::vector<std::string> keys{"model", "ka", "kd", "ks", "m", "emission"};
  std::vector<ModelKey> own;
  modelKeys(own);
  for (const ModelKey& k : own) keys.push_back(k.key);
  for (const char* k : {"ior", "n", "k"}) keys.emplace_back(k);
  return {"local model", keys, &parseLocal};
}

}  // namespace spectral
