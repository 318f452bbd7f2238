// The cell schedule: each raster thread owns a run of rows of the
// framebuffer for the whole call (cell_owners_p.h), walks the whole DrawList
// in submission order, and sets up and draws only what may reach its rows,
// cell by cell. Each primitive's rows, and each row's estimated cost, are
// found once a call, before the threads start; the runs are cut by those
// costs. The threads never wait for each other and share nothing they
// write. Each pixel has one owner, which sees its primitives in submission
// order, so the image does not depend on the thread count or the cells.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cassert>
#include <vector>

#include "raster/cell_owners_p.h"
#include "raster/schedule_p.h"
#include "raster/simd_target_p.h"
#include "util/fp_env.h"

namespace refsplat::detail {

namespace {

// Rows per band, at most: 64 drew every two-thread tornado frame 2-9 % faster
// than 32 once each primitive's cells were found in one shared pass, and as
// fast as 128 (docs/performance.md, "The cell schedule"). RowBands keeps four
// bands a thread where the image is tall enough.
constexpr int kCellRows = 64;

// One raster thread's working memory, kept between calls (one set per
// thread): fresh allocations every frame cost page faults that measured
// 10-15 % of a frame.
// Its bins are its own cells, by their index among them.
struct ThreadBuffers : Bins {
  BatchVector<PendingPrim> pending;
  Setups setups;
  BatchVector<uint8_t> fate;    // per primitive of the batch: SetupFate and CellWorker::Fate bits
  BatchVector<uint32_t> slot;   // per primitive this thread sets up: its slot in its kind's table
};

// The threads' rows and the cells, and each state's margins, for one call.
struct Cells {
  int threads;
  std::vector<int> cuts;                                // thread t owns rows cuts[t] .. cuts[t + 1] - 1
  std::vector<int> row_owner;                           // per pixel row: the thread that owns it
  RowBands bands;
  std::vector<int> band_of_row;                         // a pixel row's band
  std::vector<uint8_t> starts_tile;                     // per band: its first row is a tile's first row
  std::vector<int> owner;                               // per cell (band * tiles_x + column): the thread that draws it
  std::vector<uint32_t> local;                          // per cell: its index among its owner's cells
  std::vector<float> line_x, line_y, point_x, point_y;  // per state: the margins (cell_owners_p.h)

  // Every row thread 0's until divide() gives the threads theirs.
  Cells(const Frame& f, int thread_count)
      : threads(thread_count), bands(f.fb.height(), f.ts, thread_count, kCellRows, {}) {
    for (const PipelineState& st : f.dl.states()) {
      const double lm = line_margin(st.line_width, st.line_smooth), pm = point_margin(st.point_size);
      line_x.push_back(extent_margin(lm, f.fb.width()));
      line_y.push_back(extent_margin(lm, f.fb.height()));
      point_x.push_back(extent_margin(pm, f.fb.width()));
      point_y.push_back(extent_margin(pm, f.fb.height()));
    }
    std::vector<int> all(size_t(threads) + 1, f.fb.height());
    all[0] = 0;
    divide(f, all);
  }
  size_t cell(int band, int column, int tiles_x) const { return size_t(band) * size_t(tiles_x) + size_t(column); }

  // The threads' rows (balanced_cuts()), and the bands and cells they give.
  void divide(const Frame& f, std::vector<int> thread_cuts) {
    const int h = f.fb.height();
    cuts = std::move(thread_cuts);
    row_owner.assign(size_t(h), 0);
    for (int t = 0; t < threads; ++t)
      for (int y = cuts[size_t(t)]; y < cuts[size_t(t) + 1]; ++y) row_owner[size_t(y)] = t;
    bands = RowBands(h, f.ts, threads, kCellRows, cuts);
    band_of_row.resize(size_t(h));
    starts_tile.assign(size_t(bands.count()), 0);
    for (int b = 0; b < bands.count(); ++b) {
      starts_tile[size_t(b)] = bands.first_row(b) % f.ts == 0;
      for (int y = bands.first_row(b); y <= bands.last_row(b); ++y) band_of_row[size_t(y)] = b;
    }
    owner.assign(size_t(bands.count()) * size_t(f.tiles_x), 0);
    local.assign(owner.size(), 0);
    std::vector<uint32_t> owned(size_t(threads), 0);
    for (size_t c = 0; c < owner.size(); ++c) {
      owner[c] = row_owner[size_t(bands.first_row(int(c / size_t(f.tiles_x))))];
      local[c] = owned[size_t(owner[c])]++;
    }
  }
};

// The pixels a primitive's set-up may give it; empty when it has none.
struct Reach {
  Extent x, y;
  bool empty() const { return x.empty() || y.empty(); }
};

REFSPLAT_ALWAYS_INLINE inline Reach reach_of(const Frame& f, const Cells& c, const PendingPrim& p) {
  const int w = f.fb.width(), h = f.fb.height();
  constexpr Reach kNone{{0, -1}, {0, -1}};
  switch (p.kind) {
    case PrimKind::Triangle: {
      const TriangleCorners k = corners_of(f.dl, p);
      const Vertex &v0 = *k.v[0], &v1 = *k.v[1], &v2 = *k.v[2];
      // std::min and max pass a NaN on only in some argument positions.
      if (v0.x != v0.x || v1.x != v1.x || v2.x != v2.x || v0.y != v0.y || v1.y != v1.y || v2.y != v2.y) return kNone;
      return {conservative_extent(std::min({v0.x, v1.x, v2.x}), std::max({v0.x, v1.x, v2.x}), 0.0f, w),
              conservative_extent(std::min({v0.y, v1.y, v2.y}), std::max({v0.y, v1.y, v2.y}), 0.0f, h)};
    }
    case PrimKind::Line: {
      const LineVertex* v = &f.dl.line_vertices()[p.vertex];
      if (v[0].x != v[0].x || v[1].x != v[1].x || v[0].y != v[0].y || v[1].y != v[1].y) return kNone;
      return {conservative_extent(std::min(v[0].x, v[1].x), std::max(v[0].x, v[1].x), c.line_x[p.state], w),
              conservative_extent(std::min(v[0].y, v[1].y), std::max(v[0].y, v[1].y), c.line_y[p.state], h)};
    }
    case PrimKind::Point: {
      const LineVertex& v = f.dl.line_vertices()[p.vertex];
      if (v.x != v.x || v.y != v.y) return kNone;
      return {conservative_extent(v.x, v.x, c.point_x[p.state], w),
              conservative_extent(v.y, v.y, c.point_y[p.state], h)};
    }
  }
  return kNone;
}

// The rows a primitive may reach (its Reach's), or none (y0 > y1). Found
// once a call for every thread (row_costs_of_prims()): each thread
// computing them for every primitive cost two threads a tenth of a
// line-bundle frame's time, and would grow with the thread count.
struct PrimRows {
  uint16_t y0, y1;  // Framebuffer::kMaxSize rows fit
  bool empty() const { return y0 > y1; }
};
static_assert(Framebuffer::kMaxSize <= 65535, "PrimRows holds a row in 16 bits");

PrimRows rows_of(const Reach& r) {
  if (r.empty()) return {1, 0};
  return {uint16_t(r.y.first), uint16_t(r.y.last)};
}

// What drawing a primitive is estimated to cost, by row: for a triangle or
// point, the width of its reach in each of its rows, and a set-up's worth
// more in its first; for a line, its longer side and kLineCost more, in its
// middle row, since a bundle's lines of a few pixels each cost their set-up
// and passes more than their pixels (a thread with 12 % more lines and the
// same fragments took 20 % longer). A triangle whose set-up will drop it
// (every corner of alpha 0 where zero alpha changes nothing) costs only the
// set-up. Only the balance of the threads depends on these numbers.
//
// `per_row` is kept as differences (per_row[y] - per_row[y - 1]) and
// `at_row` as it is, so that a primitive costs three additions whatever
// its height.
constexpr uint64_t kSetupCost = 8, kLineCost = 64;

struct RowCosts {
  uint64_t* per_row;  // height + 1 entries
  uint64_t* at_row;   // height entries
};

void add_cost(const Frame& f, const PendingPrim& p, const Reach& r, const RowCosts& cost) {
  if (r.empty()) return;
  const size_t y0 = size_t(r.y.first), y1 = size_t(r.y.last);
  if (p.kind == PrimKind::Triangle && f.drop_zero_alpha[p.state]) {
    const TriangleCorners k = corners_of(f.dl, p);
    if (k.v[0]->a == 0 && k.v[1]->a == 0 && k.v[2]->a == 0) {
      cost.at_row[y0] += kSetupCost;
      return;
    }
  }
  const uint64_t w = uint64_t(r.x.last - r.x.first + 1);
  if (p.kind == PrimKind::Line) {
    cost.at_row[(y0 + y1) / 2] += std::max<uint64_t>(w, y1 - y0 + 1) + kLineCost;
    return;
  }
  cost.per_row[y0] += w;
  cost.per_row[y1 + 1] -= w;  // modulo 2^64: the running sum is exact
  cost.at_row[y0] += kSetupCost;
}

// Every primitive's rows, in submission order (for_each_batch()'s), found
// in parallel, and each row's estimated cost (add_cost()).
std::vector<uint64_t> row_costs_of_prims(const Frame& f, const Cells& c, BatchVector<PrimRows>& out) {
  const std::vector<Command>& commands = f.dl.commands();
  // Each command's first primitive, and its state.
  std::vector<uint64_t> first(commands.size() + 1, 0);
  std::vector<uint32_t> state_of(commands.size(), 0);
  uint32_t state = 0;
  for (size_t i = 0; i < commands.size(); ++i) {
    if (commands[i].op == Op::SetState) state = commands[i].index;
    state_of[i] = state;
    first[i + 1] = first[i] + primitives_of(commands[i]);
  }
  out.resize(first.back());
  // One set of costs per arena slot, sets a cache line apart or more: the
  // threads add to their own in every primitive.
  const size_t h = size_t(f.fb.height()), slots = size_t(tbb::this_task_arena::max_concurrency());
  const size_t stride = (2 * h + 1 + 15) / 8 * 8;
  std::vector<uint64_t> costs(slots * stride, 0);
  // In ranges of primitives, not of commands: a texture-splat DrawList is a
  // handful of commands of many thousand quads each.
  const tbb::blocked_range<uint64_t> all(0, first.back(), 4096);
  tbb::parallel_for(all, [&](const tbb::blocked_range<uint64_t>& range) {
    uint64_t* slot = costs.data() + size_t(tbb::this_task_arena::current_thread_index()) * stride;
    const RowCosts cost{slot, slot + h + 1};
    PrimRows* dst = out.data() + range.begin();
    // The command that holds the range's first primitive, and those after.
    size_t i = size_t(std::upper_bound(first.begin(), first.end(), range.begin()) - first.begin()) - 1;
    for (uint64_t at = range.begin(); at < range.end(); ++i) {
      const uint64_t end = std::min<uint64_t>(range.end(), first[i + 1]);
      for_each_primitive_in(commands[i], state_of[i], at - first[i], end - first[i], [&](const PendingPrim& p) {
        const Reach r = reach_of(f, c, p);
        add_cost(f, p, r, cost);
        *dst++ = rows_of(r);
      });
      at = end;
    }
    assert(dst == out.data() + range.end());  // primitives_of() counts what for_each_primitive_in() gives
  });
  // Integer sums: the same in any order.
  std::vector<uint64_t> total(h, 0);
  for (size_t t = 0; t < slots; ++t) {
    const uint64_t* slot = costs.data() + t * stride;
    uint64_t running = 0;
    for (size_t y = 0; y < h; ++y) {
      running += slot[y];
      total[y] += running + slot[h + 1 + y];
    }
  }
  return total;
}

// One raster thread. A batch of primitives is set up (those that may reach
// its cells), binned by its cells and drawn cell by cell, so that a cell's
// lines are drawn as runs and its pixels stay in cache.
class CellWorker {
 public:
  CellWorker(Frame& f, const Cells& c, const PrimRows* prims, int thread, ThreadBuffers& b, bool reports)
      : f_(f), c_(c), t_(thread), reports_(reports), b_(b), s_(b.setups), prims_(prims) {
    for (size_t cell = 0; cell < c.owner.size(); ++cell)
      if (c.owner[cell] == thread) cells_.push_back(uint32_t(cell));
    b_.pending.clear();
  }

  RasterStats run() {
    for_each_batch(f_.dl, b_.pending, f_.opt.batch_primitives, [&] { flush(); }, [&](const ClearValues& v) {
      for (const uint32_t cell : cells_) {
        const PixelRect r = rect_of(cell);
        if (v.clear_color) f_.fb.clear_color_rect(v.color, r.x0, r.y0, r.x1, r.y1);
        if (v.clear_depth) f_.fb.clear_depth_rect(v.depth, r.x0, r.y0, r.x1, r.y1);
      }
    });
    return stats_;
  }

 private:
  PixelRect rect_of(uint32_t cell) const {
    const int band = int(cell / uint32_t(f_.tiles_x)), tx = int(cell % uint32_t(f_.tiles_x));
    return {tx * f_.ts, c_.bands.first_row(band), std::min(f_.fb.width(), (tx + 1) * f_.ts) - 1,
            c_.bands.last_row(band)};
  }

  // The thread that counts a primitive as culled, dropped or paired: the
  // owner of its first row (thread 0 when it has none).
  int counter_of(const PrimRows& r) const {
    if (r.empty()) return 0;
    return c_.row_owner[r.y0];
  }
  // Whether r's rows meet this thread's.
  bool reaches_me(const PrimRows& r) const {
    return !r.empty() && int(r.y0) < c_.cuts[size_t(t_) + 1] && int(r.y1) >= c_.cuts[size_t(t_)];
  }

  // Whether a primitive binned with this kind and state goes to a fast
  // kernel, and as how many primitives (as draw_bin() counts them).
  uint64_t fast_count(BinKind kind, uint32_t state) const {
    const StateKernels& sk = f_.kernels[state];
    switch (kind) {
      case BinKind::Triangle:
        return sk.triangle != nullptr ? 1 : 0;
      case BinKind::Quad:
        return 2;
      case BinKind::Line:
        return sk.lines != nullptr || sk.line != nullptr ? 1 : 0;
      case BinKind::Point:
        return 0;
    }
    return 0;
  }

  // Bins an entry into this thread's cells that box r meets. Each (primitive,
  // tile) counts once in fast_path_primitives, as in the tile schedule: in
  // the cell that holds the box's first row in that tile.
  void bin(BinKind kind, uint32_t index, uint32_t state, const PixelRect& r) {
    const uint32_t id = (uint32_t(kind) << kKindShift) | index;
    const int x0 = f_.tile_of_x[size_t(r.x0)], x1 = f_.tile_of_x[size_t(r.x1)];
    const int b0 = c_.band_of_row[size_t(r.y0)], b1 = c_.band_of_row[size_t(r.y1)];
    const uint64_t fast = fast_count(kind, state);
    for (int b = b0; b <= b1; ++b) {
      const bool counts = fast != 0 && (b == b0 || c_.starts_tile[size_t(b)]);
      for (int x = x0; x <= x1; ++x) {
        const size_t cell = c_.cell(b, x, f_.tiles_x);
        if (c_.owner[cell] != t_) continue;
        b_.scratch.push_back({c_.local[cell], id});
        if (counts) stats_.fast_path_primitives += fast;
      }
    }
  }

  // What flush() found for each primitive of its batch, beside SetupFate's
  // bits (ThreadBuffers::fate).
  enum Fate : uint8_t {
    kSetUp = 4,     // set up (as a quad's half, or on its own)
    kAlone = 8,     // this thread needs it on its own (counts it or may draw it): so decides a quad's second
                    // half when the first is culled
    kCounter = 16,  // this thread counts it if culled or dropped (counter_of())
  };

  // Whether a primitive is set up in lanes (set_up_in_lanes()), by
  // flush()'s first pass; the others (aliased lines and points) are set up
  // in its second, one at a time, as they come: a first pass of their own
  // took L aliased on two threads from 255-262 to 268-272 ms.
  bool in_lanes(const PendingPrim& p) const { return set_up_in_lanes(f_, p); }

  // First pass of flush(): which of the primitives set up in lanes this
  // thread needs, each set up (LaneSetups) into the next free slot of its
  // kind's table (next_), in submission order: one thread's set-ups stay
  // together there. The choices are those the second pass then makes, and
  // a quad's halves are set up together, into neighbouring slots.
  void set_up_batch(const PendingPrim* pending, size_t n, const PrimRows* batch_cells, bool all_mine) {
    uint8_t* fate = b_.fate.data();
    uint32_t* slot = b_.slot.data();
    LaneSetups lanes(f_, s_, fate);
    const auto set_up = [&](size_t i) {
      fate[i] |= kSetUp;
      slot[i] = next_[size_t(pending[i].kind)]++;
      lanes.add(pending[i], i, slot[i]);
    };
    for (size_t i = 0; i < n; ++i) {
      if (!in_lanes(pending[i])) continue;
      const PrimRows own = all_mine ? PrimRows{} : batch_cells[i];
      const bool counter = all_mine || counter_of(own) == t_;
      const bool alone = counter || reaches_me(own);
      fate[i] = uint8_t((counter ? kCounter : 0) | (alone ? kAlone : 0));
      if (!pairable(f_, pending, i, n)) {
        if (alone) set_up(i);
        continue;
      }
      const PrimRows own2 = all_mine ? PrimRows{} : batch_cells[i + 1];
      const bool counter2 = all_mine || counter_of(own2) == t_;
      const bool alone2 = counter2 || reaches_me(own2);
      fate[i + 1] = uint8_t((counter2 ? kCounter : 0) | (alone2 ? kAlone : 0));
      if (alone || alone2) set_up(i), set_up(i + 1);
      ++i;
    }
    lanes.finish();
  }

  void flush() {
    const BatchVector<PendingPrim>& pending = b_.pending;
    if (pending.empty()) return;
    const size_t n = pending.size();
    if (s_.triangles.size() < n) s_.triangles.resize(n);
    if (s_.lines.size() < n) s_.lines.resize(n);
    if (s_.points.size() < n) s_.points.resize(n);
    if (b_.fate.size() < n) b_.fate.resize(n);
    if (b_.slot.size() < n) b_.slot.resize(n);
    b_.scratch.clear();
    // One thread owns every pixel: no primitive needs its cells.
    const bool all_mine = c_.threads == 1;
    const PrimRows* batch_cells = all_mine ? nullptr : prims_ + done_;
    next_[0] = next_[1] = next_[2] = 0;
    set_up_batch(pending.data(), n, batch_cells, all_mine);
    const uint8_t* fate = b_.fate.data();
    const uint32_t* slots = b_.slot.data();
    const auto kept = [&](size_t i) {
      if (fate[i] & kKept) return true;
      if (fate[i] & kCounter) {
        ++stats_.culled;
        if (fate[i] & kDropped) ++stats_.dropped;
      }
      return false;
    };
    for (size_t i = 0; i < n; ++i) {
      const PendingPrim& p = pending[i];
      if (!pairable(f_, pending.data(), i, n)) {
        if (in_lanes(p)) {
          if (!(fate[i] & kAlone) || !kept(i)) continue;
          bin(BinKind(p.kind), slots[i], p.state, s_.box(p.kind, slots[i]));
          continue;
        }
        const PrimRows own = all_mine ? PrimRows{} : batch_cells[i];
        const bool counter = all_mine || counter_of(own) == t_;
        if (!counter && !reaches_me(own)) continue;
        const uint32_t slot = next_[size_t(p.kind)]++;
        bool dropped = false;
        if (setup_primitive(f_, p, slot, s_, dropped)) {
          bin(BinKind(p.kind), slot, p.state, s_.box(p.kind, slot));
        } else if (counter) {
          ++stats_.culled;
          if (dropped) ++stats_.dropped;
        }
        continue;
      }
      // A quad's halves: both or neither, so that every thread that sets up
      // the first pairs it as the others do.
      if (!(fate[i] & kSetUp)) {
        ++i;
        continue;
      }
      if (!kept(i)) continue;  // the second half on its own, next
      const uint32_t slot = slots[i];  // the second half's is the next
      ++i;
      const PendingPrim& q = pending[i];
      TriangleSetup& a = s_.triangles[slot];
      if (!kept(i)) {
        bin(BinKind::Triangle, slot, p.state, a.box);
        continue;
      }
      const TriangleSetup& second = s_.triangles[slot + 1];
      if (join_halves(a, second)) {
        bin(BinKind::Triangle, slot, p.state, a.box);
      } else if (f_.kernels[p.state].quad != nullptr) {
        bin(BinKind::Quad, slot, p.state, bounding(a.box, second.box));  // the second is the next slot
      } else {
        bin(BinKind::Triangle, slot, p.state, a.box);
        bin(BinKind::Triangle, slot + 1, q.state, second.box);
        continue;
      }
      if (fate[i - 1] & kCounter) ++stats_.paired_quads;
    }
    const size_t cells = cells_.size();
    b_.sort(cells);
    uint64_t ignored = 0;  // counted at binning, per (primitive, tile)
    for (size_t c = 0; c < cells; ++c)
      if (b_.offsets[c + 1] > b_.offsets[c])
        stats_.fragments +=
            draw_bin(f_, s_, b_.ids.data(), b_.offsets[c], b_.offsets[c + 1], rect_of(cells_[c]), ignored);

    done_ += n;
    stats_.primitives += n;
    stats_.batches += 1;
    if (reports_) f_.report(stats_.primitives);
    b_.pending.clear();
  }

  Frame& f_;
  const Cells& c_;
  const int t_;
  const bool reports_;  // runs on the calling thread: tells opt.progress
  ThreadBuffers& b_;
  Setups& s_;
  std::vector<uint32_t> cells_;  // this thread's cells, in the order of their bins
  const PrimRows* prims_;        // every primitive's rows (none with one thread)
  size_t done_ = 0;              // primitives of earlier batches: the batch's first in prims_
  uint32_t next_[3] = {};        // per PrimKind: the batch's next free set-up slot
  RasterStats stats_;
};

}  // namespace

RasterStats rasterize_cells(Frame& f, int threads) {
  Cells cells(f, threads);
  thread_local BatchVector<PrimRows> prims;  // kept between calls, as ThreadBuffers
  prims.clear();
  if (threads > 1) cells.divide(f, balanced_cuts(row_costs_of_prims(f, cells, prims), threads));
  const PrimRows* prim_cells = prims.data();  // the calling thread's table, for every thread
  const int calling = tbb::this_task_arena::current_thread_index();
  std::vector<RasterStats> per_thread(static_cast<size_t>(threads));
  // One task per cell owner; each walks the whole DrawList.
  tbb::parallel_for(
      tbb::blocked_range<int>(0, threads, 1),
      [&](const tbb::blocked_range<int>& range) {
        enforce_fp_environment();
        thread_local ThreadBuffers buffers;
        for (int t = range.begin(); t != range.end(); ++t) {
          CellWorker w(f, cells, prim_cells, t, buffers, tbb::this_task_arena::current_thread_index() == calling);
          per_thread[size_t(t)] = w.run();
        }
      },
      tbb::simple_partitioner());
  // Every thread saw every primitive and batch; each culled, dropped or
  // paired primitive and each fast (primitive, tile) was counted by one.
  RasterStats stats;
  stats.primitives = per_thread[0].primitives;
  stats.batches = per_thread[0].batches;
  for (const RasterStats& s : per_thread) {
    stats.culled += s.culled;
    stats.dropped += s.dropped;
    stats.fragments += s.fragments;
    stats.fast_path_primitives += s.fast_path_primitives;
    stats.paired_quads += s.paired_quads;
  }
  stats.culled -= stats.dropped;  // RasterStats::culled leaves the dropped out
  return stats;
}

}  // namespace refsplat::detail
