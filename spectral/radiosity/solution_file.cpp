#include "solution_file.h"

#include <fmt/format.h>

#include <Imath/ImathBox.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace spectral::radiosity {
namespace {

using nlohmann::json;

const char* solverName(RadiositySolver s) { return radiositySolverName(s); }

[[noreturn]] void fail(const std::string& path, const std::string& ptr, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: at {}: {}", path, ptr.empty() ? "/" : ptr, what));
}

const json& member(const std::string& path, const json& j, const std::string& ptr, const char* key) {
  if (!j.is_object()) fail(path, ptr, "expected an object");
  const auto it = j.find(key);
  if (it == j.end()) fail(path, ptr, fmt::format("missing key '{}'", key));
  return *it;
}

const json& array(const std::string& path, const json& j, const std::string& ptr, size_t size = 0) {
  if (!j.is_array()) fail(path, ptr, "expected an array");
  if (size && j.size() != size) fail(path, ptr, fmt::format("expected {} entries, found {}", size, j.size()));
  return j;
}

float number(const std::string& path, const json& j, const std::string& ptr, bool nonNegative) {
  if (!j.is_number()) fail(path, ptr, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || std::fabs(v) > 3.4e38 || (nonNegative && v < 0.0))
    fail(path, ptr, nonNegative ? "expected a finite number ≥ 0" : "expected a finite number");
  return static_cast<float>(v);
}

}  // namespace

DisplaySolution displaySolution(const Scene& scene, const ElementMesh& mesh, const Solution& sol) {
  DisplaySolution d;
  d.scene = scene.path;
  d.vertices = mesh.positions;
  d.settings = scene.render.radiosity;
  d.elements = static_cast<int>(mesh.elements.size());
  d.iterations = sol.stats.iterations;
  d.residual = sol.stats.residual;
  d.seconds = sol.stats.seconds;
  d.formFactorSeconds = sol.stats.formFactorSeconds;
  // An emitter lying in another surface's plane (the measured Cornell box's light lies in its
  // ceiling's plane) ties with it in the raster path's depth test, and the two z-fight. The
  // drawn vertices of emitting elements are moved off the plane, along the side they emit from,
  // by 1e-5 of the scene's extent (0.01 mm in the Cornell box), so the emitter is what is seen.
  Imath::Box3f bounds;
  for (const auto& p : mesh.positions) bounds.extendBy(p);
  const float shift = bounds.isEmpty() ? 0.0f : 1e-5f * (bounds.max - bounds.min).length();
  std::vector<Imath::V3f> offset(mesh.positions.size(), Imath::V3f(0.0f));
  std::vector<double> area(mesh.positions.size(), 0.0);
  std::vector<std::array<double, kBins>> f(mesh.positions.size()), b(mesh.positions.size());
  for (size_t e = 0; e < mesh.elements.size(); ++e) {
    const Element& el = mesh.elements[e];
    if (el.shape < 0) continue;  // an area light's own element is not drawn
    d.triangles.push_back(el.v);
    d.elementOf.push_back(static_cast<int>(e));
    for (int v : el.v) {
      const auto vi = static_cast<size_t>(v);
      area[vi] += el.area;
      for (int k = 0; k < kBins; ++k) {
        f[vi][static_cast<size_t>(k)] += el.area * sol.displayed(2 * e, k);
        b[vi][static_cast<size_t>(k)] += el.area * sol.displayed(2 * e + 1, k);
      }
    }
    for (int side = 0; side < 2; ++side) {
      const BinSpectrum& em = mesh.emit[e][static_cast<size_t>(side)];
      if (!(*std::max_element(em.begin(), em.end()) > 0.0f)) continue;
      for (int v : el.v) offset[static_cast<size_t>(v)] += side == 0 ? el.normal : -el.normal;
    }
  }
  for (size_t v = 0; v < offset.size(); ++v)
    if (offset[v].length() > 0.0f) d.vertices[v] += offset[v].normalized() * shift;
  d.front.assign(mesh.positions.size(), BinSpectrum{});
  d.back.assign(mesh.positions.size(), BinSpectrum{});
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    if (!(area[v] > 0.0)) continue;
    for (int k = 0; k < kBins; ++k) {
      d.front[v][static_cast<size_t>(k)] = static_cast<float>(f[v][static_cast<size_t>(k)] / area[v] / std::numbers::pi);
      d.back[v][static_cast<size_t>(k)] = static_cast<float>(b[v][static_cast<size_t>(k)] / area[v] / std::numbers::pi);
    }
  }
  return d;
}

void writeSolution(const std::string& path, const DisplaySolution& s, AtomicWriteSet* set) {
  json j;
  j["format"] = "spectral-radiosity-solution";
  j["version"] = 1;
  j["scene"] = s.scene;
  json edges = json::array();
  for (int b = 0; b <= kBins; ++b) edges.push_back(binEdge(b));
  j["bins_nm"] = edges;
  j["settings"] = {{"solver", solverName(s.settings.solver)}, {"elements", s.settings.elements}, {"max_edge", s.settings.maxEdge},
                   {"threshold", s.settings.threshold}, {"max_iterations", s.settings.maxIterations}, {"ambient", s.settings.ambient}};
  j["stats"] = {{"elements", s.elements}, {"iterations", s.iterations}, {"residual", s.residual}, {"seconds", s.seconds},
                {"form_factor_seconds", s.formFactorSeconds}};
  json v = json::array(), t = json::array(), fr = json::array(), bk = json::array();
  for (const auto& p : s.vertices) v.push_back({p.x, p.y, p.z});
  for (const auto& tri : s.triangles) t.push_back({tri[0], tri[1], tri[2]});
  for (const auto& r : s.front) fr.push_back(r);
  for (const auto& r : s.back) bk.push_back(r);
  j["vertices"] = std::move(v);
  j["triangles"] = std::move(t);
  j["radiance"] = {{"front", std::move(fr)}, {"back", std::move(bk)}};
  const std::string text = j.dump();
  writeAtomically(
      path,
      [&](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary);
        out << text << '\n';
        out.close();
        if (!out) throw std::runtime_error("write failed");
      },
      set);
}

DisplaySolution readSolution(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the radiosity solution file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  json j;
  try {
    j = json::parse(ss.str());
  } catch (const json::parse_error& e) {
    throw std::runtime_error(fmt::format("{}: byte {}: not a JSON document ({})", path, e.byte, e.what()));
  }
  const json& fmtKey = member(path, j, "", "format");
  if (!fmtKey.is_string() || fmtKey.get<std::string>() != "spectral-radiosity-solution")
    fail(path, "/format", "expected \"spectral-radiosity-solution\"");
  const json& ver = member(path, j, "", "version");
  if (!ver.is_number_integer() || ver.get<int>() != 1) fail(path, "/version", "expected 1");
  const json& edges = array(path, member(path, j, "", "bins_nm"), "/bins_nm", kBins + 1);
  for (int b = 0; b <= kBins; ++b)
    if (number(path, edges[static_cast<size_t>(b)], fmt::format("/bins_nm/{}", b), true) != binEdge(b))
      fail(path, fmt::format("/bins_nm/{}", b), fmt::format("expected the bin edge {} nm of this version", binEdge(b)));
  DisplaySolution d;
  if (const auto it = j.find("scene"); it != j.end() && it->is_string()) d.scene = it->get<std::string>();
  if (const auto it = j.find("stats"); it != j.end() && it->is_object()) {
    d.elements = it->value("elements", 0);
    d.iterations = it->value("iterations", 0);
    d.residual = it->value("residual", 0.0);
    d.seconds = it->value("seconds", 0.0);
    d.formFactorSeconds = it->value("form_factor_seconds", 0.0);
  }
  const json& verts = array(path, member(path, j, "", "vertices"), "/vertices");
  for (size_t i = 0; i < verts.size(); ++i) {
    const std::string p = fmt::format("/vertices/{}", i);
    const json& a = array(path, verts[i], p, 3);
    d.vertices.emplace_back(number(path, a[0], p + "/0", false), number(path, a[1], p + "/1", false), number(path, a[2], p + "/2", false));
  }
  const json& tris = array(path, member(path, j, "", "triangles"), "/triangles");
  for (size_t i = 0; i < tris.size(); ++i) {
    const std::string p = fmt::format("/triangles/{}", i);
    const json& a = array(path, tris[i], p, 3);
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const json& x = a[static_cast<size_t>(k)];
      if (!x.is_number_integer() || x.get<long long>() < 0 || x.get<long long>() >= static_cast<long long>(d.vertices.size()))
        fail(path, fmt::format("{}/{}", p, k), fmt::format("expected a vertex index from 0 to {}", d.vertices.size() - 1));
      t[static_cast<size_t>(k)] = x.get<int>();
    }
    d.triangles.push_back(t);
  }
  const json& rad = member(path, j, "", "radiance");
  for (const char* side : {"front", "back"}) {
    const std::string p = fmt::format("/radiance/{}", side);
    const json& rows = array(path, member(path, rad, "/radiance", side), p, 0);
    if (rows.size() != d.vertices.size())
      fail(path, p, fmt::format("expected one row per vertex ({}), found {}", d.vertices.size(), rows.size()));
    auto& out = std::string(side) == "front" ? d.front : d.back;
    for (size_t i = 0; i < rows.size(); ++i) {
      const std::string pr = fmt::format("{}/{}", p, i);
      const json& row = array(path, rows[i], pr, kBins);
      BinSpectrum r{};
      for (int k = 0; k < kBins; ++k) r[static_cast<size_t>(k)] = number(path, row[static_cast<size_t>(k)], fmt::format("{}/{}", pr, k), true);
      out.push_back(r);
    }
  }
  return d;
}

}  // namespace spectral::radiosity
