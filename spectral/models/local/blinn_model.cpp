#include "blinn_model.h"

#include <fmt/format.h>

#include "../../scene/json_reader.h"
#include "../../scene/scene.h"

namespace spectral {

namespace {
const std::vector<std::string> kDistributions{"gaussian", "beckmann", "trowbridge-reitz"};
}

const char* microfacetDistributionName(MicrofacetDistribution d) {
  return kDistributions[static_cast<size_t>(d)].c_str();
}

BlinnModel BlinnModel::parse(const ObjectReader& r) {
  BlinnModel b;
  if (const auto* v = r.find("distribution"))
    b.distribution = static_cast<MicrofacetDistribution>(readChoice(*v, r.path("distribution"), kDistributions));
  if (const auto* v = r.find("roughness")) b.roughness = readPositive(*v, r.path("roughness"));
  if (b.distribution == MicrofacetDistribution::TrowbridgeReitz && b.roughness > 1.0f)
    failAt(r.has("roughness") ? r.path("roughness") : r.pointer(),
           fmt::format("the Trowbridge–Reitz eccentricity must lie in (0, 1], found {}", b.roughness));
  return b;
}

std::string BlinnModel::describe(const Material& m) const {
  return fmt::format(", D = {} (m = {}), F from {}", microfacetDistributionName(distribution), roughness,
                     m.hasIor ? m.ior.describe() : "no IOR");
}

}  // namespace spectral
