// The keys a material may have, in groups: each group is parsed by its own function, in its own
// file, so that the local models (k_a, k_d, k_s, m, model, ...) and the global models
// (transmission, refraction, absorption, ...) extend the material without editing each other's
// code. parseMaterial (part_parsers.h) accepts the union of all groups' keys (any other key is an
// error with a suggestion), then calls every group's parser in order.
#pragma once
#include <string>
#include <vector>

#include "json_reader.h"
#include "scene.h"

namespace spectral {

struct PartContext;

struct MaterialKeyGroup {
  const char* name;               // for messages: "local model", "transmission"
  std::vector<std::string> keys;  // the keys this group reads
  // Reads this group's keys from r (which holds the material object) into m. Called after
  // every earlier group, so it may check combinations with their fields.
  void (*parse)(const ObjectReader& r, PartContext& ctx, Material& m);
};

// Every group, in parse order (material_keys.cpp: one line per group).
const std::vector<MaterialKeyGroup>& materialKeyGroups();

// The groups (each defined in its own file).
MaterialKeyGroup reflectionMaterialKeys();  // material_reflection_keys.cpp
MaterialKeyGroup transmissionMaterialKeys();  // material_transmission_keys.cpp

}  // namespace spectral
