// What the two raster schedules share (private header): the call's read-only
// context, a primitive before set-up, the set-up of one, and the drawing of
// one bin. schedule_tiles.cpp and schedule_cells.cpp decide who sets up and
// draws what; renderer.cpp picks one of them per call.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "raster/fast_paths_p.h"
#include "raster/noop_fragments_p.h"
#include "raster/renderer.h"
#include "raster/setup_functions_p.h"
#include "raster/tile_raster_p.h"
#include "util/bulk_allocator.h"

namespace refsplat::detail {

// A primitive of the current batch before setup.
struct PendingPrim {
  PrimKind kind;
  uint8_t sub;      // 0: a triangle; a quad's halves: 1: v0 v1 v2, 2: v0 v2 v3 (both flat-shaded from v3)
  uint32_t vertex;  // first vertex of the primitive in its vertex table
  uint32_t state;
};

// A triangle primitive's corners in set-up order and its provoking vertex,
// by PendingPrim::sub, from the DrawList's vertex table.
inline TriangleCorners corners_of(const DrawList& dl, const PendingPrim& p) {
  const Vertex* base = &dl.vertices()[p.vertex];
  return {{base, base + (p.sub == 2 ? 2 : 1), base + (p.sub == 2 ? 3 : 2)}, base + (p.sub == 0 ? 2 : 3)};
}

// A quad's halves are drawn together only inside one chunk of this many
// primitives of a batch, so the pairs (and RasterStats::paired_quads) are the
// same in both schedules and for every thread count.
constexpr size_t kPairChunk = 2048;
// Lines handed to a batch kernel at once (LineBatchFn): enough to fill its
// passes with short lines' pixels.
constexpr int kLineRun = 64;
constexpr uint32_t kLinePrefetchAhead = 4;  // bin entries
// A bin entry is (kind << kKindShift) | index into the batch's set-ups. A
// primitive's entry has its PrimKind; Quad entries are the two triangles of
// a quad that a quad kernel draws together (the index is the first's set-up,
// the second's is the next).
enum class BinKind : uint32_t { Triangle, Line, Point, Quad };
constexpr uint32_t kKindShift = 30;
constexpr uint32_t kIndexMask = (1u << kKindShift) - 1;
static_assert(kMaxBatchPrimitives <= (size_t(1) << kKindShift), "bin entries must hold any batch index");
static_assert(uint32_t(BinKind::Quad) < (1u << (32 - kKindShift)), "bin entries must hold every kind");
static_assert(uint32_t(BinKind::Triangle) == uint32_t(PrimKind::Triangle) &&
              uint32_t(BinKind::Line) == uint32_t(PrimKind::Line) &&
              uint32_t(BinKind::Point) == uint32_t(PrimKind::Point));

// The batch tables: bulk blocks, so that the large ones are huge pages (on
// the project's virtual machines a 4 KB page's first touch costs about
// 16 us: 36 ms for a 32,768-primitive batch's set-ups, in a process that
// draws one frame).
template <class T>
using BatchVector = std::vector<T, BulkAllocator<T>>;

// One batch's bin entries, gathered as (bin, entry) pairs in submission order
// and then sorted by bin: a counting sort, stable, so that each bin keeps
// submission order. Bin k's entries are ids[offsets[k], offsets[k + 1]).
struct Bins {
  BatchVector<std::pair<uint32_t, uint32_t>> scratch;  // (bin, entry)
  BatchVector<uint32_t> ids;                           // entries by bin: (kind << kKindShift) | set-up index
  std::vector<uint32_t> offsets;                       // per bin, into ids (size bins + 1)
  std::vector<uint32_t> cursor;

  void sort(size_t bins) {
    offsets.assign(bins + 1, 0);
    for (const auto& e : scratch) ++offsets[e.first + 1];
    for (size_t k = 0; k < bins; ++k) offsets[k + 1] += offsets[k];
    ids.resize(scratch.size());
    cursor.assign(offsets.begin(), offsets.end() - 1);
    for (const auto& e : scratch) ids[cursor[e.first]++] = e.second;
  }
};

// One batch's set-ups, by kind.
struct Setups {
  BatchVector<TriangleSetup> triangles;
  BatchVector<LineSetup> lines;
  BatchVector<PointSetup> points;

  const PixelRect& box(PrimKind k, uint32_t index) const {
    switch (k) {
      case PrimKind::Triangle:
        return triangles[index].box;
      case PrimKind::Line:
        return lines[index].box;
      default:
        return points[index].box;
    }
  }
};

// What every raster thread of one rasterize() call reads and none writes
// (but `reported`, which only the calling thread touches).
struct Frame {
  const DrawList& dl;
  Framebuffer& fb;
  const RasterOptions& opt;
  const SetupFunctions& setup;
  int ts, tiles_x, tiles_y;
  // Looked up, not divided: four integer divisions a primitive were a third
  // of the binning in a line-bundle frame's profile.
  std::vector<int> tile_of_x, tile_of_y;  // a pixel column's (row's) tile: x / ts
  std::vector<StateKernels> kernels;      // per DrawList state
  std::vector<uint8_t> drop_zero_alpha;   // per DrawList state: zero-alpha triangles change nothing
  bool states_sign_safe = false;          // no state can write a -0 (float framebuffers)
  bool start_sign_clean = false;          // the framebuffer held no -0 or NaN at the start
  uint64_t total_primitives = 0;          // as RasterStats counts them (a quad is two triangles)
  uint64_t reported = 0;                  // progress told so far

  Frame(const DrawList& dl, Framebuffer& fb, const RasterOptions& opt);

  const Texture* texture_of(const PipelineState& st) const {
    if (!st.texture_enable || st.texture == kNoTexture || st.texture >= dl.textures().size()) return nullptr;
    return &dl.texture(st.texture);
  }
  // Tells opt.progress, if it is set and `done` is news.
  void report(uint64_t done) {
    if (!opt.progress || done <= reported) return;
    reported = done;
    opt.progress(done, total_primitives);
  }
};

// Primitives [first, last) of one drawing command in order, each given to fn
// as a PendingPrim (a quad as its two halves, two primitives); other
// commands give none.
template <class Fn>
void for_each_primitive_in(const Command& c, uint32_t state, uint64_t first, uint64_t last, Fn&& fn) {
  switch (c.op) {
    case Op::Triangles:
      for (uint64_t k = first; k < last; ++k) fn(PendingPrim{PrimKind::Triangle, 0, uint32_t(c.index + 3 * k), state});
      break;
    case Op::Quads:
      for (uint64_t k = first; k < last; ++k)
        fn(PendingPrim{PrimKind::Triangle, uint8_t(1 + (k & 1)), uint32_t(c.index + 4 * (k >> 1)), state});
      break;
    case Op::Lines:
      for (uint64_t k = first; k < last; ++k) fn(PendingPrim{PrimKind::Line, 0, uint32_t(c.index + 2 * k), state});
      break;
    case Op::Points:
      for (uint64_t k = first; k < last; ++k) fn(PendingPrim{PrimKind::Point, 0, uint32_t(c.index + k), state});
      break;
    default:
      break;
  }
}

// How many primitives command c holds.
inline uint64_t primitives_of(const Command& c) {
  const uint64_t n = c.count;
  switch (c.op) {
    case Op::Triangles:
      return (n + 2) / 3;
    case Op::Quads:
      return 2 * ((n + 3) / 4);
    case Op::Lines:
      return (n + 1) / 2;
    case Op::Points:
      return n;
    default:
      return 0;
  }
}

// The primitives of one drawing command in order.
template <class Fn>
void for_each_primitive(const Command& c, uint32_t state, Fn&& fn) {
  for_each_primitive_in(c, state, 0, primitives_of(c), fn);
}

// Walks the DrawList in submission order, gathering its primitives into
// `pending` in batches of at most `batch` primitives: flush() takes each
// batch (and leaves `pending` empty), at the end, at a full batch and before
// each Clear, which clear(ClearValues) then applies.
template <class Flush, class OnClear>
void for_each_batch(const DrawList& dl, BatchVector<PendingPrim>& pending, size_t batch, Flush&& flush,
                    OnClear&& clear) {
  auto push = [&](const PendingPrim& p) {
    pending.push_back(p);
    if (pending.size() >= batch) flush();
  };
  uint32_t state = 0;
  for (const Command& c : dl.commands()) {
    if (c.op == Op::Clear) {
      flush();
      clear(dl.clears()[c.index]);
    } else if (c.op == Op::SetState) {
      state = c.index;
    } else {
      for_each_primitive(c, state, push);  // textures are immutable and live in the DrawList
    }
  }
  flush();
}

// Whether primitive i of a batch and the next are the two halves of a quad
// that a fast path draws in one pass.
inline bool pairable(const Frame& f, const PendingPrim* batch, size_t i, size_t n) {
  const PendingPrim& p = batch[i];
  const size_t chunk_end = std::min(n, (i / kPairChunk + 1) * kPairChunk);
  return p.sub == 1 && i + 1 < chunk_end && batch[i + 1].sub == 2 && batch[i + 1].vertex == p.vertex &&
         f.kernels[p.state].triangle != nullptr;
}

// Sets up primitive p into slot `index` of its kind's table. False when it
// is culled, or dropped as changing nothing (then `dropped` is set).
inline bool setup_primitive(const Frame& f, const PendingPrim& p, uint32_t index, Setups& out, bool& dropped) {
  const PipelineState& st = f.dl.states()[p.state];
  switch (p.kind) {
    case PrimKind::Triangle: {
      const TriangleCorners k = corners_of(f.dl, p);
      TriangleSetup& t = out.triangles[index];
      if (!f.setup.triangle(k.v, *k.provoking, st, f.texture_of(st), f.fb.width(), f.fb.height(), p.state, t))
        return false;
      if (f.drop_zero_alpha[p.state] && zero_alpha(t)) {
        dropped = true;
        return false;
      }
      return true;
    }
    case PrimKind::Line: {
      const LineVertex* v = &f.dl.line_vertices()[p.vertex];
      return f.setup.line(v[0], v[1], st, f.fb.width(), f.fb.height(), p.state, out.lines[index]);
    }
    case PrimKind::Point:
      return f.setup.point(f.dl.line_vertices()[p.vertex], st, f.fb.width(), f.fb.height(), p.state, out.points[index]);
  }
  return false;
}

// What set-up made of a batch's primitive, in a per-primitive byte (the
// schedules keep their own bits beside these).
enum SetupFate : uint8_t {
  kKept = 1,     // set up and kept
  kDropped = 2,  // set up and dropped as changing nothing (zero_alpha())
};

// Whether LaneSetups sets a primitive up in lanes (triangles and smooth
// lines) rather than at once: an aliased line's or a point's set-up is
// short, and through the lanes L aliased lost 4-5 %.
inline bool set_up_in_lanes(const Frame& f, const PendingPrim& p) {
  return p.kind == PrimKind::Triangle || (p.kind == PrimKind::Line && f.dl.states()[p.state].line_smooth);
}

// Sets up the primitives handed to add(), each into its slot of its kind's
// table, and marks fate[i] (i its index in the batch) kKept or kDropped, or
// neither when culled. Triangles and lines wait to be set up kSetupLanes at
// a time (SetupFunctions::triangles and lines), so a fate is known only
// after finish(). The set-ups are the ones setup_primitive() makes.
class LaneSetups {
 public:
  LaneSetups(const Frame& f, Setups& s, uint8_t* fate) : f_(f), s_(s), fate_(fate) {}

  void add(const PendingPrim& p, size_t i, uint32_t slot) {
    if (!set_up_in_lanes(f_, p)) {
      bool dropped = false;  // only triangles are dropped
      if (setup_primitive(f_, p, slot, s_, dropped)) fate_[i] |= kKept;
      return;
    }
    const PipelineState& st = f_.dl.states()[p.state];
    if (p.kind == PrimKind::Line) {
      if (line_lanes_ == kSetupLanes) finish_lines();
      line_in_[line_lanes_] = {&f_.dl.line_vertices()[p.vertex], &st, p.state};
      line_out_[line_lanes_] = &s_.lines[slot];
      line_index_[line_lanes_++] = i;
      return;
    }
    if (triangle_lanes_ == kSetupLanes) finish_triangles();
    const TriangleCorners k = corners_of(f_.dl, p);
    // Its corners are read when the lanes are full: fetched from here on.
    __builtin_prefetch(k.v[0]);
    __builtin_prefetch(reinterpret_cast<const char*>(k.v[2] + 1) - 1);
    triangle_in_[triangle_lanes_] = {k, &st, f_.texture_of(st), p.state};
    triangle_out_[triangle_lanes_] = &s_.triangles[slot];
    triangle_index_[triangle_lanes_++] = i;
  }

  void finish() {
    finish_triangles();
    finish_lines();
  }

 private:
  void finish_lines() {
    if (line_lanes_ == 0) return;
    const unsigned kept = f_.setup.lines(line_in_, line_lanes_, f_.fb.width(), f_.fb.height(), line_out_);
    for (int k = 0; k < line_lanes_; ++k)
      if ((kept >> k) & 1) fate_[line_index_[k]] |= kKept;
    line_lanes_ = 0;
  }

  void finish_triangles() {
    if (triangle_lanes_ == 0) return;
    const unsigned kept =
        f_.setup.triangles(triangle_in_, triangle_lanes_, f_.fb.width(), f_.fb.height(), triangle_out_);
    for (int k = 0; k < triangle_lanes_; ++k) {
      if (!((kept >> k) & 1)) continue;
      const bool drop = f_.drop_zero_alpha[triangle_in_[k].state] && zero_alpha(*triangle_out_[k]);
      fate_[triangle_index_[k]] |= drop ? kDropped : kKept;
    }
    triangle_lanes_ = 0;
  }

  const Frame& f_;
  Setups& s_;
  uint8_t* fate_;
  TriangleInput triangle_in_[kSetupLanes];
  TriangleSetup* triangle_out_[kSetupLanes];
  size_t triangle_index_[kSetupLanes];
  int triangle_lanes_ = 0;
  LineInput line_in_[kSetupLanes];
  LineSetup* line_out_[kSetupLanes];
  size_t line_index_[kSetupLanes];
  int line_lanes_ = 0;
};

// Joins the second half of a quad into the first when their planes are the
// same bits (TriangleSetup::paired): true then, and the first is drawn alone.
inline bool join_halves(TriangleSetup& a, const TriangleSetup& second) {
  if (!same_attributes(a, second)) return false;
  a.paired = true;
  std::copy(second.ea, second.ea + 3, a.ea2);
  std::copy(second.eb, second.eb + 3, a.eb2);
  std::copy(second.ec, second.ec + 3, a.ec2);
  a.box = bounding(a.box, second.box);
  return true;
}

// The first two cache lines of a line's set-up (all an aliased line reads;
// the smooth run kernel fetches the rest itself), a few bin entries ahead: a
// tile's lines are scattered over its batch's set-ups, which outgrow the L2,
// and the first read of each missed.
inline void prefetch_line(const Setups& s, uint32_t id) {
  if (BinKind(id >> kKindShift) != BinKind::Line) return;
  const char* p = reinterpret_cast<const char*>(&s.lines[id & kIndexMask]);
  __builtin_prefetch(p);
  __builtin_prefetch(p + 64);
}

// Draws bin entries ids[begin, end) in order, clipped to `clip`; returns the
// fragments, and adds to `fast` the primitives a fast kernel drew.
inline uint64_t draw_bin(const Frame& f, const Setups& s, const uint32_t* ids, uint32_t begin, uint32_t end,
                         const PixelRect& clip, uint64_t& fast) {
  Framebuffer& fb = f.fb;
  uint64_t nf = 0;
  for (uint32_t e = begin; e < end; ++e) {
    if (e + kLinePrefetchAhead < end) prefetch_line(s, ids[e + kLinePrefetchAhead]);
    const uint32_t id = ids[e];
    const uint32_t index = id & kIndexMask;
    switch (BinKind(id >> kKindShift)) {
      case BinKind::Triangle: {
        const TriangleSetup& t = s.triangles[index];
        const PipelineState& st = f.dl.states()[t.state];
        const StateKernels& sk = f.kernels[t.state];
        if (sk.triangle != nullptr) {
          nf += sk.triangle(t, st, f.texture_of(st), sk.taps, fb, clip);
          ++fast;
        } else {
          nf += raster_triangle_reference(t, st, f.texture_of(st), fb, clip);
        }
        break;
      }
      case BinKind::Line: {
        const LineSetup& l = s.lines[index];
        const PipelineState& st = f.dl.states()[l.state];
        if (LineBatchFn fn = f.kernels[l.state].lines) {
          // The run of lines that follows and that this kernel draws, at
          // once. The run may cross states: the kernel reads only its class
          // (blend, depth, format), and the table gives it to a state only
          // if it draws that state's lines.
          const LineSetup* run[kLineRun] = {&l};
          int count = 1;
          for (; count < kLineRun && e + 1 < end; ++count, ++e) {
            const uint32_t next = ids[e + 1];
            if (BinKind(next >> kKindShift) != BinKind::Line) break;
            const LineSetup& nl = s.lines[next & kIndexMask];
            if (f.kernels[nl.state].lines != fn) break;
            run[count] = &nl;
          }
          nf += fn(run, count, st, fb, clip);
          fast += uint64_t(count);
        } else if (LineRasterFn fn = f.kernels[l.state].line) {
          nf += fn(l, st, fb, clip);
          ++fast;
        } else {
          nf += raster_line(l, st, fb, clip);
        }
        break;
      }
      case BinKind::Quad: {
        const TriangleSetup& t = s.triangles[index];
        const PipelineState& st = f.dl.states()[t.state];
        const StateKernels& sk = f.kernels[t.state];
        nf += sk.quad(t, s.triangles[index + 1], st, f.texture_of(st), sk.taps, fb, clip);
        fast += 2;
        break;
      }
      case BinKind::Point: {
        const PointSetup& p = s.points[index];
        nf += raster_point(p, f.dl.states()[p.state], fb, clip);
        break;
      }
    }
  }
  return nf;
}

// The two schedules (RasterSchedule); each returns the call's statistics.
RasterStats rasterize_tiles(Frame& f, int threads);
RasterStats rasterize_cells(Frame& f, int threads);

}  // namespace refsplat::detail
