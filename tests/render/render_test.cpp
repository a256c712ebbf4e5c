// The renderer as a whole: determinism across threads, shadow rays, finite output, options.
#include "spectral/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "spectral/render/embree_scene.h"
#include "spectral/render/local_integrator.h"
#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {

// The example scene (build::sphereOnPlane): a Phong sphere on a diffuse plane, ambient
// light and a warm point light.
Scene exampleScene(int w = 64, int h = 48) { return build::sphereOnPlane(w, h, 1.0f / 100.0f); }

RenderOptions noisyOptions(int threads) {
  RenderOptions o;
  o.wavelengths = 8;
  o.spp = 4;
  o.seed = 42;
  o.threads = threads;
  o.sampling = WavelengthSampling::Visible;
  o.pixelSampling = PixelSampling::Jitter;
  o.progress = false;
  return o;
}

bool sameImage(const Film& a, const Film& b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.pixelXyz(x, y) != b.pixelXyz(x, y)) return false;
  return true;
}

}  // namespace

TEST(Render, SameSeedSameImageWithOneAndTwoThreads) {
  const Scene s = exampleScene();
  Renderer one(s, noisyOptions(1));
  Renderer two(s, noisyOptions(2));
  const Film a = one.render();
  const Film b = two.render();
  EXPECT_EQ(one.stats().threads, 1);
  EXPECT_EQ(two.stats().threads, 2);
  EXPECT_TRUE(sameImage(a, b));  // bit for bit
  // Other tile sizes (another split of the work) give the same image too.
  RenderOptions o = noisyOptions(2);
  o.tileSize = 7;
  EXPECT_TRUE(sameImage(a, Renderer(s, o).render()));
  // ... and the comparison can fail: another seed changes the noise.
  o.seed = 43;
  EXPECT_FALSE(sameImage(a, Renderer(s, o).render()));
}

TEST(Render, PointInShadowGetsOnlyAmbient) {
  // Sphere of radius 1 resting on the plane y = 0, light straight above it. The plane point
  // (0.3, 0, 0) is under the sphere: the segment to the light crosses it at y = 1 at x = 0.24.
  // The point (3, 0, 0) sees the light (the segment passes 2.06 from the centre).
  Scene s = exampleScene();
  s.lights[0].intensity = Spectrum::constant(0.2f);  // E_a
  s.lights[1] = build::pointLight({0, 5, 0}, Spectrum::constant(2.0f));
  s.materials[1].ka = Spectrum::constant(0.5f);
  s.materials[1].kd = Spectrum::constant(0.8f);
  const EmbreeScene geo(s);
  const LocalIntegrator<8> integ(s, geo);
  const auto w = SampledWavelengths<8>::sampleVisible(0.3f);
  Sampler smp(1, 0, 0, 0);
  // Rays from the side, below the sphere (they miss it: checked by the hit's shape).
  auto shadeAt = [&](Imath::V3f target, RayCounters& rc) {
    Ray r;
    r.origin = {4, 0.5f, 0};
    r.dir = (target - r.origin).normalized();
    Hit h;
    EXPECT_TRUE(geo.intersect(r, h));
    EXPECT_EQ(h.shape, 1);
    return integ.Li(r, w, smp, rc);
  };
  RayCounters rc;
  const auto shadowed = shadeAt({0.3f, 0, 0}, rc);
  EXPECT_EQ(rc.shadow, 1u);  // the light was tested, and found blocked
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(shadowed[i], 0.5f * 0.2f);  // k_a·E_a only

  const auto lit = shadeAt({3, 0, 0}, rc);
  const float cosTheta = 5.0f / std::sqrt(34.0f);  // N = +y, L ∝ (−3, 5, 0)
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(lit[i], 0.1f + 0.8f * cosTheta * 2.0f, 1e-5f);
}

TEST(Render, LightBehindTheSurfaceCastsNoShadowRay) {
  Scene s = exampleScene();
  s.lights[1].as<PointLight>()->position = {0, -3, 0};  // below the floor
  const EmbreeScene geo(s);
  const LocalIntegrator<4> integ(s, geo);
  Ray r;
  r.origin = {0, 1, -5};
  r.dir = Imath::V3f(0, -1, 1.5f).normalized();
  RayCounters rc;
  Sampler smp(1, 0, 0, 0);
  const auto L = integ.Li(r, SampledWavelengths<4>::sampleUniform(0.1f), smp, rc);
  EXPECT_EQ(rc.shadow, 0u);
  EXPECT_FLOAT_EQ(L[0], 0.8f * 0.05f);
}

TEST(Render, NoNanOrInfAnywhere) {
  // Awkward cases in one scene: the camera inside a sphere looking out, a light exactly on the
  // floor, an attenuation that is zero at r = 0 (division by zero), tiny and huge exponents.
  Scene s = exampleScene(48, 36);
  s.camera.position = {0, 1, -0.5f};  // inside the unit sphere at (0, 1, 0)
  s.camera.lookAt = {0, 0.5f, 3};
  s.materials[0].m = 1e4f;
  Material tiny = s.materials[0];
  tiny.m = 1e-3f;
  s.materials.push_back(tiny);
  s.shapes.push_back(build::sphere({1.5f, 0.5f, 3}, 0.5f, 2));
  s.lights.push_back(build::pointLight({0.5f, 0, 2}, Spectrum::constant(1), {1, 0, 0}));  // 1/r²
  s.lights.push_back(build::directionalLight({0.3f, -1, 0.2f}, Spectrum::constant(0.5f)));
  for (int n : {4, 8, 16})
    for (auto mode : {WavelengthSampling::Visible, WavelengthSampling::Uniform, WavelengthSampling::Even}) {
      RenderOptions o = noisyOptions(2);
      o.wavelengths = n;
      o.sampling = mode;
      o.spp = 2;
      for (const Scene& sc : {s, exampleScene(48, 36)}) {
        const Film f = Renderer(sc, o).render();
        for (int y = 0; y < f.height(); ++y)
          for (int x = 0; x < f.width(); ++x) {
            const Imath::V3d v = f.pixelXyz(x, y);
            ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << x << "," << y;
            ASSERT_GE(v.y, 0.0) << x << "," << y;  // Y of non-negative radiance
          }
      }
    }
}

TEST(Render, WavelengthCountChangesOnlyTheNoise) {
  // With the even mode at the pixel centre, N = 4 × 4 spp and N = 16 × 1 spp use the same 16
  // wavelengths per pixel: the images agree to float rounding.
  const Scene s = exampleScene(32, 24);
  RenderOptions a = noisyOptions(2);
  a.sampling = WavelengthSampling::Even;
  a.pixelSampling = PixelSampling::Center;
  a.wavelengths = 4;
  a.spp = 4;
  RenderOptions b = a;
  b.wavelengths = 16;
  b.spp = 1;
  const Film fa = Renderer(s, a).render(), fb = Renderer(s, b).render();
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x)
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(fa.pixelXyz(x, y)[k], fb.pixelXyz(x, y)[k], 1e-5 * (1 + fb.pixelXyz(x, y)[k]));  // float sums
}

TEST(Render, CountsEveryCameraRay) {
  const Scene s = exampleScene(20, 10);
  RenderOptions o = noisyOptions(2);
  o.spp = 3;
  Renderer r(s, o);
  r.render();
  EXPECT_EQ(r.stats().rays.camera, 20u * 10u * 3u);
  EXPECT_GT(r.stats().rays.shadow, 0u);
}

TEST(Render, RejectsBadOptionsAndUnsupportedModels) {
  const Scene s = exampleScene();
  RenderOptions o;
  o.progress = false;
  o.wavelengths = 5;
  EXPECT_THROW(Renderer(s, o), std::invalid_argument);
  o.wavelengths = 8;
  o.spp = 0;
  EXPECT_THROW(Renderer(s, o), std::invalid_argument);
  o.spp = 1;
  // Every local model is evaluated: none is rejected.
  for (const LocalModel& m : {LocalModel{LambertModel{}}, LocalModel{PhongModel{}}, LocalModel{BlinnPhongModel{}},
                              LocalModel{BlinnModel{}}, LocalModel{OpenGLModel{}}}) {
    Scene t = exampleScene();
    t.materials[0].model = m;
    t.materials[0].ior = Ior::constant(1.5);
    t.materials[0].hasIor = true;
    EXPECT_NO_THROW(Renderer(t, o));
  }
}

// LiFrom (integrator.h): the local integrator handed the closest hit gives what Li gives by
// tracing it, bit for bit, on the sphere, the floor and a miss; the counters agree too.
TEST(Render, LocalIntegratorHandedTheHitGivesLi) {
  Scene s = exampleScene();
  s.lights[1] = build::pointLight({1, 5, -2}, Spectrum::blackbody(3200).scaled(1e-5f));
  const EmbreeScene geo(s);
  const LocalIntegrator<8> integ(s, geo);
  const auto w = SampledWavelengths<8>::sampleVisible(0.61f);
  int hits = 0, misses = 0;
  for (const Imath::V3f& d : {Imath::V3f(0, -0.2f, 1), Imath::V3f(0.4f, -0.8f, 1), Imath::V3f(0, 1, 1)}) {
    Ray r;
    r.origin = {0, 1, -5};
    r.dir = d.normalized();
    Hit h;
    const bool hit = geo.intersect(r, h);
    (hit ? hits : misses) += 1;
    Sampler a(3, 1, 2, 0), b(3, 1, 2, 0);
    RayCounters ca, cb;
    const auto traced = integ.Li(r, w, a, ca);
    const auto handed = integ.LiFrom(r, hit ? &h : nullptr, w, b, cb);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(traced[i], handed[i]) << i;
    EXPECT_EQ(ca.shadow, cb.shadow);
    EXPECT_EQ(ca.shadingPoints, cb.shadingPoints);
  }
  EXPECT_EQ(misses, 1);
  EXPECT_EQ(hits, 2);
}

// LiFromPacket (integrator.h): the local integrator shading up to kRayPacket camera samples with their
// shadow rays traced together (ShadowPacket) gives what LiFrom gives for each, to the rounding
// of a sum's order (a few ulps: relative 1e-6), and counts the same work. The scene has a point
// in the sphere's shadow, misses, fog, an OpenGL material with a light's unshadowed ambient
// part, and a 4 × 4-sample area light, so one point alone fills a packet before it is shaded.
TEST(Render, LocalIntegratorPacketGivesLiFromEach) {
  Scene s = exampleScene();
  s.lights[1] = build::pointLight({1, 5, -2}, Spectrum::blackbody(3200).scaled(1e-5f));
  s.lights[1].opengl.ambient = Spectrum::constant(0.02f);
  s.lights.push_back(build::quadAreaLight({-2, 4, -2}, {1, 0, 0}, {0, 0, 1}, Spectrum::constant(3.0f), 16));
  s.lights.push_back(build::pointLight({-3, 2, -4}, Spectrum::constant(2.0f)));
  s.materials.push_back(build::material("gl", OpenGLModel{}, Spectrum::constant(0.5f), Spectrum::constant(0.3f), 20));
  s.shapes.push_back(build::sphere({1.6f, 0.4f, -0.5f}, 0.4f, static_cast<int>(s.materials.size()) - 1));
  Fog f;
  f.color = Spectrum::constant(0.1f);
  f.nearDistance = 2.0f;
  f.farDistance = 20.0f;
  s.fog = f;
  const EmbreeScene geo(s);
  const LocalIntegrator<8> integ(s, geo);
  std::vector<Ray> rays;
  for (int i = 0; i < 37; ++i) {  // a fan over sphere, OpenGL sphere, floor (lit and in shadow) and sky
    Ray r;
    r.origin = {0, 1, -5};
    r.dir = Imath::V3f(-0.5f + 0.05f * static_cast<float>(i), -0.45f + 0.06f * static_cast<float>(i % 11), 1).normalized();
    rays.push_back(r);
  }
  int misses = 0, inShadow = 0;
  for (int count = 1; count <= kRayPacket; ++count)
    for (size_t start = 0; start + static_cast<size_t>(count) <= rays.size(); start += static_cast<size_t>(count)) {
      Hit hits[kRayPacket];
      bool found[kRayPacket];
      SampledWavelengths<8> w[kRayPacket];
      std::vector<Sampler> a, b;
      PacketSample<8> packet[kRayPacket];
      for (int k = 0; k < count; ++k) {
        const auto i = static_cast<std::uint32_t>(start) + static_cast<std::uint32_t>(k);
        found[k] = geo.intersect(rays[start + static_cast<size_t>(k)], hits[k]);
        w[k] = SampledWavelengths<8>::sampleVisible(0.13f * static_cast<float>(i % 7));
        a.emplace_back(3, i, 1, 0);
        b.emplace_back(3, i, 1, 0);
      }
      for (int k = 0; k < count; ++k)
        packet[k] = {&rays[start + static_cast<size_t>(k)], found[k] ? &hits[k] : nullptr, &w[k], &b[static_cast<size_t>(k)]};
      RayCounters ca, cb;
      SampledSpectrum<8> out[kRayPacket];
      integ.LiFromPacket(packet, count, out, cb);
      for (int k = 0; k < count; ++k) {
        const Ray& r = rays[start + static_cast<size_t>(k)];
        const auto each = integ.LiFrom(r, found[k] ? &hits[k] : nullptr, w[k], a[static_cast<size_t>(k)], ca);
        if (count == 1 && !found[k]) ++misses;
        if (count == 1 && found[k]) {  // the point light hidden from this point?
          const Imath::V3f P = hits[k].P + 1e-3f * hits[k].Ng.dot(r.dir) * -hits[k].Ng / std::fabs(hits[k].Ng.dot(r.dir));
          Ray shadow;
          shadow.origin = P;
          shadow.dir = (Imath::V3f(1, 5, -2) - P).normalized();
          shadow.tmin = 0.0f;
          shadow.tmax = (Imath::V3f(1, 5, -2) - P).length();
          inShadow += geo.occluded(shadow);
        }
        for (int i = 0; i < 8; ++i) EXPECT_NEAR(out[k][i], each[i], 1e-6f * std::max(1.0f, std::fabs(each[i]))) << start + k;
      }
      EXPECT_EQ(ca.shadow, cb.shadow);
      EXPECT_EQ(ca.shadowSkipped, cb.shadowSkipped);
      EXPECT_EQ(ca.shadingPoints, cb.shadingPoints);
      EXPECT_EQ(ca.fogBlends, cb.fogBlends);
    }
  EXPECT_GT(misses, 0);
  EXPECT_GT(inShadow, 0);
}
