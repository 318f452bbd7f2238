// The tile schedule, in the manner of a binning renderer:
//
//  1. Primitives are taken from the DrawList in submission order, in batches
//     of at most batch_primitives (a Clear also ends a batch).
//  2. The batch is cut into fixed chunks. In parallel, each chunk sets up its
//     primitives and records, per tile, the ids of those that touch it (a
//     per-chunk counting sort keeps them in submission order).
//  3. In parallel over tiles, one task owns a tile and walks the chunks in
//     order, drawing its bin. No pixel is ever touched by two tasks at once,
//     and each pixel sees its primitives in submission order, so the result
//     does not depend on thread count, tile size, chunking or batching.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <vector>

#include "raster/schedule_p.h"
#include "util/fp_env.h"

namespace refsplat::detail {

namespace {

// Primitives set up and binned per task (one chunk of a batch); the pairs'
// chunk, so that a pair never straddles two tasks.
constexpr size_t kBinChunk = kPairChunk;

// A cache line of its own each: the two threads bin neighbouring chunks at
// once, and every push_back writes its vector's end pointer.
// The bins are the tiles.
struct alignas(64) ChunkBins : Bins {};

// One raster task: rows y0..y1 of a tile (the whole tile, or a strip of a
// heavy one; first marks the tile's first strip).
struct WorkUnit {
  uint32_t tile;
  int y0, y1;
  bool first;
};
// Strips are at least this many rows: a primitive drawn by several strips
// pays its per-call work (clipping, column taps) in each.
constexpr int kMinStripRows = 8;

// The per-batch working memory. It is kept between rasterize() calls (one
// set per calling thread): fresh allocations every frame cost page faults
// that measured 10-15 % of a frame.
struct BatchBuffers {
  BatchVector<PendingPrim> pending;
  BatchVector<uint32_t> slot;
  BatchVector<uint8_t> fate;  // per primitive: SetupFate
  Setups setups;
  std::vector<ChunkBins> bins;
  std::vector<WorkUnit> work;
  std::vector<uint64_t> tile_load;
};

class TileScheduler {
 public:
  TileScheduler(Frame& f, int threads, BatchBuffers& buffers)
      : f_(f), threads_(threads), b_(buffers), s_(buffers.setups) {
    b_.pending.clear();
  }

  RasterStats run() {
    for_each_batch(f_.dl, b_.pending, f_.opt.batch_primitives, [&] { flush(); }, [&](const ClearValues& c) {
      if (c.clear_color) f_.fb.clear_color(c.color);
      if (c.clear_depth) f_.fb.clear_depth(c.depth);
    });
    return stats_;
  }

 private:
  void flush() {
    const BatchVector<PendingPrim>& pending = b_.pending;
    if (pending.empty()) return;
    const size_t n = pending.size();
    // Slots in each kind's array, in submission order.
    b_.slot.resize(n);
    uint32_t count[3] = {0, 0, 0};
    for (size_t i = 0; i < n; ++i) b_.slot[i] = count[size_t(pending[i].kind)]++;
    s_.triangles.resize(count[size_t(PrimKind::Triangle)]);
    s_.lines.resize(count[size_t(PrimKind::Line)]);
    s_.points.resize(count[size_t(PrimKind::Point)]);
    b_.fate.resize(n);
    const size_t chunks = (n + kBinChunk - 1) / kBinChunk;
    if (b_.bins.size() < chunks) b_.bins.resize(chunks);
    const size_t tiles = size_t(f_.tiles_x) * f_.tiles_y;
    std::vector<uint64_t> culled(chunks, 0), dropped(chunks, 0), paired(chunks, 0);

    tbb::parallel_for(size_t(0), chunks, [&](size_t k) {
      enforce_fp_environment();
      ChunkBins& b = b_.bins[k];
      b.scratch.clear();
      const size_t end = std::min(n, (k + 1) * kBinChunk);
      // Counted here and stored once: neighbouring chunks' counters share a
      // cache line, which the two threads would pass to and fro.
      uint64_t chunk_culled = 0, chunk_dropped = 0, chunk_paired = 0;
      auto bin_entry = [&](BinKind kind, uint32_t index, const PixelRect& r) {
        const uint32_t id = (uint32_t(kind) << kKindShift) | index;
        const int tx0 = f_.tile_of_x[size_t(r.x0)], tx1 = f_.tile_of_x[size_t(r.x1)];
        const int ty1 = f_.tile_of_y[size_t(r.y1)];
        for (int ty = f_.tile_of_y[size_t(r.y0)]; ty <= ty1; ++ty)
          for (int tx = tx0; tx <= tx1; ++tx) b.scratch.push_back({uint32_t(ty * f_.tiles_x + tx), id});
      };
      // Every primitive of the chunk is set up once, first.
      uint8_t* fate = b_.fate.data();
      LaneSetups lanes(f_, s_, fate);
      for (size_t i = k * kBinChunk; i < end; ++i) fate[i] = 0, lanes.add(pending[i], i, b_.slot[i]);
      lanes.finish();
      auto set_up = [&](size_t i) {
        if (fate[i] & kKept) return true;
        ++chunk_culled;
        if (fate[i] & kDropped) ++chunk_dropped;
        return false;
      };
      auto bin = [&](size_t i) {
        bin_entry(BinKind(pending[i].kind), b_.slot[i], s_.box(pending[i].kind, b_.slot[i]));
      };
      for (size_t i = k * kBinChunk; i < end; ++i) {
        if (!set_up(i)) continue;
        // The two halves of a quad drawn by a fast path: set up the second
        // here too, and draw both in one pass: with the first's planes when
        // the two have the same bits (every tier), else with each pixel's
        // own triangle's (the SIMD tiers' quad kernels).
        if (!pairable(f_, pending.data(), i, n)) {
          bin(i);
          continue;
        }
        ++i;
        if (!set_up(i)) {
          bin(i - 1);
          continue;
        }
        TriangleSetup& a = s_.triangles[b_.slot[i - 1]];
        const TriangleSetup& second = s_.triangles[b_.slot[i]];
        if (join_halves(a, second)) {
          bin(i - 1);
        } else if (f_.kernels[pending[i - 1].state].quad != nullptr) {
          bin_entry(BinKind::Quad, b_.slot[i - 1], bounding(a.box, second.box));  // the second is the next slot
        } else {
          bin(i - 1);
          bin(i);
          continue;
        }
        ++chunk_paired;
      }
      culled[k] = chunk_culled, dropped[k] = chunk_dropped, paired[k] = chunk_paired;
      b.sort(tiles);
    });

    plan_work(chunks, tiles);
    std::vector<uint64_t> frags(b_.work.size(), 0), fast(b_.work.size(), 0);
    // One task per unit: the default partitioner would hand a heavy tile's
    // neighbouring strips to one thread together.
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, b_.work.size(), 1),
        [&](const tbb::blocked_range<size_t>& range) {
          for (size_t unit = range.begin(); unit != range.end(); ++unit) draw_unit(unit, chunks, frags, fast);
        },
        tbb::simple_partitioner());

    stats_.primitives += n;
    stats_.batches += 1;
    f_.report(stats_.primitives);
    for (size_t c = 0; c < chunks; ++c) {
      stats_.culled += culled[c] - dropped[c];
      stats_.dropped += dropped[c];
    }
    for (uint64_t c : paired) stats_.paired_quads += c;
    for (size_t u = 0; u < b_.work.size(); ++u) {
      stats_.fragments += frags[u];
      stats_.fast_path_primitives += fast[u];
    }
    b_.pending.clear();
  }

  // Draws one work unit: its tile's bins, in submission order, clipped to its rows.
  void draw_unit(size_t unit, size_t chunks, std::vector<uint64_t>& frags, std::vector<uint64_t>& fast) {
    enforce_fp_environment();
    const WorkUnit& u = b_.work[unit];
    const size_t tile = u.tile;
    const int tx = int(tile % size_t(f_.tiles_x));
    const PixelRect clip{tx * f_.ts, u.y0, std::min(f_.fb.width(), (tx + 1) * f_.ts) - 1, u.y1};
    uint64_t nf = 0, nfast = 0;
    for (size_t k = 0; k < chunks; ++k) {
      const ChunkBins& b = b_.bins[k];
      nf += draw_bin(f_, s_, b.ids.data(), b.offsets[tile], b.offsets[tile + 1], clip, nfast);
    }
    frags[unit] = nf;
    fast[unit] = u.first ? nfast : 0;  // a tile's primitives count once, however many strips draw it
  }

  // The raster tasks of one batch: a tile each, and heavy tiles cut into
  // strips of rows. A batch's primitives are neighbours in the octree order,
  // so most of its work falls in a few tiles; one task per tile left the
  // other threads idle at each batch's end (in the tornado splat frame the
  // largest tile, summed over the batches, was half the raster's work).
  // Strips are disjoint pixels, and each walks its tile's bin in submission
  // order, so every pixel still sees its primitives in order: the image does
  // not depend on the cut.
  void plan_work(size_t chunks, size_t tiles) {
    b_.work.clear();
    uint64_t total = 0;
    b_.tile_load.assign(tiles, 0);
    for (size_t t = 0; t < tiles; ++t) {
      for (size_t k = 0; k < chunks; ++k) b_.tile_load[t] += b_.bins[k].offsets[t + 1] - b_.bins[k].offsets[t];
      total += b_.tile_load[t];
    }
    // A task of more than 1/(4 threads) of the batch's bin entries is cut.
    const uint64_t heavy = std::max<uint64_t>(1, total / (4 * uint64_t(threads_)));
    for (size_t t = 0; t < tiles; ++t) {
      if (b_.tile_load[t] == 0) continue;
      const int y0 = int(t / size_t(f_.tiles_x)) * f_.ts, y1 = std::min(f_.fb.height(), y0 + f_.ts) - 1;
      const int rows = y1 - y0 + 1;
      const uint64_t want = threads_ > 1 ? (b_.tile_load[t] + heavy - 1) / heavy : 1;
      const int strips = int(std::min<uint64_t>(want, uint64_t(std::max(1, rows / kMinStripRows))));
      for (int k = 0; k < strips; ++k)
        b_.work.push_back({uint32_t(t), y0 + rows * k / strips, y0 + rows * (k + 1) / strips - 1, k == 0});
    }
  }

  Frame& f_;
  const int threads_;
  BatchBuffers& b_;
  Setups& s_;
  RasterStats stats_;
};

}  // namespace

RasterStats rasterize_tiles(Frame& f, int threads) {
  thread_local BatchBuffers buffers;
  TileScheduler s(f, threads, buffers);
  return s.run();
}

}  // namespace refsplat::detail
