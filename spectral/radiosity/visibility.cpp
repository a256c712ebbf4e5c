#include "visibility.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace spectral::radiosity {

struct Visibility::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

Visibility::Visibility(const ElementMesh& mesh) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) throw std::runtime_error(fmt::format("radiosity: Embree device: error {}", static_cast<int>(rtcGetDeviceError(nullptr))));
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  size_t count = 0;
  for (const Element& e : mesh.elements) count += e.occluder ? 1 : 0;
  if (count > 0) {
    RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      vb[3 * i] = mesh.positions[i].x;
      vb[3 * i + 1] = mesh.positions[i].y;
      vb[3 * i + 2] = mesh.positions[i].z;
    }
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), count));
    size_t k = 0;
    for (const Element& e : mesh.elements)
      if (e.occluder) {
        for (int c = 0; c < 3; ++c) ib[3 * k + static_cast<size_t>(c)] = static_cast<unsigned>(e.v[static_cast<size_t>(c)]);
        ++k;
      }
    rtcCommitGeometry(g);
    rtcAttachGeometry(impl_->scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(impl_->scene);
}

Visibility::~Visibility() = default;

bool Visibility::visible(const Imath::V3f& a, const Imath::V3f& dir, float length, float eps) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r{};
  r.org_x = a.x, r.org_y = a.y, r.org_z = a.z;
  r.dir_x = dir.x, r.dir_y = dir.y, r.dir_z = dir.z;
  r.tnear = eps;
  r.tfar = std::isinf(length) ? std::numeric_limits<float>::infinity() : length - eps;
  r.mask = 0xFFFFFFFFu;
  r.flags = 0;
  if (!(r.tfar > r.tnear)) return true;
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar >= 0.0f;  // Embree sets tfar to −∞ on a hit
}

}  // namespace spectral::radiosity
