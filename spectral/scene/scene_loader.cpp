#include "scene_loader.h"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "../color/colorimetry.h"
#include "../color/rgb_colorspace.h"
#include "../core/input_file.h"
#include "json_document.h"
#include "json_locator.h"
#include "path_reflectance_check.h"
#include "render_algorithm_keys.h"
#include "json_reader.h"
#include "obj_mesh.h"
#include "../core/wavelength_counts.h"
#include "part_parsers.h"
#include "spectrum_json.h"
#include "suggest.h"
#include "transform.h"
#include "triangle_mesh.h"

namespace spectral {

namespace {

std::string composeWhat(const std::string& file, int line, int column, const std::string& path, const std::string& msg) {
  std::string w = file;
  if (line > 0) w += fmt::format(":{}:{}", line, column);
  w += ": ";
  if (!path.empty()) w += "at " + path + ": ";
  return w + msg;
}

}  // namespace

SceneError::SceneError(std::string file, int line, int column, std::string jsonPath, std::string message)
    : std::runtime_error(composeWhat(file, line, column, jsonPath, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      jsonPath_(std::move(jsonPath)),
      message_(std::move(message)) {}

namespace {

const std::vector<std::string> kShapeTypes{"sphere", "plane", "quad", "mesh", "box"};
constexpr size_t kBoxTypeIndex = 4;  // "box": a Mesh with Shape::box set

// The 12 triangles of an axis-aligned box, counter-clockwise seen from outside.
void boxMesh(const Vec3& lo, const Vec3& hi, Shape& sh) {
  sh.positions.clear();
  for (int i = 0; i < 8; ++i) sh.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  // Each face: its four corners in order around it, and its outward normal.
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  const Vec3 out[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  sh.triangles.clear();
  for (int f = 0; f < 6; ++f) {
    std::array<int, 3> a{faces[f][0], faces[f][1], faces[f][2]}, b{faces[f][0], faces[f][2], faces[f][3]};
    const Vec3 n = (sh.positions[a[1]] - sh.positions[a[0]]) % (sh.positions[a[2]] - sh.positions[a[0]]);
    if (n.dot(out[f]) < 0.0f) {
      std::swap(a[1], a[2]);
      std::swap(b[1], b[2]);
    }
    sh.triangles.push_back(a);
    sh.triangles.push_back(b);
  }
}

// Builds a Scene from the parsed document; every error is a JsonPathError.
class Builder {
 public:
  Builder(const Json& root, const std::string& path)
      : root_(root),
        baseDir_(std::filesystem::path(path).parent_path().string()),
        spectra_(baseDir_, root.is_object() && root.contains("spectra") ? &root["spectra"] : nullptr) {}

  Scene build(const std::string& path) {
    Scene s;
    s.path = path;
    const ObjectReader r(root_, "", "a scene", {"description", "camera", "spectra", "materials", "lights", "objects", "render", "fog", "compare"});
    if (const auto* d = r.find("description")) s.description = readString(*d, r.path("description"));
    // The compare tool's block (comparison_settings.h).
    if (const auto* c = r.find("compare")) s.comparison = comparison(*c, r.path("compare"));
    if (const auto* c = r.find("camera")) s.camera = camera(*c, r.path("camera"));
    if (const auto* m = r.find("materials")) materials(*m, r.path("materials"), s);
    if (const auto* l = r.find("lights")) {
      const std::string lp = r.path("lights");
      if (!l->is_array()) failAt(lp, fmt::format("expected an array of lights, found {}", describeJson(*l)));
      for (size_t i = 0; i < l->size(); ++i) s.lights.push_back(light((*l)[i], jsonPointerAppend(lp, i), i));
    }
    if (const auto* o = r.find("objects")) {
      const std::string op = r.path("objects");
      if (!o->is_array()) failAt(op, fmt::format("expected an array of objects, found {}", describeJson(*o)));
      for (size_t i = 0; i < o->size(); ++i) s.shapes.push_back(shape((*o)[i], jsonPointerAppend(op, i), i, s));
    }
    if (const auto* rs = r.find("render")) s.render = render(*rs, r.path("render"));
    if (const auto* f = r.find("fog")) s.fog = parseFog(*f, r.path("fog"), parts_);
    s.spectra = spectra_.allNamed();
    if (s.render.algorithm == GlobalAlgorithm::Path) checkPhysicalReflectances(s);  // k_d ≤ 1 (path_reflectance_check.h)
    if (s.comparison && s.comparison->pathReference && s.render.algorithm != GlobalAlgorithm::Radiosity)
      failAt(jsonPointerAppend(r.path("compare"), "path_reference"),
             fmt::format("a path-traced reference is the second comparison of a radiosity render: expected render.algorithm "
                         "\"radiosity\", found \"{}\"", globalAlgorithmName(s.render.algorithm)));
    return s;
  }

 private:
  // The limit keys of a compare block or of its path_reference.
  static void readLimits(const ObjectReader& r, ComparisonLimits& c) {
    auto limit = [&](const char* key, std::optional<double>& out) {
      if (const auto* v = r.find(key)) {
        out = readNumber(*v, r.path(key));
        if (!(*out >= 0.0)) failAt(r.path(key), fmt::format("expected a limit ≥ 0, found {}", v->dump()));
      }
    };
    limit("max_mean_delta_e", c.maxMeanDeltaE);
    limit("max_p99_delta_e", c.maxP99DeltaE);
    limit("max_max_delta_e", c.maxMaxDeltaE);
    limit("max_fraction_over", c.maxFractionOver);
    limit("min_ssim", c.minSsim);
    limit("min_psnr", c.minPsnr);
    if (const auto* v = r.find("reason")) c.reason = readString(*v, r.path("reason"));
  }

  ComparisonSettings comparison(const Json& j, const std::string& p) {
    const ObjectReader r(j, p, "the compare block",
                         {"max_mean_delta_e", "max_p99_delta_e", "max_max_delta_e", "max_fraction_over", "min_ssim", "min_psnr",
                          "reason", "spp", "block", "jitter", "reference", "path_reference"});
    ComparisonSettings c;
    if (const auto* v = r.find("reference")) {
      const std::string name = readString(*v, r.path("reference"));
      bool known = false;
      for (auto ref : {ComparisonReference::PovRay, ComparisonReference::OpenGL, ComparisonReference::RayTracer})
        if (name == comparisonReferenceName(ref)) {
          c.reference = ref;
          known = true;
        }
      if (!known)
        failAt(r.path("reference"), fmt::format("expected \"povray\", \"opengl\" or \"raytracer\", found \"{}\"", name));
    }
    readLimits(r, c);
    if (const auto* v = r.find("spp")) c.spp = static_cast<int>(readInteger(*v, r.path("spp"), 1, 1 << 20));
    if (const auto* v = r.find("block")) c.block = static_cast<int>(readInteger(*v, r.path("block"), 1, 64));
    if (const auto* v = r.find("jitter")) c.jitter = readBool(*v, r.path("jitter"));
    if (const auto* v = r.find("path_reference")) {
      const std::string pp = r.path("path_reference");
      const ObjectReader pr(*v, pp, "the path-traced reference of a radiosity scene",
                            {"max_mean_delta_e", "max_p99_delta_e", "max_max_delta_e", "max_fraction_over", "min_ssim",
                             "min_psnr", "reason", "spp", "wavelengths", "max_depth", "block"});
      PathReferenceSettings ps;
      readLimits(pr, ps);
      if (const auto* x = pr.find("spp")) ps.spp = static_cast<int>(readInteger(*x, pr.path("spp"), 1, 1 << 20));
      if (const auto* x = pr.find("wavelengths")) {
        ps.wavelengths = static_cast<int>(readInteger(*x, pr.path("wavelengths"), 1, 64));
        if (!isSupportedWavelengthCount(ps.wavelengths))
          failAt(pr.path("wavelengths"), fmt::format("expected {}, found {}", supportedWavelengthCountsText(), ps.wavelengths));
      }
      if (const auto* x = pr.find("max_depth")) ps.maxDepth = static_cast<int>(readInteger(*x, pr.path("max_depth"), 1, kMaxRenderDepth));
      if (const auto* x = pr.find("block")) ps.block = static_cast<int>(readInteger(*x, pr.path("block"), 1, 64));
      c.pathReference = ps;
    }
    return c;
  }

  Camera camera(const Json& j, const std::string& p) {
    const ObjectReader r(j, p, "the camera", {"position", "look_at", "up", "fov", "resolution"});
    Camera c;
    // Embree takes rays whose origin lies within ±1.844e18 (its FLT_LARGE) and aborts on others.
    auto cameraPoint = [&](const char* key, Vec3& out) {
      if (const auto* v = r.find(key)) {
        out = readVec3(*v, r.path(key));
        for (int i = 0; i < 3; ++i)
          if (!(std::fabs(out[i]) <= kMaxCameraCoordinate))
            failAt(r.path(key), fmt::format("coordinate {} is beyond the ray tracer's range; expected |x|, |y|, |z| ≤ {:g}",
                                            v->dump(), kMaxCameraCoordinate));
      }
    };
    cameraPoint("position", c.position);
    cameraPoint("look_at", c.lookAt);
    if (const auto* v = r.find("up")) c.up = readDirection(*v, r.path("up"));
    if (const auto* v = r.find("fov")) {
      c.fovDeg = readFloat(*v, r.path("fov"));
      if (!(c.fovDeg > 0.0f && c.fovDeg < 180.0f))
        failAt(r.path("fov"), fmt::format("expected a vertical field of view in degrees, 0 < fov < 180, found {}", v->dump()));
    }
    if (const auto* v = r.find("resolution")) {
      const std::string rp = r.path("resolution");
      if (!v->is_array() || v->size() != 2)
        failAt(rp, fmt::format("expected [width, height] in pixels, found {}", describeJson(*v)));
      c.width = static_cast<int>(readInteger((*v)[0], jsonPointerAppend(rp, size_t{0}), 1, kMaxImageSide));
      c.height = static_cast<int>(readInteger((*v)[1], jsonPointerAppend(rp, size_t{1}), 1, kMaxImageSide));
      if (static_cast<long long>(c.width) * c.height > kMaxImagePixels)
        failAt(rp, fmt::format("{} × {} pixels is more than the limit of 2^28 = {} pixels", c.width, c.height, kMaxImagePixels));
    }
    // In double: a direction of length above ~1.8e19 has a squared length beyond float, and its
    // float normalisation would be the zero vector.
    const Imath::V3d dir = Imath::V3d(c.lookAt) - Imath::V3d(c.position);
    if (!(dir.length() > 0.0))
      failAt(r.has("look_at") ? r.path("look_at") : p, "the camera's look_at must differ from its position");
    if (!std::isfinite(static_cast<float>(dir.length())))
      failAt(r.has("look_at") ? r.path("look_at") : p,
             fmt::format("the camera's look_at is {:g} away from its position, beyond the float range; expected a "
                         "distance below 3.4e38", dir.length()));
    if (!((dir.normalized() % Imath::V3d(c.up).normalized()).length() > 1e-6))
      failAt(r.has("up") ? r.path("up") : p, "the camera's up vector must not be parallel to the viewing direction");
    return c;
  }

  Material material(const Json& j, const std::string& p, std::string name) {
    return parseMaterial(j, p, std::move(name), parts_);
  }

  void materials(const Json& j, const std::string& p, Scene& s) {
    if (!j.is_object()) failAt(p, fmt::format("expected an object of named materials, found {}", describeJson(j)));
    for (const auto& [name, value] : j.items()) {
      materialIndex_[name] = static_cast<int>(s.materials.size());
      materialNames_.push_back(name);
      s.materials.push_back(material(value, jsonPointerAppend(p, name), name));
    }
  }

  int materialRef(const Json& j, const std::string& p, Scene& s) {
    if (j.is_string()) {
      const std::string name = j.get<std::string>();
      const auto it = materialIndex_.find(name);
      if (it == materialIndex_.end()) {
        const std::string hint = didYouMean(name, materialNames_);
        failAt(p, hint.empty() ? fmt::format("unknown material '{}'; {}", name,
                                             materialNames_.empty() ? "the scene defines no \"materials\""
                                                                    : fmt::format("defined: {}", fmt::join(materialNames_, ", ")))
                               : fmt::format("unknown material '{}'{}", name, hint));
      }
      return it->second;
    }
    if (j.is_object()) {
      s.materials.push_back(material(j, p, p));
      return static_cast<int>(s.materials.size()) - 1;
    }
    failAt(p, fmt::format("expected the name of an entry in \"materials\" or an inline material object, found {}",
                          describeJson(j)));
  }

  Light light(const Json& j, const std::string& p, size_t index) { return parseLight(j, p, index, parts_); }

  static void applyToMesh(Shape& sh, const Transform& t) {
    for (auto& v : sh.positions) v = t.point(v);
    for (auto& n : sh.normals) n = t.normal(n);
    if (t.determinant() < 0.0)  // a mirror turns the winding: keep the front where the normals point
      for (auto& tri : sh.triangles) std::swap(tri[1], tri[2]);
  }

  void inlineMesh(const ObjectReader& r, Shape& sh) {
    const std::string pp = r.path("positions"), tp = r.path("triangles");
    const Json& pos = r.require("positions");
    if (!pos.is_array() || pos.empty())
      failAt(pp, fmt::format("expected an array of vertex positions [x, y, z], found {}", describeJson(pos)));
    for (size_t i = 0; i < pos.size(); ++i) sh.positions.push_back(readVec3(pos[i], jsonPointerAppend(pp, i)));
    const Json& tri = r.require("triangles");
    if (!tri.is_array() || tri.empty())
      failAt(tp, fmt::format("expected an array of triangles [i, j, k] (0-based vertex indices), found {}", describeJson(tri)));
    const auto n = static_cast<long long>(sh.positions.size());
    for (size_t i = 0; i < tri.size(); ++i) {
      const std::string ip = jsonPointerAppend(tp, i);
      if (!tri[i].is_array() || tri[i].size() != 3)
        failAt(ip, fmt::format("expected a triangle [i, j, k] of vertex indices, found {}", describeJson(tri[i])));
      std::array<int, 3> t{};
      for (size_t k = 0; k < 3; ++k) t[k] = static_cast<int>(readInteger(tri[i][k], jsonPointerAppend(ip, k), 0, n - 1));
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
        failAt(ip, fmt::format("triangle [{}, {}, {}] repeats a vertex; expected three different vertices", t[0], t[1], t[2]));
      sh.triangles.push_back(t);
    }
    if (const auto* nr = r.find("normals")) {
      const std::string np = r.path("normals");
      if (!nr->is_array() || nr->size() != pos.size())
        failAt(np, fmt::format("expected one normal per position ({}), found {}", pos.size(), describeJson(*nr)));
      for (size_t i = 0; i < nr->size(); ++i) sh.normals.push_back(readDirection((*nr)[i], jsonPointerAppend(np, i)));
    }
    if (const auto* uv = r.find("uvs")) {  // texture coordinates
      const std::string up = r.path("uvs");
      if (!uv->is_array() || uv->size() != pos.size())
        failAt(up, fmt::format("expected one [u, v] per position ({}), found {}", pos.size(), describeJson(*uv)));
      for (size_t i = 0; i < uv->size(); ++i) {
        const std::string ip = jsonPointerAppend(up, i);
        readArray((*uv)[i], ip, 2);
        sh.uvs.emplace_back(readFloat((*uv)[i][0], jsonPointerAppend(ip, size_t{0})),
                            readFloat((*uv)[i][1], jsonPointerAppend(ip, size_t{1})));
      }
    }
  }

  Shape shape(const Json& j, const std::string& p, size_t index, Scene& s) {
    if (!j.is_object()) failAt(p, fmt::format("expected an object (an object with a \"type\"), found {}", describeJson(j)));
    const std::vector<std::string> common{"type", "name", "material", "transform"};
    if (!j.contains("type")) {
      std::vector<std::string> all = common;
      all.insert(all.end(), {"center", "radius", "point", "normal", "corner", "edge1", "edge2", "points", "positions",
                             "triangles", "normals", "uvs", "file", "min", "max"});
      (void)ObjectReader(j, p, "an object", all);
      failAt(p, fmt::format("missing key 'type' in an object; expected one of: {}", fmt::join(kShapeTypes, ", ")));
    }
    Shape sh;
    const size_t typeIndex = readChoice(j["type"], jsonPointerAppend(p, "type"), kShapeTypes);
    const bool isBox = typeIndex == kBoxTypeIndex;
    sh.type = isBox ? ShapeType::Mesh : static_cast<ShapeType>(typeIndex);
    sh.sourceType = sh.type;
    sh.name = fmt::format("objects[{}]", index);
    std::vector<std::string> keys = common;
    switch (sh.type) {
      case ShapeType::Sphere: keys.insert(keys.end(), {"center", "radius"}); break;
      case ShapeType::Plane: keys.insert(keys.end(), {"point", "normal"}); break;
      case ShapeType::Quad: keys.insert(keys.end(), {"corner", "edge1", "edge2", "points"}); break;
      case ShapeType::Mesh:
        if (isBox) keys.insert(keys.end(), {"min", "max"});
        else keys.insert(keys.end(), {"positions", "triangles", "normals", "uvs", "file"});
        break;
    }
    const ObjectReader r(j, p, fmt::format("a {}", kShapeTypes[typeIndex]), keys);
    if (const auto* v = r.find("name")) sh.name = readString(*v, r.path("name"));
    sh.material = materialRef(r.require("material"), r.path("material"), s);
    Transform t;
    if (const auto* v = r.find("transform")) t = parseTransform(*v, r.path("transform"));
    sh.transform = t.imath();

    switch (sh.type) {
      case ShapeType::Sphere: {
        sh.center = readVec3(r.require("center"), r.path("center"));
        const Json& rad = r.require("radius");
        const float radius = readFloat(rad, r.path("radius"));
        if (!(radius > 0.0f)) failAt(r.path("radius"), fmt::format("expected a positive radius, found {}", rad.dump()));
        sh.radius = radius;
        if (const auto s2 = t.uniformScale()) {
          sh.center = t.point(sh.center);
          sh.radius = static_cast<float>(radius * *s2);
        } else {
          // An ellipsoid: no sphere primitive can hold it, so it becomes a fine mesh.
          const TriangleMesh m = tessellateSphere(sh.center, radius);
          sh.type = ShapeType::Mesh;
          sh.positions = m.positions;
          sh.normals = m.normals;
          sh.triangles = m.triangles;
          applyToMesh(sh, t);
        }
        break;
      }
      case ShapeType::Plane: {
        sh.point = t.point(readVec3(r.require("point"), r.path("point")));
        sh.normal = t.normal(readDirection(r.require("normal"), r.path("normal")));
        break;
      }
      case ShapeType::Quad: {
        Vec3 c, e1, e2;
        if (r.has("points")) {
          for (const char* k : {"corner", "edge1", "edge2"})
            if (r.has(k))
              failAt(r.path(k), fmt::format("a quad takes either \"points\" or corner/edge1/edge2, not both ('{}')", k), true);
          const std::string pp = r.path("points");
          const Json& pts = r.require("points");
          if (!pts.is_array() || pts.size() != 4)
            failAt(pp, fmt::format("expected 4 points [x, y, z] in order around the quad, found {}", describeJson(pts)));
          std::array<Vec3, 4> q;
          for (size_t i = 0; i < 4; ++i) q[i] = readVec3(pts[i], jsonPointerAppend(pp, i));
          c = q[0];
          e1 = q[1] - q[0];
          e2 = q[3] - q[0];
          const Vec3 miss = q[2] - (q[0] + e1 + e2);
          // Single-precision coordinates: allow a relative slack well above float rounding (~1e-7).
          const float size = std::max(e1.length(), e2.length());
          if (miss.length() > 1e-4f * size)
            failAt(jsonPointerAppend(pp, size_t{2}),
                   fmt::format("the four points do not form a parallelogram (point 3 is {} away from p0 + (p1 − p0) + (p3 − p0)); "
                               "use a mesh for a general quadrilateral", miss.length()));
        } else {
          c = readVec3(r.require("corner"), r.path("corner"));
          e1 = readVec3(r.require("edge1"), r.path("edge1"));
          e2 = readVec3(r.require("edge2"), r.path("edge2"));
        }
        if (!((e1 % e2).length() > 0.0f))
          failAt(r.has("points") ? r.path("points") : r.path("edge2"), "the quad's edges are parallel or of zero length; expected a quad of non-zero area");
        sh.corner = t.point(c);
        sh.edge1 = t.vector(e1);
        sh.edge2 = t.vector(e2);
        if (t.determinant() < 0.0) std::swap(sh.edge1, sh.edge2);  // keep the front side under a mirror
        break;
      }
      case ShapeType::Mesh: {
        if (isBox) {
          const Vec3 lo = readVec3(r.require("min"), r.path("min")), hi = readVec3(r.require("max"), r.path("max"));
          if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z))
            failAt(r.path("max"), fmt::format("expected max > min in x, y and z, found min [{}, {}, {}] and max [{}, {}, {}]",
                                              lo.x, lo.y, lo.z, hi.x, hi.y, hi.z));
          sh.box = std::array<Vec3, 2>{lo, hi};
          boxMesh(lo, hi, sh);
        } else if (const auto* f = r.find("file")) {
          for (const char* k : {"positions", "triangles", "normals", "uvs"})
            if (r.has(k)) failAt(r.path(k), fmt::format("a mesh takes either \"file\" or inline data, not both ('{}')", k), true);
          const std::string rel = readString(*f, r.path("file"));
          const std::filesystem::path fp = std::filesystem::path(baseDir_) / rel;
          try {
            const TriangleMesh m = loadObjMesh(fp.string());
            sh.positions = m.positions;
            sh.normals = m.normals;
            sh.triangles = m.triangles;
          } catch (const std::exception& e) {
            failAt(r.path("file"), e.what());
          }
        } else {
          inlineMesh(r, sh);
        }
        applyToMesh(sh, t);
        break;
      }
    }
    return sh;
  }

  RenderSettings render(const Json& j, const std::string& p) {
    std::vector<std::string> keys{"wavelengths", "spp", "seed", "sampling", "max_depth", "color_space", "observer", "white",
                                  "adaptation", "light_cutoff"};
    keys.insert(keys.end(), algorithmRenderKeys().begin(), algorithmRenderKeys().end());  // render_algorithm_keys.h
    const ObjectReader r(j, p, "the render settings", keys);
    RenderSettings rs;
    if (const auto* v = r.find("wavelengths")) {
      const long long n = readInteger(*v, r.path("wavelengths"), 1, 1024);
      if (!isSupportedWavelengthCount(n))
        failAt(r.path("wavelengths"), fmt::format("expected {} wavelengths, found {}", supportedWavelengthCountsText(), n));
      rs.wavelengths = static_cast<int>(n);
    }
    if (const auto* v = r.find("spp")) rs.spp = static_cast<int>(readInteger(*v, r.path("spp"), 1, kMaxSpp));
    if (const auto* v = r.find("seed")) rs.seed = static_cast<unsigned>(readInteger(*v, r.path("seed"), 0, 4294967295LL));
    if (const auto* v = r.find("sampling")) {
      static const WavelengthSampling modes[] = {WavelengthSampling::Visible, WavelengthSampling::Uniform, WavelengthSampling::Even};
      rs.sampling = modes[readChoice(*v, r.path("sampling"), {"visible", "uniform", "even"})];
    }
    if (const auto* v = r.find("max_depth")) rs.maxDepth = static_cast<int>(readInteger(*v, r.path("max_depth"), 0, kMaxRenderDepth));
    if (const auto* v = r.find("color_space")) {
      const std::string cs = readString(*v, r.path("color_space"));
      if (!findColorSpace(cs))
        failAt(r.path("color_space"), fmt::format("unknown colour space '{}'{}; known: {}", cs, didYouMean(cs, colorSpaceNames()),
                                                  fmt::join(colorSpaceNames(), ", ")));
      rs.colorSpace = cs;
    }
    if (const auto* v = r.find("observer")) {
      rs.observer = readChoice(*v, r.path("observer"), {"1931", "1964"}) == 0 ? Observer::CIE1931_2deg : Observer::CIE1964_10deg;
    }
    if (const auto* v = r.find("white")) {
      rs.white = spectra_.parse(*v, r.path("white"), RgbSpectrumKind::Illuminant);
      // Its chromaticity is what images are adapted from: without luminance it has none. Checked
      // for both observers, since the command line may choose the other.
      for (const Observer o : {Observer::CIE1931_2deg, Observer::CIE1964_10deg}) {
        try {
          (void)whiteXyz(*rs.white, o);
        } catch (const std::invalid_argument& e) {
          failAt(r.path("white"), fmt::format("expected a white with a luminance above 0: {}", e.what()));
        }
      }
    }
    if (const auto* v = r.find("adaptation")) {
      static const AdaptationMethod methods[] = {AdaptationMethod::Bradford, AdaptationMethod::CAT16, AdaptationMethod::None};
      rs.adaptation = methods[readChoice(*v, r.path("adaptation"), {"bradford", "cat16", "none"})];
    }
    if (const auto* v = r.find("light_cutoff")) rs.lightCutoff = readNonNegative(*v, r.path("light_cutoff"));
    parseAlgorithmRenderKeys(r, rs);  // algorithm, threshold, filter (render_algorithm_keys.cpp)
    return rs;
  }

  const Json& root_;
  std::string baseDir_;
  SpectrumParser spectra_;
  PartContext parts_{spectra_, baseDir_};
  std::map<std::string, int> materialIndex_;
  std::vector<std::string> materialNames_;
};

// nlohmann's message after its own "parse error at line L, column C: " prefix.
std::string syntaxMessage(const std::string& what) {
  const auto col = what.find(", column ");
  if (col != std::string::npos) {
    const auto colon = what.find(": ", col);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  const auto close = what.find("] ");
  return close != std::string::npos ? what.substr(close + 2) : what;
}

// The JSON problem that stopped the parse, as a SceneError.
[[noreturn]] void throwJsonProblem(const JsonDocument& doc, const JsonProblem& p, const std::string& path) {
  const TextPosition pos = positionOfOffset(doc.text(), p.offset);
  switch (p.kind) {
    case JsonProblem::Kind::Overflow:
      throw SceneError(path, pos.line, pos.column, p.pointer,
                       fmt::format("number {} is out of range; expected a finite number", p.message));
    case JsonProblem::Kind::NulByte:
      throw SceneError(path, pos.line, pos.column, "",
                       "JSON syntax error: unexpected NUL byte (0x00); a JSON text cannot contain one");
    case JsonProblem::Kind::TooDeep:
      throw SceneError(path, pos.line, pos.column, p.pointer,
                       fmt::format("arrays and objects nested more than {} deep; no part of a scene needs that many",
                                   kMaxJsonDepth));
    case JsonProblem::Kind::Syntax: break;
  }
  const std::string m = syntaxMessage(p.message);
  throw SceneError(path, pos.line, pos.column, "", m.rfind("syntax error ", 0) == 0 ? "JSON " + m : "JSON syntax error: " + m);
}

}  // namespace

Scene parseScene(std::string_view text, const std::string& path) {
  if (text.size() > kMaxInputFileBytes)
    throw SceneError(path, 0, 0, "", fmt::format("the scene is larger than {} MiB, the limit for a scene file", kMaxInputFileBytes >> 20));
  const JsonDocument doc = JsonDocument::parse(text, kMaxJsonDepth);
  if (const auto& p = doc.problem()) throwJsonProblem(doc, *p, path);
  if (const auto& d = doc.firstDuplicateKey()) {
    const auto slash = d->pointer.rfind('/');
    throw SceneError(path, d->position.line, d->position.column, d->pointer,
                     fmt::format("duplicate key '{}'; each key may appear once in an object", d->pointer.substr(slash + 1)));
  }
  Scene scene;
  try {
    Builder b(doc.root(), path);
    scene = b.build(path);
  } catch (const JsonPathError& e) {
    const auto loc = doc.locate(e.pointer(), e.atKey() ? JsonLocator::Part::Key : JsonLocator::Part::Value);
    throw SceneError(path, loc.position.line, loc.position.column, e.pointer(), e.message());
  }
  // The builder descends far less than kMaxJsonDepth levels, so what was cut off cannot have
  // changed its verdict: its errors (an unknown key above the deep part, say) come first.
  if (const auto& d = doc.tooDeep()) throwJsonProblem(doc, *d, path);
  return scene;
}

Scene loadScene(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path);
  } catch (const InputFileError& e) {
    throw SceneError(path, 0, 0, "", fmt::format("cannot read the scene file: {}", e.what()));
  }
  return parseScene(text, path);
}

}  // namespace spectral
