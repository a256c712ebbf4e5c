#include "hierarchical.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "polygon_clip.h"
#include "spectral/core/elapsed.h"
#include "spectral/models/polygon_form_factor.h"
#include "visibility.h"

namespace spectral::radiosity {
namespace {

using Clock = std::chrono::steady_clock;
using Imath::V3d;
using Imath::V3f;
V3d d3(const V3f& v) { return {v.x, v.y, v.z}; }

// The quadtrees: every node an element of `nodes` (roots first), children at the edge midpoints.
class Tree {
 public:
  Tree(const ElementMesh& roots, float finest) : nodes(roots), finest_(finest) {
    child.assign(roots.elements.size(), {-1, -1, -1, -1});
  }
  bool leaf(size_t n) const { return child[n][0] < 0; }
  // The finest elements are those of the uniform mesh at h (elements.h): a quad's cells of edge
  // h, two triangles of area h²/2 each; so a node splits while its area is above h²/2.
  bool canSplit(size_t n) const { return nodes.elements[n].area > 0.5f * finest_ * finest_ * 1.001f; }
  size_t size() const { return nodes.elements.size(); }

  // Splits node n into four (no-op when it has children already).
  void split(size_t n) {
    if (!leaf(n)) return;
    const Element p = nodes.elements[n];  // a copy: push_back below may move the elements
    const BinSpectrum rho = nodes.rho[n];
    const std::array<BinSpectrum, 2> emit = nodes.emit[n];
    const int a = p.v[0], b = p.v[1], c = p.v[2];
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    const std::array<std::array<int, 3>, 4> tris{{{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}}};
    for (int k = 0; k < 4; ++k) {
      Element e = p;
      e.v = tris[static_cast<size_t>(k)];
      const V3f& x = nodes.positions[static_cast<size_t>(e.v[0])];
      const V3f& y = nodes.positions[static_cast<size_t>(e.v[1])];
      const V3f& z = nodes.positions[static_cast<size_t>(e.v[2])];
      e.centroid = (x + y + z) / 3.0f;
      e.area = p.area * 0.25f;
      e.diameter = std::max({(y - x).length(), (z - y).length(), (x - z).length()});
      child[n][static_cast<size_t>(k)] = static_cast<int>(nodes.elements.size());
      nodes.elements.push_back(e);
      nodes.rho.push_back(rho);
      nodes.emit.push_back(emit);
      child.push_back({-1, -1, -1, -1});
    }
  }

  ElementMesh nodes;
  std::vector<std::array<int, 4>> child;

 private:
  int midpoint(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
    const std::uint64_t key = lo << 32 | hi;
    const auto it = midpoints_.find(key);
    if (it != midpoints_.end()) return it->second;
    const int m = static_cast<int>(nodes.positions.size());
    nodes.positions.push_back(0.5f * (nodes.positions[static_cast<size_t>(a)] + nodes.positions[static_cast<size_t>(b)]));
    midpoints_.emplace(key, m);
    return m;
  }
  float finest_;
  std::unordered_map<std::uint64_t, int> midpoints_;
};

// The oracle: the largest unoccluded point-to-polygon form factor from the receiver's centroid
// and its corners (moved 1 % towards the centroid) to the source, clipped to each point's front;
// −1 when the two cannot see each other at all (elementFormFactor's rejection test), 0 when none
// of the five points sees the source though some other point may (then the link is made as it is).
double oracle(const ElementMesh& m, size_t rn, int rt, size_t sn, int ss) {
  FacingPair fp;
  if (!facingPair(m, rn, rt, sn, ss, fp)) return -1.0;
  const Element& R = m.elements[rn];
  const V3d& nr = fp.nr;
  const V3d& ns = fp.ns;
  const V3d* src = fp.src;
  const V3d* rec = fp.rec;
  const double eps = fp.eps;
  const V3d c = d3(R.centroid);
  const V3d points[4] = {c, rec[0] + 0.01 * (c - rec[0]), rec[1] + 0.01 * (c - rec[1]), rec[2] + 0.01 * (c - rec[2])};
  double best = 0.0;
  V3d clipped[8];
  for (const V3d& x : points) {
    if (!(ns.dot(x - src[0]) > eps)) continue;
    const int k = clipToHalfSpace(src, 3, x, nr, clipped);
    if (k < 3) continue;
    best = std::max(best, pointPolygonFormFactor(x, nr, clipped, k));
  }
  return std::min(best, 1.0);
}

struct Link {
  std::uint32_t r, s;  // receiver and source node-sides (2·node + side)
  float F = 0.0f;
};

double meanOf(const BinSpectrum& v) { return binIntegral(v) / (binEdge(kBins) - binEdge(0)); }

class Solver {
 public:
  Solver(const Scene& scene, const ElementMesh& roots, const Visibility& vis, const HierarchicalOptions& opt)
      : scene_(scene), vis_(vis), opt_(opt), tree_(roots, opt.finestEdge), rootCount_(roots.elements.size()) {}

  SolvedScene run() {
    const auto start = Clock::now();
    SolveStats& st = sol_.stats;
    resize();
    updateSources();
    B_ = E_;
    pull();
    for (int pass = 0; pass < std::max(1, opt_.passes); ++pass) {
      refineAll();
      computeFormFactors();
      updateSources();
      sweep();
      ++st.passes;
    }
    st.links = links_.size();
    st.formFactors = cache_.size();
    st.seconds = secondsSince(start);
    return leaves();
  }

 private:
  size_t sides() const { return tree_.size() * 2; }
  bool active(size_t k) const { return tree_.nodes.active(k / 2, static_cast<int>(k % 2)); }

  void resize() {
    B_.resize(sides(), BinSpectrum{});
    E_.resize(sides(), BinSpectrum{});
    G_.resize(sides(), BinSpectrum{});
  }

  // E of every node-side: its emission and the point lights' first bounce (directFirstBounce);
  // the emitted power Φ over the leaves.
  void updateSources() {
    const ElementMesh& m = tree_.nodes;
    const std::vector<BinSpectrum> fb = directFirstBounce(scene_, m, vis_);
    phi_ = 0.0;
    for (size_t k = 0; k < sides(); ++k) {
      if (!active(k)) {
        E_[k] = BinSpectrum{};
        continue;
      }
      for (int b = 0; b < kBins; ++b)
        E_[k][static_cast<size_t>(b)] = m.emit[k / 2][k % 2][static_cast<size_t>(b)] + fb[k][static_cast<size_t>(b)];
      if (tree_.leaf(k / 2)) phi_ += binIntegral(E_[k]) * m.elements[k / 2].area;
    }
  }

  // B of interior nodes: the area mean of their children's (after a split, the children start
  // with their parent's B).
  BinSpectrum pullNode(size_t n, int side) {
    const size_t k = 2 * n + static_cast<size_t>(side);
    if (tree_.leaf(n)) return B_[k];
    BinSpectrum out{};
    for (int c : tree_.child[n]) {
      const BinSpectrum cb = pullNode(static_cast<size_t>(c), side);
      for (int b = 0; b < kBins; ++b) out[static_cast<size_t>(b)] += 0.25f * cb[static_cast<size_t>(b)];
    }
    B_[k] = out;
    return out;
  }
  void pull() {
    for (size_t n = 0; n < rootCount_; ++n)
      for (int side = 0; side < 2; ++side)
        if (tree_.nodes.active(n, side)) pullNode(n, side);
  }

  void split(size_t n) {
    const size_t before = tree_.size();
    tree_.split(n);
    if (tree_.size() == before) return;
    resize();
    for (size_t c = before; c < tree_.size(); ++c)
      for (size_t side = 0; side < 2; ++side) {
        B_[2 * c + side] = B_[2 * n + side];
        E_[2 * c + side] = E_[2 * n + side];
      }
  }

  void refine(std::uint32_t r, std::uint32_t s) {
    const size_t rn = r / 2, sn = s / 2;
    if (rn == sn) return;
    const double f = oracle(tree_.nodes, rn, static_cast<int>(r % 2), sn, static_cast<int>(s % 2));
    if (f < 0.0) return;
    const double carried = meanOf(tree_.nodes.rho[rn]) * f * binIntegral(B_[s]) * tree_.nodes.elements[rn].area;
    if (carried > opt_.bfEpsilon * phi_) {
      const bool splitR = tree_.canSplit(rn), splitS = tree_.canSplit(sn);
      if (splitR || splitS) {
        // (copies of the child lists: refining them splits nodes, which grows tree_.child)
        if (splitR && (!splitS || tree_.nodes.elements[rn].area >= tree_.nodes.elements[sn].area)) {
          split(rn);
          const std::array<int, 4> kids = tree_.child[rn];
          for (int c : kids) refine(static_cast<std::uint32_t>(2 * c) + r % 2, s);
        } else {
          split(sn);
          const std::array<int, 4> kids = tree_.child[sn];
          for (int c : kids) refine(r, static_cast<std::uint32_t>(2 * c) + s % 2);
        }
        return;
      }
    }
    links_.push_back({r, s, 0.0f});
  }

  void refineAll() {
    links_.clear();
    for (std::uint32_t r = 0; r < 2 * rootCount_; ++r) {
      if (!active(r)) continue;
      for (std::uint32_t s = 0; s < 2 * rootCount_; ++s)
        if (active(s) && r / 2 != s / 2) refine(r, s);
    }
    // Receivers in order, so that a sweep gathers each receiver's links in one run.
    std::sort(links_.begin(), links_.end(), [](const Link& a, const Link& b) { return a.r != b.r ? a.r < b.r : a.s < b.s; });
  }

  static std::uint64_t key(const Link& l) { return static_cast<std::uint64_t>(l.r) << 32 | l.s; }

  void computeFormFactors() {
    const auto t0 = Clock::now();
    std::vector<size_t> missing;
    for (size_t i = 0; i < links_.size(); ++i) {
      const auto it = cache_.find(key(links_[i]));
      if (it != cache_.end()) links_[i].F = it->second;
      else missing.push_back(i);
    }
    tbb::parallel_for(tbb::blocked_range<size_t>(0, missing.size(), 16), [&](const tbb::blocked_range<size_t>& range) {
      for (size_t q = range.begin(); q != range.end(); ++q) {
        Link& l = links_[missing[q]];
        l.F = static_cast<float>(elementFormFactor(tree_.nodes, l.r / 2, static_cast<int>(l.r % 2), l.s / 2,
                                                   static_cast<int>(l.s % 2), &vis_, opt_.formFactors));
      }
    });
    for (size_t i : missing) cache_.emplace(key(links_[i]), links_[i].F);
    // Links that carry nothing (occluded, or seen by no receiving point) are dropped.
    links_.erase(std::remove_if(links_.begin(), links_.end(), [](const Link& l) { return !(l.F > 0.0f); }), links_.end());
    sol_.stats.formFactorSeconds += secondsSince(t0);
  }

  // Push G down, B = E + ρ·G at the leaves, pull B up; also the leaves' absorbed power.
  BinSpectrum pushPull(size_t n, int side, const BinSpectrum& down, std::vector<BinSpectrum>& next) {
    const size_t k = 2 * n + static_cast<size_t>(side);
    BinSpectrum g;
    for (int b = 0; b < kBins; ++b) g[static_cast<size_t>(b)] = G_[k][static_cast<size_t>(b)] + down[static_cast<size_t>(b)];
    BinSpectrum out{};
    if (tree_.leaf(n)) {
      const double A = tree_.nodes.elements[n].area;
      for (int b = 0; b < kBins; ++b) {
        const auto bb = static_cast<size_t>(b);
        const float rho = tree_.nodes.rho[n][bb];
        out[bb] = E_[k][bb] + rho * g[bb];
        absorbed_[bb] += A * (1.0 - rho) * g[bb];
      }
    } else {
      for (int c : tree_.child[n]) {
        const BinSpectrum cb = pushPull(static_cast<size_t>(c), side, g, next);
        for (int b = 0; b < kBins; ++b) out[static_cast<size_t>(b)] += 0.25f * cb[static_cast<size_t>(b)];
      }
    }
    next[k] = out;
    return out;
  }

  void sweep() {
    SolveStats& st = sol_.stats;
    // Offsets of each receiver's links.
    std::vector<size_t> begin;
    for (size_t i = 0; i < links_.size(); ++i)
      if (i == 0 || links_[i].r != links_[i - 1].r) begin.push_back(i);
    begin.push_back(links_.size());
    std::vector<BinSpectrum> next(sides(), BinSpectrum{});
    for (int it = 0; it < opt_.maxIterations; ++it) {
      for (auto& g : G_) g = BinSpectrum{};
      tbb::parallel_for(tbb::blocked_range<size_t>(0, begin.size() - 1, 64), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t q = range.begin(); q != range.end(); ++q) {
          std::array<double, kBins> acc{};
          const std::uint32_t r = links_[begin[q]].r;
          for (size_t i = begin[q]; i < begin[q + 1]; ++i) {
            const Link& l = links_[i];
            if (!(l.F > 0.0f)) continue;
            for (int b = 0; b < kBins; ++b) acc[static_cast<size_t>(b)] += static_cast<double>(l.F) * B_[l.s][static_cast<size_t>(b)];
          }
          for (int b = 0; b < kBins; ++b) G_[r][static_cast<size_t>(b)] = static_cast<float>(acc[static_cast<size_t>(b)]);
        }
      });
      absorbed_.fill(0.0);
      double change = 0.0;
      for (size_t n = 0; n < rootCount_; ++n)
        for (int side = 0; side < 2; ++side) {
          if (!tree_.nodes.active(n, side)) continue;
          const size_t k = 2 * n + static_cast<size_t>(side);
          const BinSpectrum before = B_[k];
          pushPull(n, side, BinSpectrum{}, next);
          double d = 0.0;
          for (int b = 0; b < kBins; ++b) d += std::fabs(next[k][static_cast<size_t>(b)] - before[static_cast<size_t>(b)]) * binWidth(b);
          change += d * tree_.nodes.elements[n].area;
        }
      std::swap(B_, next);
      ++st.iterations;
      st.residual = phi_ > 0.0 ? change / phi_ : 0.0;
      st.history.push_back(st.residual);
      if (st.residual < opt_.threshold) break;
    }
  }

  SolvedScene leaves() {
    SolvedScene out;
    const ElementMesh& m = tree_.nodes;
    out.mesh.positions = m.positions;
    out.mesh.maxEdge = opt_.finestEdge;
    Solution& s = out.solution;
    s.stats = sol_.stats;
    // The energy balance of the last sweep: what arrived (Σ A·G over every node-side), what the
    // leaves absorbed, and what left them (Σ A·B).
    std::array<double, kBins> leaving{}, arriving{}, emitted{};
    for (size_t n = 0; n < tree_.size(); ++n)
      for (size_t side = 0; side < 2; ++side) {
        const size_t k = 2 * n + side;
        const double A = m.elements[n].area;
        for (int b = 0; b < kBins; ++b) arriving[static_cast<size_t>(b)] += A * G_[k][static_cast<size_t>(b)];
        if (!tree_.leaf(n)) continue;
        for (int b = 0; b < kBins; ++b) {
          leaving[static_cast<size_t>(b)] += A * B_[k][static_cast<size_t>(b)];
          emitted[static_cast<size_t>(b)] += A * E_[k][static_cast<size_t>(b)];
        }
      }
    for (size_t n = 0; n < tree_.size(); ++n) {
      if (!tree_.leaf(n)) continue;
      out.mesh.elements.push_back(m.elements[n]);
      out.mesh.rho.push_back(m.rho[n]);
      out.mesh.emit.push_back(m.emit[n]);
      for (size_t side = 0; side < 2; ++side) {
        const BinSpectrum& b = B_[2 * n + side];
        for (float v : b)
          if (!std::isfinite(v) || v < 0.0f)
            throw std::runtime_error("radiosity: the hierarchical solution has a non-finite or negative radiosity (a defect)");
        s.B.push_back(b);
      }
    }
    s.ambient.assign(s.B.size(), BinSpectrum{});
    for (int b = 0; b < kBins; ++b) {
      const auto bb = static_cast<size_t>(b);
      s.energy.emitted[bb] = static_cast<float>(emitted[bb]);
      s.energy.absorbed[bb] = static_cast<float>(absorbed_[bb]);
      s.energy.escaped[bb] = static_cast<float>(leaving[bb] - arriving[bb]);
      s.energy.unshot[bb] = static_cast<float>(emitted[bb] - absorbed_[bb] - (leaving[bb] - arriving[bb]));
    }
    return out;
  }

  const Scene& scene_;
  const Visibility& vis_;
  HierarchicalOptions opt_;
  Tree tree_;
  size_t rootCount_;
  std::vector<BinSpectrum> B_, E_, G_;
  std::vector<Link> links_;
  std::unordered_map<std::uint64_t, float> cache_;
  std::array<double, kBins> absorbed_{};
  double phi_ = 0.0;
  Solution sol_;
};

}  // namespace

SolvedScene solveHierarchical(const Scene& scene, const ElementMesh& roots, const Visibility& vis, const HierarchicalOptions& opt) {
  if (!(opt.finestEdge > 0.0f)) throw std::invalid_argument("radiosity: the hierarchical solver needs a finest element edge > 0");
  Solver solver(scene, roots, vis, opt);
  return solver.run();
}

}  // namespace spectral::radiosity
