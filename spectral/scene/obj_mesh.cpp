#include "obj_mesh.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <string_view>
#include <tiny_obj_loader.h>
#include <unordered_map>

#include "../core/input_file.h"
#include "../core/text.h"

namespace spectral {

namespace {

// tinyobjloader reads a number it cannot parse ("nan", "abc") as 0 and takes inf and nan from
// strtod: every number of a v, vn, vt or vp line must be finite, else file:line says which.
void checkVertexNumbers(const std::string& text, const std::string& path) {
  int lineNo = 0;
  for (std::string_view line : lines(text)) {
    ++lineNo;
    line = trim(line.substr(0, line.find('#')));
    if (line.size() < 2 || line[0] != 'v') continue;
    const size_t space = line.find_first_of(" \t");
    const std::string_view keyword = line.substr(0, space);
    if (keyword != "v" && keyword != "vn" && keyword != "vt" && keyword != "vp") continue;
    for (size_t i = keyword.size(); i < line.size();) {
      const size_t start = line.find_first_not_of(" \t\r", i);
      if (start == std::string_view::npos) break;
      const size_t end = std::min(line.find_first_of(" \t\r", start), line.size());
      const std::string_view token = line.substr(start, end - start);
      double v = 0.0;
      if (!parseNumber(token, v))
        throw std::runtime_error(fmt::format("{}:{}: expected a finite number in '{}', found '{}'", path, lineNo, keyword, token));
      i = end;
    }
  }
}

}  // namespace

TriangleMesh loadObjMesh(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path);
  } catch (const InputFileError& e) {
    throw std::runtime_error(fmt::format("cannot read OBJ file '{}': {}", path, e.what()));
  }
  checkVertexNumbers(text, path);
  tinyobj::ObjReaderConfig cfg;
  cfg.triangulate = true;
  cfg.vertex_color = false;
  tinyobj::ObjReader reader;
  // From memory: the material library a file names (mtllib) is not read at all (materials are
  // the scene's), so no file beyond the capped OBJ is opened.
  if (!reader.ParseFromString(text, "", cfg)) {
    std::string err = reader.Error();
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    throw std::runtime_error(fmt::format("cannot read OBJ file '{}': {}", path, err.empty() ? "parse error" : err));
  }
  const auto& attrib = reader.GetAttrib();
  const auto nv = static_cast<long long>(attrib.vertices.size() / 3);
  const auto nn = static_cast<long long>(attrib.normals.size() / 3);

  bool allNormals = true;
  size_t corners = 0;
  for (const auto& shape : reader.GetShapes()) {
    for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f)
      if (shape.mesh.num_face_vertices[f] != 3)
        throw std::runtime_error(fmt::format("OBJ file '{}': face {} of '{}' has {} corners after triangulation", path,
                                             f + 1, shape.name, int(shape.mesh.num_face_vertices[f])));
    for (const auto& idx : shape.mesh.indices) {
      if (idx.vertex_index < 0 || idx.vertex_index >= nv)
        throw std::runtime_error(fmt::format("OBJ file '{}': a face refers to vertex {}, but the file has {} vertices",
                                             path, idx.vertex_index + 1, nv));
      if (idx.normal_index >= nn)
        throw std::runtime_error(fmt::format("OBJ file '{}': a face refers to normal {}, but the file has {} normals",
                                             path, idx.normal_index + 1, nn));
      if (idx.normal_index < 0) allNormals = false;
      ++corners;
    }
  }
  if (corners == 0) throw std::runtime_error(fmt::format("OBJ file '{}' has no faces", path));

  TriangleMesh m;
  std::unordered_map<unsigned long long, int> vertexOf;  // (position, normal) → mesh vertex
  auto vertex = [&](const tinyobj::index_t& idx) {
    const long long n = allNormals ? idx.normal_index : -1;
    const unsigned long long key = (static_cast<unsigned long long>(idx.vertex_index) << 32) |
                                   static_cast<unsigned long long>(n + 1);
    const auto [it, inserted] = vertexOf.emplace(key, static_cast<int>(m.positions.size()));
    if (inserted) {
      const size_t v = static_cast<size_t>(idx.vertex_index) * 3;
      m.positions.emplace_back(attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]);
      if (allNormals) {
        const size_t k = static_cast<size_t>(n) * 3;
        Imath::V3f nrm(attrib.normals[k], attrib.normals[k + 1], attrib.normals[k + 2]);
        const float len = nrm.length();
        if (!(len > 0.0f) || !std::isfinite(len))
          throw std::runtime_error(fmt::format("OBJ file '{}': normal {} has zero length or is not finite", path, n + 1));
        m.normals.push_back(nrm / len);
      }
    }
    return it->second;
  };
  for (const auto& shape : reader.GetShapes()) {
    const auto& ind = shape.mesh.indices;
    for (size_t i = 0; i + 2 < ind.size(); i += 3) m.triangles.push_back({vertex(ind[i]), vertex(ind[i + 1]), vertex(ind[i + 2])});
  }
  return m;
}

}  // namespace spectral
