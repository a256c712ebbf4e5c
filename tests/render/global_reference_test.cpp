// Whitted and Hall on a two-sphere scene (a glass sphere with absorption and filters, an opaque
// sphere, a floor; a point light in front, one behind the glass, a directional light, ambient
// light) against a slow, plainly written evaluation of the same equations (spectral/models/README.md,
// "Whitted", "Hall") for a few rays: per wavelength, in double precision, with its own ray–sphere and
// ray–plane intersection, shadow tests, Fresnel formula, Snell refraction, Beer factor, filter
// factor and H' — no code of the integrators.
//
// What the two share by definition (the conventions, not code): the camera-side hit has depth 0
// and a reflected or refracted ray is traced while its depth ≤ max_depth (4 here); rays leave a
// surface offset by 10⁻⁴·max(1, |P|∞) along the normal (EmbreeScene::rayOffset), and segment
// lengths are measured from that origin; the glass is the only medium, the scene's space has
// n = 1. threshold 0 traces every branch of non-zero weight.
//
// Tolerance: relative 2·10⁻⁴ (+10⁻⁶ absolute). The renderer works in float: directions and
// points carry ~10⁻⁷ relative error, amplified along four bounces and by (N·H)^50 highlights
// (50·10⁻⁷·a few) to a few 10⁻⁵; the rays are chosen away from silhouettes, shadow edges and the
// critical angle, where the two could take different branches.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "global_test_util.h"

using namespace spectral;

namespace {

constexpr int kDepth = 4;

// ---- the scene, as data both sides read -------------------------------------------------
struct RefMaterial {
  Spectrum ka, kd, ks, kt, absorption, filterR, filterT;
  float m = 1, n = 1;
  bool glass = false;
};

const Spectrum kAbsorb = Spectrum::table({360, 600, 830}, {0.3f, 0.1f, 0.25f});
const Spectrum kFilterT = Spectrum::table({360, 830}, {0.9f, 0.7f});
const Spectrum kFilterR = Spectrum::constant(0.8f);

std::vector<RefMaterial> refMaterials(bool hall) {
  RefMaterial g;
  g.ka = Spectrum::constant(0.0f);
  g.kd = Spectrum::constant(0.05f);
  g.ks = Spectrum::constant(hall ? 1.0f : 0.15f);
  g.kt = Spectrum::constant(0.85f);
  g.absorption = kAbsorb;
  g.filterR = hall ? kFilterR : Spectrum::constant(1.0f);
  g.filterT = hall ? kFilterT : Spectrum::constant(1.0f);
  g.m = 50;
  g.n = 1.5f;
  g.glass = true;
  RefMaterial b;
  b.kd = Spectrum::table({360, 500, 650, 830}, {0.2f, 0.7f, 0.3f, 0.5f});
  b.ka = b.kd.scaled(0.3f);
  b.ks = Spectrum::constant(0.4f);
  b.kt = Spectrum::constant(0.0f);
  b.m = 30;
  b.n = 1.7f;
  RefMaterial f;
  f.kd = Spectrum::constant(0.6f);
  f.ka = Spectrum::constant(0.5f);
  f.ks = Spectrum::constant(0.1f);
  f.kt = Spectrum::constant(0.0f);
  f.m = 10;
  f.n = 1.4f;
  return {g, b, f};
}

struct V {
  double x = 0, y = 0, z = 0;
  V operator+(V o) const { return {x + o.x, y + o.y, z + o.z}; }
  V operator-(V o) const { return {x - o.x, y - o.y, z - o.z}; }
  V operator*(double s) const { return {x * s, y * s, z * s}; }
  V operator-() const { return {-x, -y, -z}; }
  double dot(V o) const { return x * o.x + y * o.y + z * o.z; }
  double len() const { return std::sqrt(dot(*this)); }
  V unit() const { return *this * (1.0 / len()); }
};
V toV(Imath::V3f v) { return {v.x, v.y, v.z}; }

const V kGlassC{-0.9, 1.0, 0.0}, kBallC{0.9, 0.8, 0.5};
constexpr double kGlassR = 0.8, kBallR = 0.8;
const V kLight1{2, 4, -3}, kLight2{-1.5, 2, 3};
const V kSunDir = V{-0.3, -1, 0.2}.unit();  // the directional light's travel direction
const Spectrum kI1 = Spectrum::table({360, 830}, {5.0f, 10.0f});
const Spectrum kI2 = Spectrum::constant(6.0f);
const Spectrum kSun = Spectrum::constant(0.8f);
const Spectrum kEa = Spectrum::constant(0.05f);
constexpr double kAtt[3] = {0.02, 0.05, 1.0};

Scene makeScene(bool hall) {
  Scene s = gt::baseScene();
  s.render.algorithm = hall ? GlobalAlgorithm::Hall : GlobalAlgorithm::Whitted;
  s.render.maxDepth = kDepth;
  for (const RefMaterial& r : refMaterials(hall)) {
    Material m = build::phong(r.kd, r.ks, r.m, r.glass ? "glass" : "opaque");
    m.ka = r.ka;
    m.ior = Ior::constant(r.n);
    m.hasIor = true;
    m.optics.setKt(r.kt);
    m.optics.absorption = r.glass ? r.absorption : Spectrum::constant(0.0f);
    if (r.glass) {
      m.optics.filterR = r.filterR;
      m.optics.filterT = r.filterT;
      m.optics.hallTransmission = HallTransmissionCoefficient::Kt;
    }
    build::addMaterial(s, m);
  }
  s.shapes.push_back(build::sphere({-0.9f, 1.0f, 0.0f}, 0.8f, 0));
  s.shapes.push_back(build::sphere({0.9f, 0.8f, 0.5f}, 0.8f, 1));
  s.shapes.push_back(build::plane({0, 0, 0}, {0, 1, 0}, 2));
  s.lights = {build::ambientLight(kEa), build::pointLight({2, 4, -3}, kI1, {0.02f, 0.05f, 1.0f}),
              build::pointLight({-1.5f, 2, 3}, kI2, {0.02f, 0.05f, 1.0f}), build::directionalLight({-0.3f, -1.0f, 0.2f}, kSun)};
  return s;
}

// ---- the reference -----------------------------------------------------------------------
struct RefHit {
  double t;
  int obj;  // 0 glass, 1 ball, 2 floor
};

std::optional<double> sphereT(V o, V d, V c, double r) {
  const V f = o - c;
  const double b = f.dot(d), cc = f.dot(f) - r * r, disc = b * b - cc;
  if (disc < 0) return std::nullopt;
  const double s = std::sqrt(disc);
  if (-b - s > 0) return -b - s;
  if (-b + s > 0) return -b + s;
  return std::nullopt;
}

std::optional<RefHit> intersect(V o, V d) {
  std::optional<RefHit> best;
  auto take = [&](std::optional<double> t, int obj) {
    if (t && (!best || *t < best->t)) best = RefHit{*t, obj};
  };
  take(sphereT(o, d, kGlassC, kGlassR), 0);
  take(sphereT(o, d, kBallC, kBallR), 1);
  if (std::fabs(d.y) > 0) {
    const double t = -o.y / d.y;
    if (t > 0) take(t, 2);
  }
  return best;
}

double offsetAt(V p) { return 1e-4 * std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z), 1.0}); }

using gt::fresnel;

struct Reference {
  bool hall;
  float lambda;
  std::vector<RefMaterial> mats;

  struct Out {
    double L = 0, dist = std::numeric_limits<double>::infinity();
  };

  // Radiance arriving at o from direction d (the segment's Beer factor applied), its length.
  Out trace(V o, V d, int depth, bool inGlass) const {
    Out out;
    const auto h = intersect(o, d);
    if (!h) return out;
    out.dist = h->t;
    const double beer = inGlass ? std::exp(-kAbsorb(lambda) * h->t) : 1.0;
    out.L = beer * shade(o + d * h->t, d, h->obj, depth, inGlass);
    return out;
  }

  bool blocked(V o, V d, double tmax) const {
    const auto h = intersect(o, d);
    return h && h->t < tmax;
  }

  double shade(V P, V d, int obj, int depth, bool inGlass) const {
    const RefMaterial& m = mats[obj];
    const V Ng = obj == 0 ? (P - kGlassC).unit() : obj == 1 ? (P - kBallC).unit() : V{0, 1, 0};
    const bool entering = Ng.dot(d) < 0;
    const V N = entering ? Ng : -Ng;
    const V A = -d;
    const double eps = offsetAt(P);
    // Indices: the glass is the only medium.
    const double nView = inGlass ? 1.5 : 1.0;
    const double nFar = m.glass ? (entering ? m.n : 1.0) : m.n;
    const double ka = m.ka(lambda), kd = m.kd(lambda), ks = m.ks(lambda), kt = m.kt(lambda);

    double L = ka * kEa(lambda);
    struct Lt {
      V L;
      double dist, factor, I;
    };
    std::vector<Lt> lights;
    for (const auto& [pos, I] : {std::pair{kLight1, &kI1}, std::pair{kLight2, &kI2}}) {
      const V to = pos - P;
      const double r = to.len();
      lights.push_back({to * (1 / r), r, 1.0 / (kAtt[0] * r * r + kAtt[1] * r + kAtt[2]), (*I)(lambda)});
    }
    lights.push_back({-kSunDir, std::numeric_limits<double>::infinity(), 1.0, kSun(lambda)});
    for (const Lt& l : lights) {
      const double cosT = N.dot(l.L);
      if (cosT > 0) {  // on the viewer's side
        if (blocked(P + N * eps, l.L, l.dist - 2 * eps)) continue;
        const V H = (l.L + A).unit();
        const double spec = std::pow(std::max(N.dot(H), 0.0), m.m);
        if (!hall) {
          L += l.factor * (kd * cosT + ks * spec) * l.I;
        } else {
          L += l.factor * (kd * cosT + ks * spec * fresnel(cosT, nView, nFar)) * l.I;
        }
      } else if (hall && m.glass && cosT < 0) {  // beyond the surface: Hall's L_trans,j
        if (blocked(P - N * eps, l.L, l.dist - 2 * eps)) continue;
        const V h = -(l.L * nFar + A * nView);
        const double c = std::fabs(h.unit().dot(N));
        const double Tf = 1 - fresnel(-cosT, nFar, nView);
        L += l.factor * kt * std::pow(c, m.m) * Tf * l.I;
      }
    }

    if (depth + 1 > kDepth) return L;
    // Refraction (glass): Snell with eta = n_view/n_far.
    bool tir = false;
    V T;
    if (m.glass) {
      const double eta = nView / nFar, cosI = N.dot(A);
      const double s2 = eta * eta * (1 - cosI * cosI);
      tir = s2 >= 1;
      if (!tir) T = (-A * eta + N * (eta * cosI - std::sqrt(1 - s2))).unit();
    }
    const V R = (N * (2 * N.dot(A)) - A).unit();
    const double Rf = fresnel(N.dot(A), nView, nFar);
    if (!hall) {
      double Lr = 0;
      if (ks > 0 || tir) Lr = trace(P + N * eps, R, depth + 1, inGlass).L;
      double Ltr = 0;
      if (m.glass && !tir) Ltr = trace(P - N * eps, T, depth + 1, !inGlass).L;
      L += ks * Lr + kt * (tir ? Lr : Ltr);
    } else {
      if (ks > 0) {
        const Out r = trace(P + N * eps, R, depth + 1, inGlass);
        const double Fr = inGlass ? m.filterR(lambda) : 1.0;
        if (r.L > 0) L += ks * Rf * std::pow(Fr, r.dist) * r.L;
      }
      if (m.glass && !tir) {
        const Out t = trace(P - N * eps, T, depth + 1, !inGlass);
        const double Ft = !inGlass ? m.filterT(lambda) : 1.0;  // the transmitted segment is inside
        if (t.L > 0) L += kt * (1 - Rf) * std::pow(Ft, t.dist) * t.L;
      }
    }
    return L;
  }
};

template <class Integ>
void compare(bool hall) {
  const Scene s = makeScene(hall);
  const EmbreeScene geo(s);
  const Integ integ(s, geo);
  const auto w = SampledWavelengths<8>::even(0.5f);
  const V eye{0, 1, -6};
  // Targets: through the glass (centre, off centre: refraction, internal reflection, the
  // transmitted highlight of the light behind it), the opaque sphere, the floor (direct, seen
  // in reflections, in the glass's shadow).
  const std::vector<V> targets{{-0.9, 1.0, 0.0}, {-0.55, 1.35, 0.0}, {-1.2, 0.7, 0.0}, {0.9, 0.8, 0.5},
                               {1.25, 1.15, 0.3}, {0.0, 0.0, -1.0}, {-0.3, 0.0, 1.8}, {1.6, 0.0, -1.2}};
  int bright = 0;
  for (const V& target : targets) {
    const V d = (target - eye).unit();
    RayCounters rc;
    const auto L = gt::li<8>(integ, gt::ray({0, 1, -6}, {static_cast<float>(d.x), static_cast<float>(d.y),
                                                         static_cast<float>(d.z)}),
                             w, &rc);
    for (int i = 0; i < 8; ++i) {
      const Reference ref{hall, w.lambda[i], refMaterials(hall)};
      // The reference takes the float ray the integrator got (its unit direction in float).
      const Imath::V3f df = Imath::V3f(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z)).normalized();
      const double expected = ref.trace(eye, toV(df), 0, false).L;
      EXPECT_NEAR(L[i], expected, 2e-4 * expected + 1e-6)
          << (hall ? "Hall" : "Whitted") << ", target (" << target.x << ", " << target.y << ", " << target.z << "), λ "
          << w.lambda[i];
      if (expected > 0.05) ++bright;
    }
  }
  EXPECT_GT(bright, 40);  // the comparison is not between dark pixels
}

}  // namespace

TEST(GlobalReference, WhittedMatchesAPlainEvaluationOfItsEquations) { compare<WhittedIntegrator<8>>(false); }

TEST(GlobalReference, HallMatchesAPlainEvaluationOfItsEquations) { compare<HallIntegrator<8>>(true); }
