#include "material_keys.h"

namespace spectral {

const std::vector<MaterialKeyGroup>& materialKeyGroups() {
  static const std::vector<MaterialKeyGroup> groups{
      localModelMaterialKeys(),
      globalModelMaterialKeys(),  // material_global_keys.cpp: transmission, media, transparency
  };
  return groups;
}

}  // namespace spectral
