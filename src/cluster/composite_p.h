// The second half of a bricked frame, shared by the ranks that hold the
// whole volume and those that hold windows of it (private header): the
// direct-send of the layers' pieces, the fold of each rank's band and the
// gather at rank 0 (cluster/bricked_frame.h).
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "cluster/bricked_frame.h"
#include "cluster/bricks.h"

namespace refsplat::cluster_detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What a rank has drawn of a frame.
struct DrawnBricks {
  std::vector<int> position;  // each brick's place in the visibility order
  std::vector<Layer> layers;  // this rank's bricks' layers
  Framebuffer base;           // the opaque part, Float32, with its depth
  RankReport report;          // render and wait filled in; bricks: those with points
};

// Collective, after every rank's drawing has ended in an agreement. Rank 0
// gets the frame in `format` and, if asked, every rank's report; the others
// get nothing. Throws std::runtime_error on every rank when one fails.
std::optional<Framebuffer> composite_bricks(DrawnBricks& drawn, ColorFormat format, Comm& comm, BrickedReport* report);

// The agreement that ends a stage: throws the first failed rank's message
// on every rank.
inline void agree(Comm& comm, const std::string& error) {
  const std::string first = comm.first_error(error);
  if (!first.empty()) throw std::runtime_error(first);
}

}  // namespace refsplat::cluster_detail
