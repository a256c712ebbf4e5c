// Fuzz target: a Wavefront OBJ file → loadObjMesh. Only std::runtime_error may come out, and the
// mesh it returns must be consistent (every triangle index names a vertex; normals, if any, one
// per vertex), which is checked here so that a wrong mesh is a finding too.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "fuzz_input_file.h"
#include "spectral/scene/obj_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static spectral::fuzz::InputFile file(".obj");
  const std::string& path = file.write(data, size);
  try {
    const spectral::TriangleMesh m = spectral::loadObjMesh(path);
    const auto nv = static_cast<long long>(m.positions.size());
    if (!m.normals.empty() && static_cast<long long>(m.normals.size()) != nv) {
      std::fprintf(stderr, "mesh has %zu normals for %lld vertices\n", m.normals.size(), nv);
      std::abort();
    }
    for (const auto& t : m.triangles)
      for (int i = 0; i < 3; ++i)
        if (t[i] < 0 || t[i] >= nv) {
          std::fprintf(stderr, "triangle index %d out of range (%lld vertices)\n", int(t[i]), nv);
          std::abort();
        }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
