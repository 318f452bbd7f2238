#include "cluster/comm.h"

#include <cstdlib>
#include <stdexcept>

namespace refsplat {

namespace {

class SingleRank final : public Comm {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::string first_error(const std::string& mine) override { return mine; }
  std::vector<Bytes> gather(std::span<const uint8_t> mine) override { return {Bytes(mine.begin(), mine.end())}; }
  std::vector<Bytes> exchange(const std::vector<Bytes>& send) override { return send; }
  void barrier() override {}
};

}  // namespace

#ifdef REFSPLAT_HAVE_MPI
std::unique_ptr<Comm> mpi_world_comm();  // comm_mpi.cpp
bool built_with_mpi() { return true; }
#else
bool built_with_mpi() { return false; }
#endif

std::unique_ptr<Comm> single_rank_comm() { return std::make_unique<SingleRank>(); }

int launcher_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) {
      const int n = std::atoi(v);
      if (n > 0) return n;
    }
  return 0;
}

std::unique_ptr<Comm> job_comm() {
  const int n = launcher_ranks();
  if (n == 0) return single_rank_comm();
#ifdef REFSPLAT_HAVE_MPI
  return mpi_world_comm();
#else
  if (n == 1) return single_rank_comm();
  throw std::runtime_error("an MPI launcher started " + std::to_string(n) +
                           " ranks, but this refsplat was built without MPI (install libopenmpi-dev and rebuild), "
                           "so each would draw the whole job; without MPI use --shard K/N, one process per shard");
#endif
}

}  // namespace refsplat
