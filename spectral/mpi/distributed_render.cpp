#include "distributed_render.h"

#include <fmt/format.h>

#include <chrono>
#include <map>
#include <mutex>
#include <stdexcept>

#include "spectral/core/elapsed.h"

namespace spectral {

std::vector<int> tilesOfRank(const TilePlan& plan, int rank, int ranks) {
  std::vector<int> tiles;
  for (int t = rank; t < plan.count(); t += ranks) tiles.push_back(t);
  return tiles;
}

RenderedFrame renderFrameShared(const Scene& scene, const RenderOptions& options, const ProcessGroup& group) {
  if (!group.distributed()) return renderFrame(scene, options);
  if (isRasterAlgorithm(scene.render.algorithm)) {
    if (group.rank == 0) return renderFrame(scene, options);
    return {Film(FilmOptions{1, 1, options.observer, 0}), {}, nullptr};
  }
  const auto start = std::chrono::steady_clock::now();
  Renderer renderer(scene, options);
  const TilePlan plan = renderer.tilePlan();
  const std::vector<int> mine = tilesOfRank(plan, group.rank, group.size);

  // Each window's sums, by tile; then packed in ascending tile order for the gather.
  std::map<int, std::vector<double>> windows;
  std::mutex m;
  renderer.renderTiles(mine, [&](int t, const Film& w) {
    std::vector<double> sums;
    w.appendSums(sums);
    std::lock_guard<std::mutex> lock(m);
    windows[t] = std::move(sums);
  });
  std::vector<double> packed;
  for (const auto& [t, sums] : windows) packed.insert(packed.end(), sums.begin(), sums.end());
  const Gathered all = gatherToRoot(packed);

  RenderedFrame frame{Film(FilmOptions{1, 1, options.observer, 0}), {}, nullptr};
  if (group.rank != 0) return frame;
  // Where each tile's window lies in the gathered values: rank r's tiles follow each other in
  // ascending order, their sizes known from the plan.
  FilmOptions wo = renderer.filmOptions();
  std::vector<size_t> at(static_cast<size_t>(plan.count()));
  size_t offset = 0;
  for (int r = 0; r < group.size; ++r) {
    size_t expected = 0;
    for (int t : tilesOfRank(plan, r, group.size)) {
      at[static_cast<size_t>(t)] = offset + expected;
      expected += static_cast<size_t>(plan.window(t).width()) * plan.window(t).height() * Film::sumsPerPixel(wo);
    }
    const auto sent = static_cast<size_t>(all.counts[static_cast<size_t>(r)]);
    if (sent != expected)
      throw std::runtime_error(fmt::format("render: rank {} sent {} values for its tiles, {} expected", r, sent, expected));
    offset += sent;
  }
  Film film = renderer.makeFilm();
  for (const std::vector<int>& pass : plan.passes())
    for (int t : pass) {
      const PixelRect w = plan.window(t);
      wo.width = w.width();
      wo.height = w.height();
      Film window(wo);
      window.readSums(all.values.data() + at[static_cast<size_t>(t)], window.sumCount());
      film.addWindow(window, w.x0, w.y0);
    }
  if (film.options().moments) frame.errors = std::make_shared<PixelErrorFilm>(film);
  frame.film = std::move(film);
  frame.stats.seconds = secondsSince(start);
  frame.stats.threads = renderer.stats().threads;
  frame.stats.rays = renderer.stats().rays;  // rank 0's own
  frame.stats.bytesGathered = all.values.size() * sizeof(double);
  return frame;
}

}  // namespace spectral
