#include "embree_scene.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace spectral {

namespace {

struct D3 {
  double x = 0, y = 0, z = 0;
};
D3 toD(const Imath::V3f& v) { return {v.x, v.y, v.z}; }
double dot(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 sub(const D3& a, const D3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 madd(const D3& a, double s, const D3& b) { return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z}; }

bool finite(const Imath::V3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct SphereData {
  D3 center;
  double radius;
};
struct PlaneData {
  D3 point, normal;  // unit normal
};

// Ray–sphere in double: a·t² + 2β·t + c = 0 with f = o − c₀, a = d·d, β = f·d, c = f·f − r².
// The discriminant is formed as a·(r² − |f − (β/a)·d|²), which keeps its precision when the
// sphere is small against its distance (the cancellation in β² − a·c is avoided), and the
// roots come from q = −β − sign(β)·√disc as c/q and q/a.
bool sphereRoots(const SphereData& s, const D3& o, const D3& d, double& t0, double& t1) {
  const D3 f = sub(o, s.center);
  const double a = dot(d, d);
  if (!(a > 0.0)) return false;
  const double beta = dot(f, d);
  const D3 l = madd(f, -beta / a, d);
  const double disc = a * (s.radius * s.radius - dot(l, l));
  if (disc < 0.0) return false;
  const double q = -beta - std::copysign(std::sqrt(disc), beta);
  const double c = dot(f, f) - s.radius * s.radius;
  if (q == 0.0) {  // ray through the centre from the centre: c < 0, roots ±√(−c/a)
    t1 = std::sqrt(std::max(-c / a, 0.0));
    t0 = -t1;
    return true;
  }
  t0 = c / q;
  t1 = q / a;
  if (t0 > t1) std::swap(t0, t1);
  return true;
}

bool planeRoot(const PlaneData& p, const D3& o, const D3& d, double& t) {
  const double denom = dot(p.normal, d);
  if (!(std::fabs(denom) > 1e-300)) return false;
  t = dot(p.normal, sub(p.point, o)) / denom;
  return std::isfinite(t);
}

// Geometry of user type: shared by spheres and planes.
enum class Kind { Spheres, Planes, Quads, Mesh };

struct GeometryRecord {
  Kind kind = Kind::Mesh;
  std::vector<int> shapeOfPrim;  // Spheres, Planes, Quads: one shape per primitive
  int meshShape = -1;            // Mesh: the shape
  std::vector<SphereData> spheres;
  std::vector<PlaneData> planes;
  std::vector<Imath::V3f> quadNormal;  // Quads: unit edge1 × edge2
  double planeExtent = 1e6;            // Planes: half size of their bounding boxes
};

template <class Data, class Root>
void userIntersect(const RTCIntersectFunctionNArguments* args, const std::vector<Data>& prims, Root root) {
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  const Data& prim = prims[args->primID];
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const D3 o{RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i), RTCRayN_org_z(ray, args->N, i)};
    const D3 d{RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i), RTCRayN_dir_z(ray, args->N, i)};
    const double tnear = RTCRayN_tnear(ray, args->N, i);
    const double tfar = RTCRayN_tfar(ray, args->N, i);
    double t;
    if (!root(prim, o, d, tnear, tfar, t)) continue;
    RTCRayN_tfar(ray, args->N, i) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, args->N, i) = 0.0f;  // the normal is recomputed from the primitive
    RTCHitN_Ng_y(hit, args->N, i) = 0.0f;
    RTCHitN_Ng_z(hit, args->N, i) = 1.0f;
    RTCHitN_u(hit, args->N, i) = 0.0f;
    RTCHitN_v(hit, args->N, i) = 0.0f;
    RTCHitN_primID(hit, args->N, i) = args->primID;
    RTCHitN_geomID(hit, args->N, i) = args->geomID;
    RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
  }
}

template <class Data, class Root>
void userOccluded(const RTCOccludedFunctionNArguments* args, const std::vector<Data>& prims, Root root) {
  const Data& prim = prims[args->primID];
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const D3 o{RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
               RTCRayN_org_z(args->ray, args->N, i)};
    const D3 d{RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
               RTCRayN_dir_z(args->ray, args->N, i)};
    double t;
    if (root(prim, o, d, RTCRayN_tnear(args->ray, args->N, i), RTCRayN_tfar(args->ray, args->N, i), t))
      RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
  }
}

// The nearest root within [tnear, tfar].
bool sphereHit(const SphereData& s, const D3& o, const D3& d, double tnear, double tfar, double& t) {
  double t0, t1;
  if (!sphereRoots(s, o, d, t0, t1)) return false;
  if (t0 >= tnear && t0 <= tfar) t = t0;
  else if (t1 >= tnear && t1 <= tfar) t = t1;
  else return false;
  return true;
}
bool planeHit(const PlaneData& p, const D3& o, const D3& d, double tnear, double tfar, double& t) {
  return planeRoot(p, o, d, t) && t >= tnear && t <= tfar;
}

void sphereIntersectFn(const RTCIntersectFunctionNArguments* a) {
  userIntersect(a, static_cast<const GeometryRecord*>(a->geometryUserPtr)->spheres, sphereHit);
}
void sphereOccludedFn(const RTCOccludedFunctionNArguments* a) {
  userOccluded(a, static_cast<const GeometryRecord*>(a->geometryUserPtr)->spheres, sphereHit);
}
void planeIntersectFn(const RTCIntersectFunctionNArguments* a) {
  userIntersect(a, static_cast<const GeometryRecord*>(a->geometryUserPtr)->planes, planeHit);
}
void planeOccludedFn(const RTCOccludedFunctionNArguments* a) {
  userOccluded(a, static_cast<const GeometryRecord*>(a->geometryUserPtr)->planes, planeHit);
}

// Bounds grow by a relative margin so float rounding never cuts off a double-precision hit.
float growDown(double v) { return std::nextafter(static_cast<float>(v - 1e-6 * (std::fabs(v) + 1.0)), -INFINITY); }
float growUp(double v) { return std::nextafter(static_cast<float>(v + 1e-6 * (std::fabs(v) + 1.0)), INFINITY); }


void sphereBoundsFn(const RTCBoundsFunctionArguments* a) {
  const auto* rec = static_cast<const GeometryRecord*>(a->geometryUserPtr);
  const SphereData& s = rec->spheres[a->primID];
  RTCBounds* b = a->bounds_o;
  b->lower_x = growDown(s.center.x - s.radius);
  b->lower_y = growDown(s.center.y - s.radius);
  b->lower_z = growDown(s.center.z - s.radius);
  b->upper_x = growUp(s.center.x + s.radius);
  b->upper_y = growUp(s.center.y + s.radius);
  b->upper_z = growUp(s.center.z + s.radius);
}

// A plane's box: the cube of half size planeExtent, flat (up to a margin) along an axis normal.
void planeBoundsFn(const RTCBoundsFunctionArguments* a) {
  const auto* rec = static_cast<const GeometryRecord*>(a->geometryUserPtr);
  const PlaneData& p = rec->planes[a->primID];
  const double e = rec->planeExtent;
  const double pn[3] = {p.normal.x, p.normal.y, p.normal.z};
  const double pp[3] = {p.point.x, p.point.y, p.point.z};
  float lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    const bool axisNormal = std::fabs(pn[k]) == 1.0;
    lo[k] = axisNormal ? growDown(pp[k] - 1e-4 * (std::fabs(pp[k]) + 1.0)) : static_cast<float>(-e);
    hi[k] = axisNormal ? growUp(pp[k] + 1e-4 * (std::fabs(pp[k]) + 1.0)) : static_cast<float>(e);
  }
  RTCBounds* b = a->bounds_o;
  b->lower_x = lo[0];
  b->lower_y = lo[1];
  b->lower_z = lo[2];
  b->upper_x = hi[0];
  b->upper_y = hi[1];
  b->upper_z = hi[2];
}

// Embree reports errors through a callback; the first one is kept and thrown after the commit.
struct ErrorSink {
  std::mutex mutex;
  std::string first;
};

void errorFn(void* user, RTCError code, const char* str) {
  auto* sink = static_cast<ErrorSink*>(user);
  std::lock_guard<std::mutex> lock(sink->mutex);
  if (sink->first.empty()) sink->first = fmt::format("Embree error {}: {}", static_cast<int>(code), str ? str : "");
}

}  // namespace

struct EmbreeScene::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<std::unique_ptr<GeometryRecord>> records;  // by geomID
  const Scene* source = nullptr;
  float planeExtent = 1e6f;
  ErrorSink errors;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

// Commits the geometry, attaches it to the scene, and keeps its record under its geomID.
using Records = std::vector<std::unique_ptr<GeometryRecord>>;
void attach(RTCScene scene, Records& records, RTCGeometry g, std::unique_ptr<GeometryRecord> record) {
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  if (records.size() <= id) records.resize(id + 1);
  records[id] = std::move(record);
}

// A user geometry of `count` primitives (spheres or planes) with its callbacks.
void attachUser(RTCDevice device, RTCScene scene, Records& records, unsigned count, std::unique_ptr<GeometryRecord> record,
                RTCBoundsFunction bounds, RTCIntersectFunctionN intersect, RTCOccludedFunctionN occluded) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, count);
  rtcSetGeometryUserData(g, record.get());
  rtcSetGeometryBoundsFunction(g, bounds, nullptr);
  rtcSetGeometryIntersectFunction(g, intersect);
  rtcSetGeometryOccludedFunction(g, occluded);
  attach(scene, records, g, std::move(record));
}

}  // namespace

float EmbreeScene::rayOffset(const Imath::V3f& P) {
  const float m = std::max({std::fabs(P.x), std::fabs(P.y), std::fabs(P.z), 1.0f});
  return 1e-4f * m;
}

EmbreeScene::EmbreeScene(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.source = &scene;
  const std::string where = scene.path.empty() ? std::string("scene") : scene.path;
  auto fail = [&](const Shape& s, const std::string& what) {
    throw std::invalid_argument(fmt::format("{}: {}: {}", where, s.name.empty() ? "object" : s.name, what));
  };

  // Planes are infinite; Embree needs finite bounds. They extend this far from the origin: far
  // beyond every other object and the camera (a hit beyond it is below float resolution anyway).
  float reach = std::max({std::fabs(scene.camera.position.x), std::fabs(scene.camera.position.y),
                          std::fabs(scene.camera.position.z), 1.0f});
  for (const Shape& s : scene.shapes) {
    auto grow = [&](const Imath::V3f& p) {
      if (finite(p)) reach = std::max({reach, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    };
    grow(s.center + Imath::V3f(s.radius));
    grow(s.center - Imath::V3f(s.radius));
    grow(s.point);
    grow(s.corner);
    grow(s.corner + s.edge1 + s.edge2);
    for (const auto& p : s.positions) grow(p);
  }
  im.planeExtent = std::min(1e6f * reach, 1e15f);

  im.device = rtcNewDevice(nullptr);
  if (!im.device)
    throw std::runtime_error(fmt::format("Embree: cannot create a device (error {})", static_cast<int>(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(im.device, errorFn, &im.errors);
  im.scene = rtcNewScene(im.device);
  rtcSetSceneFlags(im.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(im.scene, RTC_BUILD_QUALITY_HIGH);

  auto spheres = std::make_unique<GeometryRecord>();
  spheres->kind = Kind::Spheres;
  auto planes = std::make_unique<GeometryRecord>();
  planes->kind = Kind::Planes;
  planes->planeExtent = im.planeExtent;
  auto quads = std::make_unique<GeometryRecord>();
  quads->kind = Kind::Quads;
  std::vector<Imath::V3f> quadVerts;

  for (size_t i = 0; i < scene.shapes.size(); ++i) {
    const Shape& s = scene.shapes[i];
    const int idx = static_cast<int>(i);
    if (s.material < 0 || static_cast<size_t>(s.material) >= scene.materials.size())
      fail(s, fmt::format("material index {} is out of range (the scene has {} materials)", s.material,
                          scene.materials.size()));
    switch (s.type) {
      case ShapeType::Sphere:
        if (!finite(s.center)) fail(s, "sphere centre must be finite");
        if (!(s.radius > 0.0f) || !std::isfinite(s.radius))
          fail(s, fmt::format("sphere radius must be a positive finite number, got {}", s.radius));
        spheres->spheres.push_back({toD(s.center), static_cast<double>(s.radius)});
        spheres->shapeOfPrim.push_back(idx);
        break;
      case ShapeType::Plane: {
        if (!finite(s.point) || !finite(s.normal)) fail(s, "plane point and normal must be finite");
        D3 n = toD(s.normal);
        const double len = std::sqrt(dot(n, n));
        if (!(len > 0.0)) fail(s, "plane normal must not be the zero vector");
        n = {n.x / len, n.y / len, n.z / len};
        planes->planes.push_back({toD(s.point), n});
        planes->shapeOfPrim.push_back(idx);
        break;
      }
      case ShapeType::Quad: {
        if (!finite(s.corner) || !finite(s.edge1) || !finite(s.edge2)) fail(s, "quad corner and edges must be finite");
        const Imath::V3f n = s.edge1.cross(s.edge2);
        const float len = n.length();
        if (!(len > 0.0f)) fail(s, "quad edges must not be parallel or zero (the quad has no area)");
        quads->quadNormal.push_back(n / len);
        quads->shapeOfPrim.push_back(idx);
        quadVerts.push_back(s.corner);
        quadVerts.push_back(s.corner + s.edge1);
        quadVerts.push_back(s.corner + s.edge1 + s.edge2);
        quadVerts.push_back(s.corner + s.edge2);
        break;
      }
      case ShapeType::Mesh: {
        if (s.triangles.empty()) fail(s, "mesh has no triangles");
        if (!s.normals.empty() && s.normals.size() != s.positions.size())
          fail(s, fmt::format("mesh has {} normals for {} vertices (give one per vertex, or none)", s.normals.size(),
                              s.positions.size()));
        for (size_t v = 0; v < s.positions.size(); ++v)
          if (!finite(s.positions[v])) fail(s, fmt::format("mesh vertex {} is not finite", v));
        for (size_t t = 0; t < s.triangles.size(); ++t)
          for (int k : s.triangles[t])
            if (k < 0 || static_cast<size_t>(k) >= s.positions.size())
              fail(s, fmt::format("triangle {} refers to vertex {}, but the mesh has {} vertices", t, k,
                                  s.positions.size()));
        RTCGeometry g = rtcNewGeometry(im.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), s.positions.size()));
        auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                  3 * sizeof(unsigned), s.triangles.size()));
        if (!vb || !ib) {
          rtcReleaseGeometry(g);
          throw std::runtime_error(fmt::format("{}: {}: Embree could not allocate the mesh buffers", where, s.name));
        }
        for (size_t v = 0; v < s.positions.size(); ++v) {
          vb[3 * v] = s.positions[v].x;
          vb[3 * v + 1] = s.positions[v].y;
          vb[3 * v + 2] = s.positions[v].z;
        }
        for (size_t t = 0; t < s.triangles.size(); ++t)
          for (int k = 0; k < 3; ++k) ib[3 * t + k] = static_cast<unsigned>(s.triangles[t][k]);
        auto rec = std::make_unique<GeometryRecord>();
        rec->kind = Kind::Mesh;
        rec->meshShape = idx;
        attach(im.scene, im.records, g, std::move(rec));
        break;
      }
    }
  }

  if (!spheres->spheres.empty()) {
    const auto count = static_cast<unsigned>(spheres->spheres.size());
    attachUser(im.device, im.scene, im.records, count, std::move(spheres), sphereBoundsFn, sphereIntersectFn, sphereOccludedFn);
  }
  if (!planes->planes.empty()) {
    const auto count = static_cast<unsigned>(planes->planes.size());
    attachUser(im.device, im.scene, im.records, count, std::move(planes), planeBoundsFn, planeIntersectFn, planeOccludedFn);
  }
  if (!quads->quadNormal.empty()) {
    RTCGeometry g = rtcNewGeometry(im.device, RTC_GEOMETRY_TYPE_QUAD);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), quadVerts.size()));
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                                              4 * sizeof(unsigned), quads->quadNormal.size()));
    if (!vb || !ib) {
      rtcReleaseGeometry(g);
      throw std::runtime_error(fmt::format("{}: Embree could not allocate the quad buffers", where));
    }
    for (size_t v = 0; v < quadVerts.size(); ++v) {
      vb[3 * v] = quadVerts[v].x;
      vb[3 * v + 1] = quadVerts[v].y;
      vb[3 * v + 2] = quadVerts[v].z;
    }
    for (size_t q = 0; q < quads->quadNormal.size(); ++q)
      for (unsigned k = 0; k < 4; ++k) ib[4 * q + k] = static_cast<unsigned>(4 * q + k);
    attach(im.scene, im.records, g, std::move(quads));
  }

  rtcCommitScene(im.scene);
  if (!im.errors.first.empty()) throw std::runtime_error(fmt::format("{}: {}", where, im.errors.first));
}

EmbreeScene::~EmbreeScene() = default;

namespace {
void fillRay(const Ray& r, RTCRay& out) {
  out.org_x = r.origin.x;
  out.org_y = r.origin.y;
  out.org_z = r.origin.z;
  out.tnear = r.tmin;
  out.dir_x = r.dir.x;
  out.dir_y = r.dir.y;
  out.dir_z = r.dir.z;
  out.time = 0.0f;
  out.tfar = r.tmax;
  out.mask = 0xFFFFFFFFu;
  out.id = 0;
  out.flags = 0;
}
}  // namespace

bool EmbreeScene::intersect(const Ray& ray, Hit& hit) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  fillRay(ray, rh.ray);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  finishHit(ray, rh.hit.geomID, rh.hit.primID, rh.ray.tfar, rh.hit.u, rh.hit.v, hit);
  return true;
}

namespace {
// Embree's verdict on an occlusion query: it sets tfar to −∞ when something blocks the ray.
bool blockedTfar(float tfar) { return tfar < 0.0f && std::isinf(tfar); }

// The packets below are Embree's 16-wide ones.
static_assert(kRayPacket == 16, "intersectPacket and occludedPacket use RTCRayHit16 and RTCRay16");

// Lanes k < count of a packet from rays[k], the others repeating the first ray, masked off.
void fillPacket(const Ray* rays, int count, RTCRay16& p, int* valid) {
  for (int k = 0; k < kRayPacket; ++k) {
    const Ray& r = rays[k < count ? k : 0];
    valid[k] = k < count ? -1 : 0;
    p.org_x[k] = r.origin.x;
    p.org_y[k] = r.origin.y;
    p.org_z[k] = r.origin.z;
    p.tnear[k] = r.tmin;
    p.dir_x[k] = r.dir.x;
    p.dir_y[k] = r.dir.y;
    p.dir_z[k] = r.dir.z;
    p.time[k] = 0.0f;
    p.tfar[k] = r.tmax;
    p.mask[k] = 0xFFFFFFFFu;
    p.id[k] = 0;
    p.flags[k] = 0;
  }
}
}  // namespace

void EmbreeScene::intersectPacket(const Ray* rays, int count, Hit* hits, bool* found) const {
  count = std::clamp(count, 0, kRayPacket);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  // Not RTC_INTERSECT_CONTEXT_FLAG_COHERENT: with it, bench_render's primary rays took 4 ns
  // more each (99 against 95 ns), and the hits are the same.
  alignas(64) int valid[kRayPacket];
  alignas(64) RTCRayHit16 p;
  fillPacket(rays, count, p.ray, valid);
  for (int k = 0; k < kRayPacket; ++k) {
    p.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    p.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
    p.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
  if (count > 0) rtcIntersect16(valid, impl_->scene, &ctx, &p);
  for (int k = 0; k < count; ++k) {
    found[k] = p.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    if (found[k]) finishHit(rays[k], p.hit.geomID[k], p.hit.primID[k], p.ray.tfar[k], p.hit.u[k], p.hit.v[k], hits[k]);
  }
}

void EmbreeScene::occludedPacket(const Ray* rays, int count, bool* blocked) const {
  count = std::clamp(count, 0, kRayPacket);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  alignas(64) int valid[kRayPacket];
  alignas(64) RTCRay16 p;
  fillPacket(rays, count, p, valid);
  if (count > 0) rtcOccluded16(valid, impl_->scene, &ctx, &p);
  for (int k = 0; k < count; ++k) blocked[k] = blockedTfar(p.tfar[k]);
}

void EmbreeScene::finishHit(const Ray& ray, unsigned geomID, unsigned prim, float t, float hu, float hv, Hit& hit) const {
  const GeometryRecord& rec = *impl_->records[geomID];
  hit.t = t;
  hit.u = 0.0f;
  hit.v = 0.0f;
  hit.prim = 0;
  switch (rec.kind) {
    case Kind::Spheres: {
      // Projected back onto the sphere in double: the point lies on the surface to float precision.
      const SphereData& s = rec.spheres[prim];
      const D3 p = madd(toD(ray.origin), hit.t, toD(ray.dir));
      D3 n = sub(p, s.center);
      const double len = std::sqrt(dot(n, n));
      n = len > 0.0 ? D3{n.x / len, n.y / len, n.z / len} : D3{0, 0, 1};
      const D3 q = madd(s.center, s.radius, n);
      hit.P = Imath::V3f(static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z));
      hit.Ng = Imath::V3f(static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z));
      hit.Ns = hit.Ng;
      hit.shape = rec.shapeOfPrim[prim];
      break;
    }
    case Kind::Planes: {
      const PlaneData& pl = rec.planes[prim];
      D3 p = madd(toD(ray.origin), hit.t, toD(ray.dir));
      p = madd(p, -dot(sub(p, pl.point), pl.normal), pl.normal);
      hit.P = Imath::V3f(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
      hit.Ng = Imath::V3f(static_cast<float>(pl.normal.x), static_cast<float>(pl.normal.y),
                          static_cast<float>(pl.normal.z));
      hit.Ns = hit.Ng;
      hit.shape = rec.shapeOfPrim[prim];
      break;
    }
    case Kind::Quads:
      hit.P = ray.origin + hit.t * ray.dir;
      hit.Ng = rec.quadNormal[prim];
      hit.Ns = hit.Ng;
      hit.u = hu;
      hit.v = hv;
      hit.shape = rec.shapeOfPrim[prim];
      break;
    case Kind::Mesh: {
      const Shape& s = impl_->source->shapes[rec.meshShape];
      const auto& tri = s.triangles[prim];
      const Imath::V3f& p0 = s.positions[tri[0]];
      const Imath::V3f& p1 = s.positions[tri[1]];
      const Imath::V3f& p2 = s.positions[tri[2]];
      const float u = hu, v = hv, w = 1.0f - u - v;
      hit.P = w * p0 + u * p1 + v * p2;  // on the triangle, rather than o + t·d
      Imath::V3f ng = (p1 - p0).cross(p2 - p0);
      const float len = ng.length();
      ng = len > 0.0f ? ng / len : Imath::V3f(0, 0, 1);
      Imath::V3f ns = ng;
      if (!s.normals.empty()) {
        const Imath::V3f n = w * s.normals[tri[0]] + u * s.normals[tri[1]] + v * s.normals[tri[2]];
        const float nl = n.length();
        if (nl > 0.0f && std::isfinite(nl)) {
          ns = n / nl;
          if (ns.dot(ng) < 0.0f) ng = -ng;  // the winding yields to the given normals
        }
      }
      hit.Ng = ng;
      hit.Ns = ns;
      hit.u = u;
      hit.v = v;
      hit.prim = static_cast<int>(prim);
      hit.shape = rec.meshShape;
      break;
    }
  }
}

bool EmbreeScene::occluded(const Ray& ray) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  fillRay(ray, r);
  rtcOccluded1(impl_->scene, &ctx, &r);
  return blockedTfar(r.tfar);
}

RTCScene EmbreeScene::handle() const { return impl_->scene; }
RTCDevice EmbreeScene::device() const { return impl_->device; }

}  // namespace spectral
