#include "form_factor.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>

#include "polygon_clip.h"
#include "spectral/models/polygon_form_factor.h"
#include "visibility.h"

namespace spectral::radiosity {
namespace {

using V3d = Imath::V3d;

// Gauss–Legendre nodes and weights on [0, 1] (Newton on the Legendre recurrence).
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<size_t>(n), 0.0);
  w.assign(static_cast<size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p0 = 1.0, p1 = z;
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    x[static_cast<size_t>(i)] = 0.5 * (1.0 - z);
    w[static_cast<size_t>(i)] = 1.0 / ((1.0 - z * z) * dp * dp);  // 2/((1−z²)p'²) on [−1, 1], halved
  }
}

V3d d3(const Imath::V3f& v) { return {v.x, v.y, v.z}; }

double radicalInverse2(unsigned k) {
  double r = 0.0, f = 0.5;
  for (; k; k >>= 1, f *= 0.5)
    if (k & 1u) r += f;
  return r;
}

}  // namespace

bool nearFactor(const Element& receiver, const Element& source) {
  const float d = (receiver.centroid - source.centroid).length();
  return (receiver.diameter + source.diameter) >= 0.8f * d;
}

const std::vector<TrianglePoint>& triangleRule(int order) {
  static std::mutex m;
  static std::vector<std::vector<TrianglePoint>> cache;
  order = std::clamp(order, 1, 64);
  std::lock_guard<std::mutex> lock(m);
  if (cache.size() <= static_cast<size_t>(order)) cache.resize(static_cast<size_t>(order) + 1);
  auto& rule = cache[static_cast<size_t>(order)];
  if (rule.empty()) {
    std::vector<double> x, w;
    gaussLegendre(order, x, w);
    for (int a = 0; a < order; ++a)
      for (int b = 0; b < order; ++b) {
        const double s = x[static_cast<size_t>(a)], t = x[static_cast<size_t>(b)];
        // Duffy: u = s, v = t·(1 − s), Jacobian (1 − s); the triangle's measure is ½.
        rule.push_back({s, t * (1.0 - s), 2.0 * w[static_cast<size_t>(a)] * w[static_cast<size_t>(b)] * (1.0 - s)});
      }
  }
  return rule;
}

double triangleToPolygonFormFactor(const V3d r[3], const V3d& nr, const V3d* p, int count, int order) {
  double sum = 0.0;
  std::vector<V3d> clipped(static_cast<size_t>(2 * count + 2));
  for (const TrianglePoint& q : triangleRule(order)) {
    const V3d x = r[0] + q.u * (r[1] - r[0]) + q.v * (r[2] - r[0]);
    const int k = clipToHalfSpace(p, count, x, nr, clipped.data());
    if (k >= 3) sum += q.w * pointPolygonFormFactor(x, nr, clipped.data(), k);
  }
  return sum;
}

int quadratureOrder(const Element& receiver, const Element& source, int maxOrder) {
  const float d = (receiver.centroid - source.centroid).length();
  const float ratio = (receiver.diameter + source.diameter) / std::max(d, 1e-30f);
  const int order = ratio < 0.1f ? 1 : ratio < 0.2f ? 2 : ratio < 0.4f ? 3 : maxOrder;
  return std::clamp(order, 1, std::max(1, maxOrder));
}

bool facingPair(const ElementMesh& mesh, size_t j, int t, size_t i, int s, FacingPair& f) {
  const Element& R = mesh.elements[j];
  const Element& S = mesh.elements[i];
  f.nr = d3(R.normal) * (t == 0 ? 1.0 : -1.0);
  f.ns = d3(S.normal) * (s == 0 ? 1.0 : -1.0);
  for (int k = 0; k < 3; ++k) {
    f.src[k] = d3(mesh.positions[static_cast<size_t>(S.v[static_cast<size_t>(k)])]);
    f.rec[k] = d3(mesh.positions[static_cast<size_t>(R.v[static_cast<size_t>(k)])]);
  }
  f.eps = 1e-5 * (R.diameter + S.diameter);
  bool anyFront = false, anyAbove = false;
  for (int k = 0; k < 3; ++k) {
    anyFront |= f.ns.dot(f.rec[k] - f.src[0]) > f.eps;
    anyAbove |= f.nr.dot(f.src[k] - f.rec[0]) > f.eps;
  }
  return anyFront && anyAbove;
}

double elementFormFactor(const ElementMesh& mesh, size_t j, int t, size_t i, int s, const Visibility* vis,
                         const FormFactorOptions& opt) {
  if (i == j) return 0.0;
  const Element& R = mesh.elements[j];
  const Element& S = mesh.elements[i];
  // Quick rejection: the receiver wholly behind the source's side s, or the source wholly behind
  // the receiver's side t (facingPair).
  FacingPair fp;
  if (!facingPair(mesh, j, t, i, s, fp)) return 0.0;
  const V3d& nr = fp.nr;
  const V3d& ns = fp.ns;
  const V3d* src = fp.src;
  const V3d* rec = fp.rec;
  const double eps = fp.eps;

  // The visibility probe: when every segment between the receiver's and the source's corners and
  // centroids (4 × 4, the corners moved 1 % towards their centroid) is unblocked, nothing stands
  // between the two and the per-point rays are skipped (V = 1). Otherwise each point's rays decide.
  bool unoccluded = false;
  if (vis && opt.visibilityProbe) {
    const V3d rc = d3(R.centroid), sc = d3(S.centroid);
    const V3d rp[4] = {rc, rec[0] + 0.01 * (rc - rec[0]), rec[1] + 0.01 * (rc - rec[1]), rec[2] + 0.01 * (rc - rec[2])};
    const V3d sp[4] = {sc, src[0] + 0.01 * (sc - src[0]), src[1] + 0.01 * (sc - src[1]), src[2] + 0.01 * (sc - src[2])};
    unoccluded = true;
    for (int a = 0; a < 4 && unoccluded; ++a)
      for (int b = 0; b < 4 && unoccluded; ++b) {
        const V3d d = sp[b] - rp[a];
        const double len = d.length();
        if (!(len > 0.0)) continue;
        const Imath::V3f xf(static_cast<float>(rp[a].x), static_cast<float>(rp[a].y), static_cast<float>(rp[a].z));
        const Imath::V3f dir(static_cast<float>(d.x / len), static_cast<float>(d.y / len), static_cast<float>(d.z / len));
        unoccluded = vis->visible(xf, dir, static_cast<float>(len), static_cast<float>(1e-4 * len));
      }
  }

  const int order = quadratureOrder(R, S, opt.maxOrder);
  // Touching or overlapping neighbours (the order at its cap): the receiver is also cut into
  // m² sub-triangles, so that the d·log d behaviour at a shared edge is resolved.
  const int m = order >= opt.maxOrder && nearFactor(R, S) ? std::max(1, opt.nearSubdivision) : 1;
  const int rays = vis && !unoccluded ? std::max(1, opt.visibilityRays) : 0;
  const auto& rule = triangleRule(order);
  double sum = 0.0;
  V3d clipped[8];
  auto lattice = [&](int a, int b) {
    return rec[0] + (static_cast<double>(a) / m) * (rec[1] - rec[0]) + (static_cast<double>(b) / m) * (rec[2] - rec[0]);
  };
  for (int lb = 0; lb < m; ++lb)
    for (int la = 0; la + lb < m; ++la)
      for (int up = 0; up < 2; ++up) {
        if (up == 1 && la + lb >= m - 1) continue;
        const V3d t0 = up == 0 ? lattice(la, lb) : lattice(la + 1, lb);
        const V3d t1 = up == 0 ? lattice(la + 1, lb) : lattice(la + 1, lb + 1);
        const V3d t2 = lattice(la, lb + 1);
        const double subWeight = 1.0 / (static_cast<double>(m) * m);
        for (const TrianglePoint& q : rule) {
          const V3d x = t0 + q.u * (t1 - t0) + q.v * (t2 - t0);
          const double qw = q.w * subWeight;
          if (!(ns.dot(x - src[0]) > eps)) continue;
          const int k = clipToHalfSpace(src, 3, x, nr, clipped);
          if (k < 3) continue;
          double f = pointPolygonFormFactor(x, nr, clipped, k);
          if (!(f > 0.0)) continue;
          if (rays > 0) {
            int seen = 0, tried = 0;
            const Imath::V3f xf(static_cast<float>(x.x), static_cast<float>(x.y), static_cast<float>(x.z));
            for (int r = 0; r < rays; ++r) {
              double u, v;
              if (rays == 1) {
                u = v = 1.0 / 3.0;
              } else {
                const double r1 = (r + 0.5) / rays, r2 = radicalInverse2(static_cast<unsigned>(r) + 1u), sr = std::sqrt(r1);
                u = sr * (1.0 - r2);
                v = sr * r2;
              }
              const V3d y = src[0] + u * (src[1] - src[0]) + v * (src[2] - src[0]);
              const V3d d = y - x;
              if (!(nr.dot(d) > 0.0)) continue;  // behind the receiving point
              const double len = d.length();
              ++tried;
              const Imath::V3f dir(static_cast<float>(d.x / len), static_cast<float>(d.y / len), static_cast<float>(d.z / len));
              if (vis->visible(xf, dir, static_cast<float>(len), static_cast<float>(1e-4 * len))) ++seen;
            }
            if (tried == 0) {  // every sample behind x: one ray to the clipped part's centre
              V3d c(0.0);
              for (int m = 0; m < k; ++m) c += clipped[m];
              c /= k;
              const V3d d = c - x;
              const double len = d.length();
              tried = 1;
              const Imath::V3f dir(static_cast<float>(d.x / len), static_cast<float>(d.y / len), static_cast<float>(d.z / len));
              if (len > 0.0 && vis->visible(xf, dir, static_cast<float>(len), static_cast<float>(1e-4 * len))) seen = 1;
            }
            f *= static_cast<double>(seen) / tried;
          }
          sum += qw * f;
        }
      }
  return sum;
}

}  // namespace spectral::radiosity
