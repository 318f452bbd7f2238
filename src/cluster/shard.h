// Frame-parallel jobs: which frames one shard of a job renders. A shard is
// a rank of an MPI job (mpirun) or a task of a scheduler's job array
// (--shard K/N); the assignment is static and documented (docs/clusters.md)
// so that a job's frames never depend on which shard drew them.
#pragma once

#include <string>
#include <vector>

namespace refsplat {

struct Shard {
  int index = 0;  // 0 <= index < count
  int count = 1;
  bool whole() const { return count == 1; }
  // "2-of-4"; empty for the whole job.
  std::string tag() const;
};

// "K/N" with 0 <= K < N <= 100000. Throws std::invalid_argument naming what
// is wrong.
Shard parse_shard(const std::string& text);

// The frames of a shard: frame f belongs to shard f mod N. Round robin
// rather than blocks, so an orbit's or a time series's costly stretches
// spread over every shard.
std::vector<int> shard_frames(int frames, Shard shard);

}  // namespace refsplat
