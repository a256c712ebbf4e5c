// One frame rendered by every process of the group (README.md, "Scaling out").
//
// The ranks share the ray tracer's tiles (spectral/render/tile_plan.h): rank r renders the tiles
// t with t mod K = r, every one into a window film of its own, and sends the windows' sums to
// rank 0 in one gather; rank 0 adds them to the film in the plan's pass order, as a single process
// does. The film — and so every output — is the same bit for bit for any K, because a pixel
// receives the same windows in the same order (the plan's guarantee).
//
// Why tiles and not sample ranges of every pixel: splitting a pixel's samples over ranks would
// change the order its sums are formed in (a_0 + … + a_n against (a_0 + … + a_k) + (…)), so the
// single-process film would have to be summed in blocks to stay comparable; tiles keep a pixel's
// arithmetic in one process, unchanged. The load stays even because the tiles are small (16 px)
// and dealt out round-robin: a costly region (a glass sphere, a lamp) spans many tiles and so
// many ranks. The traffic is one window per tile: (4 + bins) doubles per pixel of the tile and
// of its filter margin, once per frame.
//
// The raster path (flat, Gouraud, Phong) renders a frame in milliseconds: rank 0 renders it
// alone, the other ranks only wait.
#pragma once
#include "process_group.h"
#include "spectral/raster/render_frame.h"

namespace spectral {

// The frame of `scene`, rendered by all ranks of `group` together. The whole frame is returned on
// rank 0; on the other ranks the film is a 1 × 1 placeholder that must not be written.
RenderedFrame renderFrameShared(const Scene& scene, const RenderOptions& options, const ProcessGroup& group);

// The tiles rank r of K renders, ascending.
std::vector<int> tilesOfRank(const TilePlan& plan, int rank, int ranks);

}  // namespace spectral
