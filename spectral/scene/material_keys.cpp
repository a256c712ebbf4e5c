#include "material_keys.h"

namespace spectral {

const std::vector<MaterialKeyGroup>& materialKeyGroups() {
  static const std::vector<MaterialKeyGroup> groups{
      reflectionMaterialKeys(),    // material_reflection_keys.cpp: local model, coefficients, index
      transmissionMaterialKeys(),  // material_transmission_keys.cpp: transmission, media, transparency
  };
  return groups;
}

}  // namespace spectral
