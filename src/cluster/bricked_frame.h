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
#include <string>
#include <vector>

#include "cluster/comm.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "scene/scene.h"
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
  // render_bricked_windows() only: the nodes of the windows this rank read
  // (its bricks with their ghost nodes), and the seconds reading took.
  uint64_t held_points = 0;
  double read_seconds = 0;
};

struct BrickedReport {
  int bricks = 0;  // bricks with points
  std::vector<RankReport> ranks;
  // render_bricked_windows() only: what the data reader noticed but did
  // not refuse, on rank 0's windows (which always include the costliest
  // brick), each once.
  std::vector<std::string> warnings;
};

// Collective: every rank calls it with the same scene. Rank 0 gets the frame
// (in the scene's colour format) and, if asked, every rank's report; the
// others get nothing. When any rank fails, every rank throws
// std::runtime_error with the first failed rank's message.
std::optional<Framebuffer> render_bricked(const SceneRenderer& renderer, int frame, int bricks, Comm& comm,
                                          const RasterOptions& options, BrickedReport* report = nullptr);

// The same frame, bit for bit, with each rank holding only its bricks:
// windows of the volume (Grid::window) read from the data file's
// hyperslabs (io/scene_volume.h), each with the ghost nodes its gradients
// and samples need, which are never drawn. The ranks agree on what a frame
// takes from the whole volume (FieldSummary: colour ranges, reference
// magnitudes); the grid and the camera come from the file's metadata.
// Bricks go to ranks by their nodes times their size on screen (the
// selected points are not known before reading). Throws
// std::invalid_argument on every rank for a scene with an isosurface (its
// mesh needs the whole field: render_bricked() draws it).
std::optional<Framebuffer> render_bricked_windows(const Scene& scene, int frame, int bricks, Comm& comm,
                                                  const RasterOptions& options, BrickedReport* report = nullptr);

// The ghost nodes a brick's window keeps beyond the brick on each side:
// as many as Hair Splats' jittered starts reach (their samples read the
// nodes around a start); none for the other techniques, which read their
// points' own values. One more node is read, for the gradients there.
int brick_ghost_nodes(const Scene& scene);

}  // namespace refsplat
