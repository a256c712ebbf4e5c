// Visibility between points of the radiosity scene: an Embree 3 BVH of the occluding elements
// (elements.h), queried with occlusion rays (rtcOccluded1). Thread-safe after construction.
#pragma once
#include <Imath/ImathVec.h>

#include <memory>

#include "elements.h"

namespace spectral::radiosity {

class Visibility {
 public:
  explicit Visibility(const ElementMesh& mesh);
  ~Visibility();
  Visibility(const Visibility&) = delete;
  Visibility& operator=(const Visibility&) = delete;
  // Whether the open segment from a to b (both ends moved inwards by `eps`, scene units) meets
  // no occluding element. b may be at infinity along dir when `length` is +∞.
  bool visible(const Imath::V3f& a, const Imath::V3f& dir, float length, float eps) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spectral::radiosity
