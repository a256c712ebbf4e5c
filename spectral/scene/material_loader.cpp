#include <fmt/format.h>

#include "material_keys.h"
#include "part_parsers.h"

namespace spectral {

Material parseMaterial(const Json& j, const std::string& pointer, std::string name, PartContext& ctx) {
  std::vector<std::string> keys;
  for (const auto& g : materialKeyGroups()) keys.insert(keys.end(), g.keys.begin(), g.keys.end());
  const ObjectReader r(j, pointer, "a material", keys);
  Material m;
  m.name = std::move(name);
  for (const auto& g : materialKeyGroups()) g.parse(r, ctx, m);
  return m;
}

}  // namespace spectral
