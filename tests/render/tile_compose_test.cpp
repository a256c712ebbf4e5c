// The tile plan (spectral/render/tile_plan.h): the film is the sum of the tiles' windows added
// pass by pass, so it is the same bit for bit whoever renders which tile and in what order — the
// property the MPI render (spectral/mpi/distributed_render.h) rests on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include "spectral/render/renderer.h"
#include "tests/support/scene_builder.h"

namespace spectral {
namespace {

RenderOptions options(const PixelFilterSpec& f, int threads) {
  RenderOptions o;
  o.wavelengths = 8;
  o.spp = 4;
  o.threads = threads;
  o.filter = f;
  o.progress = false;
  o.tileSize = 8;
  o.spectralBins = 6;
  o.pixelErrors = true;  // the second moments travel with the windows too
  return o;
}

std::vector<double> sums(const Film& f) {
  std::vector<double> v;
  f.appendSums(v);
  return v;
}

bool bitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Renders the tiles of "rank" r of k (every k-th tile), keeps the windows, and composes them in
// the plan's order as the MPI render's rank 0 does.
Film composeShared(const Scene& s, const RenderOptions& o, int k) {
  std::map<int, std::vector<double>> windows;
  std::map<int, FilmOptions> shapes;
  for (int r = k - 1; r >= 0; --r) {  // the ranks in reverse, to show the order does not matter
    Renderer renderer(s, o);
    const TilePlan plan = renderer.tilePlan();
    std::vector<int> mine;
    for (int t = 0; t < plan.count(); ++t)
      if (t % k == r) mine.push_back(t);
    std::reverse(mine.begin(), mine.end());
    std::mutex m;
    renderer.renderTiles(mine, [&](int t, const Film& w) {
      std::lock_guard<std::mutex> lock(m);
      windows[t] = sums(w);
      shapes[t] = w.options();
    });
  }
  Renderer renderer(s, o);
  const TilePlan plan = renderer.tilePlan();
  Film film = renderer.makeFilm();
  for (const auto& pass : plan.passes())
    for (int t : pass) {
      Film w(shapes.at(t));
      w.readSums(windows.at(t).data(), windows.at(t).size());
      film.addWindow(w, plan.window(t).x0, plan.window(t).y0);
    }
  return film;
}

TEST(TileCompose, SharedTilesGiveTheSameFilmBitForBit) {
  Scene s = build::sphereOnPlane(37, 29);  // not a multiple of the tile size
  for (const PixelFilterSpec& f : {PixelFilterSpec::box(), PixelFilterSpec::gaussian(), PixelFilterSpec::mitchell()}) {
    Renderer one(s, options(f, 1));
    const std::vector<double> reference = sums(one.render());
    Renderer two(s, options(f, 2));
    EXPECT_TRUE(bitwiseEqual(sums(two.render()), reference)) << "2 threads, filter radius " << f.radius;
    for (int k : {2, 3}) EXPECT_TRUE(bitwiseEqual(sums(composeShared(s, options(f, 2), k)), reference)) << k << " shares, filter radius " << f.radius;
  }
}

TEST(TileCompose, WindowsOfAPassAreDisjointAndCoverTheImage) {
  for (int reach : {0, 1, 2, 3}) {
    const TilePlan plan(45, 31, 8, reach);
    std::vector<int> covered(45 * 31, 0);
    for (const auto& pass : plan.passes()) {
      std::vector<int> inPass(45 * 31, 0);
      for (int t : pass) {
        const PixelRect r = plan.tile(t), w = plan.window(t);
        for (int y = r.y0; y < r.y1; ++y)
          for (int x = r.x0; x < r.x1; ++x) ++covered[y * 45 + x];
        for (int y = w.y0; y < w.y1; ++y)
          for (int x = w.x0; x < w.x1; ++x) EXPECT_EQ(++inPass[y * 45 + x], 1) << "reach " << reach << " tile " << t;
      }
    }
    for (int c : covered) EXPECT_EQ(c, 1);
  }
}

TEST(TileCompose, FilmRejectsWindowsThatDoNotFit) {
  FilmOptions big, small;
  big.width = 10, big.height = 10;
  small.width = 4, small.height = 4;
  Film film(big), window(small);
  EXPECT_NO_THROW(film.addWindow(window, 6, 6));
  EXPECT_THROW(film.addWindow(window, 7, 0), std::invalid_argument);
  EXPECT_THROW(film.addWindow(window, -1, 0), std::invalid_argument);
  std::vector<double> v;
  window.appendSums(v);
  EXPECT_THROW(film.readSums(v.data(), v.size()), std::invalid_argument);
}

}  // namespace
}  // namespace spectral
