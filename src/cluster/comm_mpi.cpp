// The Comm of an MPI job: MPI_COMM_WORLD. Built when CMake finds MPI.
#include <mpi.h>

#include <climits>
#include <stdexcept>

#include "cluster/comm.h"

namespace refsplat {

namespace {

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int n = 0;
    MPI_Error_string(rc, text, &n);
    throw std::runtime_error(std::string("MPI ") + what + " failed: " + std::string(text, size_t(n)));
  }
}

int count_of(size_t n) {
  if (n > size_t(INT_MAX)) throw std::runtime_error("an MPI message over 2 GiB: use more bricks or a smaller image");
  return int(n);
}

class MpiWorld final : public Comm {
 public:
  MpiWorld() {
    int ready = 0;
    MPI_Initialized(&ready);
    if (!ready) {
      // Threads run inside each rank (TBB) but only the main thread calls MPI.
      int provided = 0;
      check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "init");
      owns_ = true;
    }
    // Errors come back as codes (and so as exceptions), not as an abort.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiWorld() override {
    if (owns_) MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  std::string first_error(const std::string& mine) override {
    const int me = mine.empty() ? INT_MAX : rank_;
    int first = INT_MAX;
    check(MPI_Allreduce(&me, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "allreduce");
    if (first == INT_MAX) return {};
    int len = first == rank_ ? count_of(mine.size()) : 0;
    check(MPI_Bcast(&len, 1, MPI_INT, first, MPI_COMM_WORLD), "broadcast");
    std::string text = first == rank_ ? mine : std::string(size_t(len), '\0');
    check(MPI_Bcast(text.data(), len, MPI_CHAR, first, MPI_COMM_WORLD), "broadcast");
    return size_ > 1 ? "rank " + std::to_string(first) + ": " + text : text;
  }

  std::vector<Bytes> gather(std::span<const uint8_t> mine) override {
    const int n = count_of(mine.size());
    const size_t ranks = size_t(size_);
    std::vector<int> counts(ranks), offsets(ranks);
    check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "gather");
    Bytes all;
    if (rank_ == 0) {
      size_t total = 0;
      for (int r = 0; r < size_; ++r) offsets[size_t(r)] = count_of(total), total += size_t(counts[size_t(r)]);
      all.resize(total);
    }
    check(MPI_Gatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, 0, MPI_COMM_WORLD),
          "gather");
    std::vector<Bytes> out;
    if (rank_ == 0)
      for (int r = 0; r < size_; ++r)
        out.emplace_back(all.begin() + offsets[size_t(r)], all.begin() + offsets[size_t(r)] + counts[size_t(r)]);
    return out;
  }

  std::vector<Bytes> exchange(const std::vector<Bytes>& send) override {
    if (int(send.size()) != size_) throw std::logic_error("exchange: one buffer per rank");
    const size_t ranks = size_t(size_);
    std::vector<int> scount(ranks), soff(ranks), rcount(ranks), roff(ranks);
    Bytes out_all;
    size_t total = 0;
    for (int r = 0; r < size_; ++r) {
      scount[size_t(r)] = count_of(send[size_t(r)].size());
      soff[size_t(r)] = count_of(total);
      total += send[size_t(r)].size();
    }
    out_all.reserve(total);
    for (const Bytes& b : send) out_all.insert(out_all.end(), b.begin(), b.end());
    check(MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, MPI_COMM_WORLD), "all-to-all");
    size_t rtotal = 0;
    for (int r = 0; r < size_; ++r) roff[size_t(r)] = count_of(rtotal), rtotal += size_t(rcount[size_t(r)]);
    Bytes in_all(rtotal);
    check(MPI_Alltoallv(out_all.data(), scount.data(), soff.data(), MPI_BYTE, in_all.data(), rcount.data(), roff.data(),
                        MPI_BYTE, MPI_COMM_WORLD),
          "all-to-all");
    std::vector<Bytes> in;
    for (int r = 0; r < size_; ++r)
      in.emplace_back(in_all.begin() + roff[size_t(r)], in_all.begin() + roff[size_t(r)] + rcount[size_t(r)]);
    return in;
  }

  void barrier() override { check(MPI_Barrier(MPI_COMM_WORLD), "barrier"); }

 private:
  int rank_ = 0, size_ = 1;
  bool owns_ = false;
};

}  // namespace

std::unique_ptr<Comm> mpi_world_comm() { return std::make_unique<MpiWorld>(); }

}  // namespace refsplat
