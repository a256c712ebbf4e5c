// The media a ray travels in, for the global models: the materials of the transmitting objects
// it has entered and not yet left, innermost last. A ray enters an object's medium where it
// meets the surface's front (outside: the side the geometric normal points to; spheres and
// closed meshes point outwards) and leaves it where it meets the back. The empty stack is the
// scene's space: vacuum, n = 1, no absorption, no filter (POV-Ray's default atmosphere too).
//
// This is exact for closed, properly oriented objects, nested or not; where objects overlap the
// innermost one entered rules. A plane is a half-space (its back side the inside). Open surfaces
// (quads, open meshes) have no inside: a ray that refracts through one is taken to be in its
// medium until it meets a back side of it again. Deeper than kCapacity nested objects, the
// outermost entries are dropped.
#pragma once
#include <array>

namespace spectral {

struct MediumStack {
  static constexpr int kCapacity = 8;
  std::array<int, kCapacity> material{};  // indices into Scene::materials
  int size = 0;

  int top() const { return size > 0 ? material[size - 1] : -1; }  // -1: the scene's space
  bool contains(int m) const {
    for (int i = 0; i < size; ++i)
      if (material[i] == m) return true;
    return false;
  }
  MediumStack entered(int m) const {
    MediumStack s = *this;
    if (s.size == kCapacity) {
      for (int i = 1; i < kCapacity; ++i) s.material[i - 1] = s.material[i];
      --s.size;
    }
    s.material[s.size++] = m;
    return s;
  }
  // Without its innermost entry of m (unchanged when m is not on the stack).
  MediumStack left(int m) const {
    MediumStack s = *this;
    for (int i = s.size - 1; i >= 0; --i)
      if (s.material[i] == m) {
        for (int k = i + 1; k < s.size; ++k) s.material[k - 1] = s.material[k];
        --s.size;
        break;
      }
    return s;
  }
};

}  // namespace spectral
