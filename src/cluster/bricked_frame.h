// A frame drawn in bricks by the ranks of a job (docs/clusters.md):
// bricks assigned to ranks by cost, each drawn into its layer
// (cluster/bricks.h); the image cut into bands of rows, one per rank;
// direct-send: every rank sends each layer's piece of a band to the band's
// rank, which folds the pieces over the opaque part in the bricks'
// visibility order; rank 0 gathers the bands. One rank (Comm of size 1) is
// `refsplat render --bricks K` in one process, with the same bytes.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "cluster/comm.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "splat/frame.h"

namespace refsplat {

struct RankReport {
  int bricks = 0;           // bricks this rank drew
  uint64_t splat_points = 0;  // their points
  // render: the bricks' layers (and the opaque part); wait: for the
  // slowest rank to finish its; exchange: packing and the all-to-all;
  // fold: unpacking and folding this rank's band.
  double render_seconds = 0, wait_seconds = 0, exchange_seconds = 0, fold_seconds = 0;
  uint64_t bytes_sent = 0, bytes_received = 0;  // in the direct-send, to and from other ranks
};

struct BrickedReport {
  int bricks = 0;  // bricks with points
  std::vector<RankReport> ranks;
};

// Collective: every rank calls it with the same scene. Rank 0 gets the frame
// (in the scene's colour format) and, if asked, every rank's report; the
// others get nothing. When any rank fails, every rank throws
// std::runtime_error with the first failed rank's message.
std::optional<Framebuffer> render_bricked(const SceneRenderer& renderer, int frame, int bricks, Comm& comm,
                                          const RasterOptions& options, BrickedReport* report = nullptr);

}  // namespace refsplat
