// How the renderer cuts the image into tiles and in which order it adds them to the film
// (renderer.h, "Tiles"). A tile is rendered into a window of its own — the tile widened by the
// reconstruction filter's reach, clipped to the image — and the windows are added to the film pass
// by pass. Tiles of one pass are at least one tile apart and a tile is at least 2·⌈r⌉ + 1 pixels
// wide, so windows of one pass never overlap: every pixel receives its windows' sums in pass order,
// one window per pass. The film is therefore the same, bit for bit, whoever renders the windows
// and in whatever order, as long as they are added in pass order: any thread count, any number of
// processes (spectral/mpi/distributed_render.h).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace spectral {

struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) × [y0, y1)
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

class TilePlan {
 public:
  // reach: how many pixels beyond its own a sample's filter reaches (0: the pixel alone).
  TilePlan(int width, int height, int tileSize, int reach)
      : width_(width), height_(height), reach_(reach), size_(std::max(tileSize, 2 * reach + 1)) {
    tilesX_ = (width + size_ - 1) / size_;
    tilesY_ = (height + size_ - 1) / size_;
    passes_.resize(reach > 0 ? 4 : 1);
    for (int t = 0; t < count(); ++t) passes_[static_cast<size_t>(passOf(t))].push_back(t);
  }

  int count() const { return tilesX_ * tilesY_; }
  int size() const { return size_; }
  // The passes in the order their windows are added; each lists its tiles.
  const std::vector<std::vector<int>>& passes() const { return passes_; }
  int passOf(int t) const { return reach_ > 0 ? (t % tilesX_) % 2 + 2 * ((t / tilesX_) % 2) : 0; }

  // The pixels tile t renders.
  PixelRect tile(int t) const {
    const int x0 = (t % tilesX_) * size_, y0 = (t / tilesX_) * size_;
    return {x0, y0, std::min(x0 + size_, width_), std::min(y0 + size_, height_)};
  }
  // The pixels its samples reach: the tile widened by the reach, inside the image.
  PixelRect window(int t) const {
    const PixelRect r = tile(t);
    return {std::max(r.x0 - reach_, 0), std::max(r.y0 - reach_, 0), std::min(r.x1 + reach_, width_),
            std::min(r.y1 + reach_, height_)};
  }

 private:
  int width_, height_, reach_, size_;
  int tilesX_ = 0, tilesY_ = 0;
  std::vector<std::vector<int>> passes_;
};

}  // namespace spectral
