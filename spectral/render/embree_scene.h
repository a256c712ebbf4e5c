// The scene's geometry in Embree 3: every intersection of every integrator goes through here.
// Spheres and planes are Embree user geometry intersected in double precision (exact hits: the
// hit point is projected back onto the surface); quads are Embree quads, meshes Embree triangle
// meshes with optional interpolated vertex normals. Embree's headers stay in the .cpp.
#pragma once
#include <memory>

#include "../scene/scene.h"
#include "ray.h"

typedef struct RTCDeviceTy* RTCDevice;  // Embree's handles, declared exactly as rtcore.h does
typedef struct RTCSceneTy* RTCScene;

namespace spectral {

// Rays per packet of intersectPacket and occludedPacket: Embree's 16-wide packets. For the
// renderer's rows of camera rays one costs 7.2 ns a ray against 8.9 ns for 8-wide packets
// (bench_render BM_EmbreeRawRowPacket/8 and /16); where the CPU is narrower, Embree traces it
// as narrower packets.
inline constexpr int kRayPacket = 16;

class EmbreeScene {
 public:
  // Throws std::invalid_argument naming the shape for degenerate or non-finite geometry, and
  // std::runtime_error when Embree reports an error.
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Closest hit with t in [ray.tmin, ray.tmax]; fills hit and returns true, or returns false.
  bool intersect(const Ray& ray, Hit& hit) const;
  // The closest hits of count ≤ kRayPacket rays in one of Embree's packets: found[i] and hits[i]
  // as intersect(rays[i], hits[i]) would give them (the same t for spheres and planes, which are
  // intersected by the same code per ray; quads and meshes by Embree's packet kernels, which may
  // round t, u, v in the last bit differently). For coherent rays (a pixel's or a row's camera
  // rays) a packet costs a fraction of as many single queries (bench_render BM_EmbreeRawRowPacket).
  void intersectPacket(const Ray* rays, int count, Hit* hits, bool* found) const;
  // Whether anything lies on the ray with t in [ray.tmin, ray.tmax] (shadow rays).
  bool occluded(const Ray& ray) const;
  // blocked[i] = occluded(rays[i]) for count ≤ kRayPacket rays, traced as one of Embree's packets
  // (shadow rays of neighbouring shading points, direct_lighting.h's ShadowPacket).
  void occludedPacket(const Ray* rays, int count, bool* blocked) const;

  // The committed Embree scene and device (for benchmarks that call rtcIntersect1 directly).
  RTCScene handle() const;
  RTCDevice device() const;

  // The distance by which a ray leaving a surface at P is offset along the geometric normal to
  // clear the surface it starts on: relative to the magnitude of P's coordinates.
  static float rayOffset(const Imath::V3f& P);

 private:
  // The Hit of a ray whose closest hit Embree found (geometry, primitive, t, u, v).
  void finishHit(const Ray& ray, unsigned geomID, unsigned prim, float t, float u, float v, Hit& hit) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spectral
