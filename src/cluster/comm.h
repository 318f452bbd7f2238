// The ranks of a job and the few collective operations refsplat needs
// (docs/clusters.md). A job started by an MPI launcher (mpirun, mpiexec,
// srun --mpi) gets MPI's world when refsplat was built with MPI; any other
// run is one rank, and the same code paths serve both.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace refsplat {

using Bytes = std::vector<uint8_t>;

class Comm {
 public:
  virtual ~Comm() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Collective. Every rank passes its error ("" when it succeeded) and
  // gets the error of the lowest failed rank, prefixed "rank R: " when the
  // job has more than one, or "" when none failed. A rank that fails must
  // still call this, so that no rank waits for it forever.
  virtual std::string first_error(const std::string& mine) = 0;
  // Collective. Rank 0 gets every rank's bytes, in rank order; the other
  // ranks get nothing.
  virtual std::vector<Bytes> gather(std::span<const uint8_t> mine) = 0;
  // Collective all-to-all: send[r] goes to rank r; returns, for each rank,
  // what it sent to this one.
  virtual std::vector<Bytes> exchange(const std::vector<Bytes>& send) = 0;
  virtual void barrier() = 0;
};

// One rank.
std::unique_ptr<Comm> single_rank_comm();

// Whether an MPI launcher started this process, and with how many ranks
// (its environment: OMPI_COMM_WORLD_SIZE, PMI_SIZE); 0 when none did.
int launcher_ranks();

// The job's ranks: MPI's world when a launcher started this process (MPI is
// then initialised, once, and finalised with the Comm), one rank otherwise.
// Throws std::runtime_error when a launcher started several ranks and this
// refsplat was built without MPI: each would draw the whole job.
std::unique_ptr<Comm> job_comm();

bool built_with_mpi();

}  // namespace refsplat
