#include "spectral/render/embree_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/support/scene_builder.h"

using namespace spectral;

namespace {
Scene withMaterial() {
  Scene s;
  s.materials.push_back(Material{});
  return s;
}
Shape sphere(Imath::V3f c, float r, std::string name = "sphere") { return build::sphere(c, r, 0, std::move(name)); }
Ray ray(Imath::V3f o, Imath::V3f d) {
  Ray r;
  r.origin = o;
  r.dir = d.normalized();
  return r;
}
}  // namespace

TEST(EmbreeScene, SphereHitFromOutsideAndInside) {
  Scene s = withMaterial();
  s.shapes.push_back(sphere({0, 0, 0}, 1));
  const EmbreeScene es(s);
  Hit h;
  ASSERT_TRUE(es.intersect(ray({0, 0, -5}, {0, 0, 1}), h));
  EXPECT_FLOAT_EQ(h.t, 4.0f);
  EXPECT_EQ(h.P, Imath::V3f(0, 0, -1));
  EXPECT_EQ(h.Ng, Imath::V3f(0, 0, -1));
  EXPECT_EQ(h.shape, 0);
  // From the centre the far side is at t = r, normal still outward.
  ASSERT_TRUE(es.intersect(ray({0, 0, 0}, {1, 0, 0}), h));
  EXPECT_FLOAT_EQ(h.t, 1.0f);
  EXPECT_EQ(h.Ng, Imath::V3f(1, 0, 0));
  EXPECT_FALSE(es.intersect(ray({0, 2, -5}, {0, 0, 1}), h));
}

TEST(EmbreeScene, SmallDistantSphereIsHitPrecisely) {
  // r = 1e-3 at 1e4: the naive float discriminant (b² − c with b² ≈ 1e8) has nothing left;
  // double precision with the stable form gives t = 1e4 − 1e-3 to float accuracy.
  Scene s = withMaterial();
  s.shapes.push_back(sphere({0, 0, 1e4f}, 1e-3f));
  const EmbreeScene es(s);
  Hit h;
  ASSERT_TRUE(es.intersect(ray({0, 0, 0}, {0, 0, 1}), h));
  EXPECT_NEAR(h.t, 1e4f - 1e-3f, 1e-3f);  // one float ulp at 1e4 is 1e-3
  EXPECT_NEAR(h.Ng.z, -1.0f, 1e-6);
  // A ray passing at 0.9 r hits, one at 1.1 r misses.
  EXPECT_TRUE(es.intersect(ray({0.9e-3f, 0, 0}, {0, 0, 1}), h));
  EXPECT_FALSE(es.intersect(ray({1.1e-3f, 0, 0}, {0, 0, 1}), h));
}

TEST(EmbreeScene, HitPointLiesOnTheSphere) {
  Scene s = withMaterial();
  s.shapes.push_back(sphere({0.3f, -0.2f, 7.0f}, 2.5f));
  const EmbreeScene es(s);
  for (int i = 0; i < 50; ++i) {
    const float a = 0.006f * i - 0.15f;  // within the 14.5° the sphere subtends
    Hit h;
    ASSERT_TRUE(es.intersect(ray({0, 0, -3}, {a, 0.5f * a, 1}), h));
    // |P − c| = r to float precision (relative 1e-6 covers a few ulps).
    EXPECT_NEAR((h.P - Imath::V3f(0.3f, -0.2f, 7.0f)).length(), 2.5f, 2.5e-6f);
  }
}

TEST(EmbreeScene, PlaneHitsNearAndFarAndMissesWhenParallel) {
  Scene s = withMaterial();
  s.shapes.push_back(build::plane({0, -1, 0}, {0, 2, 0}, 0));  // the normal normalised by the scene
  const EmbreeScene es(s);
  Hit h;
  ASSERT_TRUE(es.intersect(ray({0, 1, 0}, {0, -1, 0}), h));
  EXPECT_FLOAT_EQ(h.t, 2.0f);
  EXPECT_EQ(h.Ng, Imath::V3f(0, 1, 0));
  EXPECT_EQ(h.P.y, -1.0f);
  // Grazing: hit 1e4 away, the point projected exactly onto the plane.
  ASSERT_TRUE(es.intersect(ray({0, 0, 0}, {1e4f, -1, 0}), h));
  EXPECT_EQ(h.P.y, -1.0f);
  EXPECT_NEAR(h.P.x, 1e4f, 1e-2f);
  EXPECT_FALSE(es.intersect(ray({0, 0, 0}, {1, 0, 0}), h));
  EXPECT_FALSE(es.intersect(ray({0, 0, 0}, {0, 1, 0}), h));
}

TEST(EmbreeScene, TiltedPlane) {
  Scene s = withMaterial();
  s.shapes.push_back(build::plane({0, 0, 5}, {0, 1, -1}, 0));
  const EmbreeScene es(s);
  Hit h;
  ASSERT_TRUE(es.intersect(ray({0, 0, 0}, {0, 0, 1}), h));
  EXPECT_NEAR(h.t, 5.0f, 1e-5);
  EXPECT_NEAR(h.Ng.y, std::sqrt(0.5f), 1e-6);
}

TEST(EmbreeScene, QuadInsideOutsideAndNormal) {
  Scene s = withMaterial();
  s.shapes.push_back(build::quad({-1, -1, 2}, {2, 0, 0}, {0, 2, 0}, 0));
  const EmbreeScene es(s);
  Hit h;
  ASSERT_TRUE(es.intersect(ray({0.5f, 0.5f, 0}, {0, 0, 1}), h));
  EXPECT_FLOAT_EQ(h.t, 2.0f);
  EXPECT_EQ(h.Ng, Imath::V3f(0, 0, 1));  // edge1 × edge2 = x × y
  EXPECT_FALSE(es.intersect(ray({1.5f, 0.5f, 0}, {0, 0, 1}), h));
}

TEST(EmbreeScene, MeshWithVertexNormals) {
  Scene s = withMaterial();
  Shape m;
  m.type = ShapeType::Mesh;
  m.positions = {{0, 0, 3}, {0, 1, 3}, {1, 0, 3}};  // winding gives −z
  m.normals = {{0, 0, 1}, {0, 1, 1}, {1, 0, 1}};   // towards +z: Ng follows them
  for (auto& n : m.normals) n.normalize();
  m.triangles = {{0, 1, 2}};
  s.shapes.push_back(sphere({0, 0, -50}, 1));  // another shape first: shape indices must hold
  s.shapes.push_back(m);
  const EmbreeScene es(s);
  Hit h;
  ASSERT_TRUE(es.intersect(ray({0.25f, 0.25f, 0}, {0, 0, 1}), h));
  EXPECT_EQ(h.shape, 1);
  EXPECT_FLOAT_EQ(h.t, 3.0f);
  EXPECT_NEAR(h.Ng.z, 1.0f, 1e-6);
  // Barycentrics: P = w·p0 + u·p1 + v·p2 → u = 0.25 (y), v = 0.25 (x).
  EXPECT_NEAR(h.u, 0.25f, 1e-5);
  EXPECT_NEAR(h.v, 0.25f, 1e-5);
  Imath::V3f expect = 0.5f * m.normals[0] + 0.25f * m.normals[1] + 0.25f * m.normals[2];
  expect.normalize();
  EXPECT_NEAR(h.Ns.dot(expect), 1.0f, 1e-6);
}

TEST(EmbreeScene, OccludedRespectsTheSegment) {
  Scene s = withMaterial();
  s.shapes.push_back(sphere({0, 0, 5}, 1));
  const EmbreeScene es(s);
  Ray r = ray({0, 0, 0}, {0, 0, 1});
  EXPECT_TRUE(es.occluded(r));
  r.tmax = 3.9f;  // stops short of the sphere
  EXPECT_FALSE(es.occluded(r));
  r.tmax = 100;
  r.tmin = 6.1f;  // starts beyond it
  EXPECT_FALSE(es.occluded(r));
}

TEST(EmbreeScene, EmptySceneMissesEverything) {
  const EmbreeScene es(withMaterial());
  Hit h;
  EXPECT_FALSE(es.intersect(ray({0, 0, 0}, {0, 0, 1}), h));
  EXPECT_FALSE(es.occluded(ray({0, 0, 0}, {0, 0, 1})));
}

TEST(EmbreeScene, DegenerateShapesAreNamedInTheError) {
  Scene s = withMaterial();
  s.path = "bad.json";
  s.shapes.push_back(sphere({0, 0, 0}, 0, "objects[0]"));
  try {
    EmbreeScene es(s);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: objects[0]: sphere radius"), std::string::npos) << e.what();
  }
  Scene t = withMaterial();
  Shape m;
  m.type = ShapeType::Mesh;
  m.name = "tri";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 3}};
  t.shapes.push_back(m);
  EXPECT_THROW(EmbreeScene{t}, std::invalid_argument);
  Scene u = withMaterial();
  u.shapes.push_back(build::quad({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, 0));  // edges parallel
  EXPECT_THROW(EmbreeScene{u}, std::invalid_argument);
}

namespace {
// One shape of each kind: sphere, plane, quad, box mesh (shape indices 0 … 3).
Scene everyKindOfShape() {
  Scene s = withMaterial();
  s.shapes.push_back(sphere({0, 0, 0}, 1));
  s.shapes.push_back(build::plane({0, -1.5f, 0}, {0, 1, 0}, 0));
  s.shapes.push_back(build::quad({1.5f, -1, -1}, {0, 2, 0}, {0, 0, 2}, 0));
  s.shapes.push_back(build::box({-3, -1, -1}, {-2, 1, 1}, 0));
  return s;
}
}  // namespace

// intersectPacket against intersect, ray by ray, on every kind of shape (sphere and plane: user
// geometry, the same double-precision code per ray, so the same hit exactly; quad and box mesh:
// Embree's packet kernels, within 1e-5 of t and of the barycentrics, float rounding of the
// same formulas), in packets of 1 to kRayPacket rays, with misses among them.
TEST(EmbreeScene, PacketFindsWhatSingleRaysFind) {
  const Scene s = everyKindOfShape();
  const EmbreeScene es(s);
  std::vector<Ray> rays;
  for (int i = 0; i < 61; ++i) {  // a fan from (0, 0.5, -6): hits of every shape, misses above
    const float a = -0.9f + 0.03f * static_cast<float>(i);
    rays.push_back(ray({0, 0.5f, -6}, {std::sin(a), 0.35f - 0.02f * static_cast<float>(i % 7) * 4.0f, std::cos(a)}));
  }
  int kinds[4] = {}, misses = 0;
  for (int count = 1; count <= kRayPacket; ++count)
    for (size_t start = 0; start + static_cast<size_t>(count) <= rays.size(); start += static_cast<size_t>(count)) {
      Hit hits[kRayPacket];
      bool found[kRayPacket];
      es.intersectPacket(&rays[start], count, hits, found);
      for (int k = 0; k < count; ++k) {
        Hit h;
        const bool f = es.intersect(rays[start + static_cast<size_t>(k)], h);
        ASSERT_EQ(found[k], f) << start + static_cast<size_t>(k);
        if (!f) {
          ++misses;
          continue;
        }
        const Hit& p = hits[k];
        ASSERT_EQ(p.shape, h.shape);
        ++kinds[h.shape];
        EXPECT_EQ(p.prim, h.prim);
        if (h.shape <= 1) {
          EXPECT_EQ(p.t, h.t);
          EXPECT_EQ(p.P, h.P);
          EXPECT_EQ(p.Ng, h.Ng);
        } else {
          EXPECT_NEAR(p.t, h.t, 1e-5f * h.t);
          EXPECT_NEAR(p.u, h.u, 1e-5f);
          EXPECT_NEAR(p.v, h.v, 1e-5f);
          EXPECT_NEAR(p.Ng.dot(h.Ng), 1.0f, 1e-6f);
        }
      }
    }
  for (int k = 0; k < 4; ++k) EXPECT_GT(kinds[k], 0) << "shape " << k << " never hit";
  EXPECT_GT(misses, 0);
}

// occludedPacket against occluded, ray by ray, on every kind of shape, in packets of 1 to kRayPacket segments
// from points on a circle through the shapes (blocked) or ending before them (clear).
TEST(EmbreeScene, PacketOccludesAsSingleRays) {
  const Scene s = everyKindOfShape();
  const EmbreeScene es(s);
  std::vector<Ray> rays;
  for (int i = 0; i < 53; ++i) {
    const float a = 0.12f * static_cast<float>(i);
    const Imath::V3f from(6.0f * std::cos(a), 0.3f * static_cast<float>(i % 5) - 0.4f, 6.0f * std::sin(a));
    const Imath::V3f to(-from.x * (0.5f + 0.1f * static_cast<float>(i % 3)), 0.8f - 0.5f * static_cast<float>(i % 4), -from.z);
    Ray r;
    r.origin = from;
    r.dir = (to - from).normalized();
    r.tmin = 0.0f;
    r.tmax = (to - from).length() * (i % 2 ? 0.3f : 1.0f);  // the short ones end before every shape
    rays.push_back(r);
  }
  int blocked = 0, clear = 0;
  for (int count = 1; count <= kRayPacket; ++count)
    for (size_t start = 0; start + static_cast<size_t>(count) <= rays.size(); start += static_cast<size_t>(count)) {
      bool packet[kRayPacket];
      es.occludedPacket(&rays[start], count, packet);
      for (int k = 0; k < count; ++k) {
        const bool single = es.occluded(rays[start + static_cast<size_t>(k)]);
        ASSERT_EQ(packet[k], single) << start + static_cast<size_t>(k);
        (single ? blocked : clear) += 1;
      }
    }
  EXPECT_GT(blocked, 0);
  EXPECT_GT(clear, 0);
}
