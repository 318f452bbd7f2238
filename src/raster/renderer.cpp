// Tile-parallel rasterization in the manner of a binning renderer:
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
#include "raster/renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "raster/fast_paths_p.h"
#include "raster/noop_fragments_p.h"
#include "raster/setup_functions_p.h"
#include "raster/texture_taps_p.h"
#include "raster/tile_raster_p.h"
#include "util/bulk_allocator.h"
#include "util/fp_env.h"
#include "util/threads.h"

namespace refsplat {

const char* to_string(RasterPath p) {
  switch (p) {
    case RasterPath::Reference:
      return "reference";
    case RasterPath::Scalar:
      return "scalar";
    case RasterPath::Simd:
      return "simd";
    case RasterPath::Wide:
      return "wide";
  }
  return "?";
}

RasterPath raster_path_from_string(const std::string& name) {
  if (name == "reference") return RasterPath::Reference;
  if (name == "scalar") return RasterPath::Scalar;
  if (name == "simd") return RasterPath::Simd;
  if (name == "wide") return RasterPath::Wide;
  throw std::invalid_argument("unknown raster path '" + name + "' (known: reference, scalar, simd, wide)");
}

RasterPath raster_path_from_environment() {
  if (const char* v = std::getenv("REFSPLAT_RASTER_PATH"); v != nullptr && v[0] != '\0')
    return raster_path_from_string(v);
  const char* r = std::getenv("REFSPLAT_REFERENCE");
  if (r != nullptr && r[0] != '\0' && std::string(r) != "0") return RasterPath::Reference;
  return RasterPath::Wide;
}

RasterPath default_raster_path() {
  static const RasterPath path = raster_path_from_environment();
  return path;
}

namespace {

using detail::LineSetup;
using detail::PixelRect;
using detail::PointSetup;
using detail::PrimKind;
using detail::TriangleSetup;

// A primitive of the current batch before setup.
struct PendingPrim {
  PrimKind kind;
  uint8_t sub;      // 0: a triangle; a quad's halves: 1: v0 v1 v2, 2: v0 v2 v3 (both flat-shaded from v3)
  uint32_t vertex;  // first vertex of the primitive in its vertex table
  uint32_t state;
};

// Primitives set up and binned per task (one chunk of a batch).
constexpr size_t kBinChunk = 2048;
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

// A cache line of its own each: the two threads bin neighbouring chunks at
// once, and every push_back writes its vector's end pointer.
struct alignas(64) ChunkBins {
  std::vector<uint32_t> offsets;  // per tile, into ids (size tiles + 1)
  BatchVector<uint32_t> ids;      // (kind << 30) | index into the batch's setups
  BatchVector<std::pair<uint32_t, uint32_t>> scratch;  // (tile, id)
  std::vector<uint32_t> cursor;
};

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
  BatchVector<TriangleSetup> triangles;
  BatchVector<LineSetup> lines;
  BatchVector<PointSetup> points;
  std::vector<ChunkBins> bins;
  std::vector<WorkUnit> work;
  std::vector<uint64_t> tile_load;
};

class Rasterizer {
 public:
  Rasterizer(const DrawList& dl, Framebuffer& fb, const RasterOptions& opt, BatchBuffers& buffers)
      : dl_(dl),
        fb_(fb),
        opt_(opt),
        setup_(detail::setup_functions(opt.path)),
        pending_(buffers.pending),
        slot_(buffers.slot),
        triangles_(buffers.triangles),
        lines_(buffers.lines),
        points_(buffers.points),
        bins_(buffers.bins),
        work_(buffers.work),
        tile_load_(buffers.tile_load) {
    pending_.clear();
    ts_ = opt.tile_size;
    tiles_x_ = (fb.width() + ts_ - 1) / ts_;
    tiles_y_ = (fb.height() + ts_ - 1) / ts_;
    // Every binned box lies inside the framebuffer (clip_rect()), so its
    // tiles are looked up: four integer divisions a primitive were a third
    // of the binning in a line-bundle frame's profile.
    tile_of_x_.resize(size_t(fb.width()));
    tile_of_y_.resize(size_t(fb.height()));
    for (int x = 0; x < fb.width(); ++x) tile_of_x_[size_t(x)] = x / ts_;
    for (int y = 0; y < fb.height(); ++y) tile_of_y_[size_t(y)] = y / ts_;
    // Kernels are chosen once per state, not per pixel (fast_paths_p.h);
    // tap tables live with their textures and are built once per
    // (texture, wraps, border), however many states and frames share it.
    kernels_.resize(dl.states().size());
    for (size_t i = 0; i < dl.states().size(); ++i)
      kernels_[i] = detail::select_kernels(dl.states()[i], texture_of(dl.states()[i]), fb.format(), opt.path);
    // Never in the reference tier, which the others are tested against.
    drop_zero_alpha_.assign(dl.states().size(), 0);
    bool any_drop = false;
    if (opt.path != RasterPath::Reference && opt.drop_noop_triangles)
      for (size_t i = 0; i < dl.states().size(); ++i) {
        drop_zero_alpha_[i] = detail::zero_alpha_is_noop(dl.states()[i], texture_of(dl.states()[i]));
        any_drop = any_drop || drop_zero_alpha_[i];
      }
    // A float framebuffer must hold no -0 or NaN, and the DrawList must
    // not be able to write one (noop_fragments_p.h). The framebuffer
    // usually knows (it was cleared, or the last call could not write one);
    // otherwise its planes are scanned.
    if (fb.format() == ColorFormat::Float32) {
      const Framebuffer& known = fb;
      states_sign_safe_ = detail::all_states_sign_safe(dl);
      start_sign_clean_ = known.known_sign_clean();
      if (any_drop && states_sign_safe_ && !start_sign_clean_) start_sign_clean_ = detail::planes_sign_clean(known);
      if (!(states_sign_safe_ && start_sign_clean_)) drop_zero_alpha_.assign(dl.states().size(), 0);
    }
  }

  RasterStats run() {
    uint32_t state = 0;
    total_primitives_ = dl_.primitive_count();
    for (const Command& c : dl_.commands()) {
      switch (c.op) {
        case Op::Clear:
          flush();
          apply_clear(dl_.clears()[c.index]);
          break;
        case Op::SetState:
          state = c.index;
          break;
        case Op::UploadTexture:
          break;  // textures are immutable and live in the DrawList
        case Op::Triangles:
          for (uint32_t i = 0; i < c.count; i += 3) push({PrimKind::Triangle, 0, c.index + i, state});
          break;
        case Op::Quads:
          for (uint32_t i = 0; i < c.count; i += 4) {
            push({PrimKind::Triangle, 1, c.index + i, state});
            push({PrimKind::Triangle, 2, c.index + i, state});
          }
          break;
        case Op::Lines:
          for (uint32_t i = 0; i < c.count; i += 2) push({PrimKind::Line, 0, c.index + i, state});
          break;
        case Op::Points:
          for (uint32_t i = 0; i < c.count; ++i) push({PrimKind::Point, 0, c.index + i, state});
          break;
      }
    }
    flush();
    if (fb_.format() == ColorFormat::Float32) fb_.set_known_sign_clean(start_sign_clean_ && states_sign_safe_);
    return stats_;
  }

 private:
  const Texture* texture_of(const PipelineState& st) const {
    if (!st.texture_enable || st.texture == kNoTexture || st.texture >= dl_.textures().size()) return nullptr;
    return &dl_.texture(st.texture);
  }

  void push(const PendingPrim& p) {
    pending_.push_back(p);
    if (pending_.size() >= opt_.batch_primitives) flush();
  }

  void apply_clear(const ClearValues& c) {
    if (c.clear_color) fb_.clear_color(c.color);
    if (c.clear_depth) fb_.clear_depth(c.depth);
  }

  // Sets up primitive p of the batch into slot `index` of its kind's array.
  // False when it is culled, or dropped as changing nothing (then counted
  // in `dropped` too).
  bool setup(const PendingPrim& p, uint32_t index, uint64_t& dropped) {
    const PipelineState& st = dl_.states()[p.state];
    switch (p.kind) {
      case PrimKind::Triangle: {
        const Vertex* base = &dl_.vertices()[p.vertex];
        const Vertex* v[3];
        const Vertex* provoking;
        if (p.sub == 0) {
          v[0] = base, v[1] = base + 1, v[2] = base + 2, provoking = base + 2;
        } else if (p.sub == 1) {
          v[0] = base, v[1] = base + 1, v[2] = base + 2, provoking = base + 3;
        } else {
          v[0] = base, v[1] = base + 2, v[2] = base + 3, provoking = base + 3;
        }
        TriangleSetup& t = triangles_[index];
        if (!setup_.triangle(v, *provoking, st, texture_of(st), fb_.width(), fb_.height(), p.state, t)) return false;
        if (drop_zero_alpha_[p.state] && detail::zero_alpha(t)) {
          ++dropped;
          return false;
        }
        return true;
      }
      case PrimKind::Line: {
        const LineVertex* v = &dl_.line_vertices()[p.vertex];
        return setup_.line(v[0], v[1], st, fb_.width(), fb_.height(), p.state, lines_[index]);
      }
      case PrimKind::Point:
        return setup_.point(dl_.line_vertices()[p.vertex], st, fb_.width(), fb_.height(), p.state,
                                   points_[index]);
    }
    return false;
  }

  const PixelRect& box_of(PrimKind k, uint32_t index) const {
    switch (k) {
      case PrimKind::Triangle:
        return triangles_[index].box;
      case PrimKind::Line:
        return lines_[index].box;
      default:
        return points_[index].box;
    }
  }

  void flush() {
    if (pending_.empty()) return;
    const size_t n = pending_.size();
    // Slots in each kind's array, in submission order.
    slot_.resize(n);
    size_t nt = 0, nl = 0, np = 0;
    for (size_t i = 0; i < n; ++i) {
      switch (pending_[i].kind) {
        case PrimKind::Triangle:
          slot_[i] = uint32_t(nt++);
          break;
        case PrimKind::Line:
          slot_[i] = uint32_t(nl++);
          break;
        case PrimKind::Point:
          slot_[i] = uint32_t(np++);
          break;
      }
    }
    triangles_.resize(nt);
    lines_.resize(nl);
    points_.resize(np);
    const size_t chunks = (n + kBinChunk - 1) / kBinChunk;
    if (bins_.size() < chunks) bins_.resize(chunks);
    const size_t tiles = size_t(tiles_x_) * tiles_y_;
    std::vector<uint64_t> culled(chunks, 0), dropped(chunks, 0), paired(chunks, 0);

    tbb::parallel_for(size_t(0), chunks, [&](size_t k) {
      enforce_fp_environment();
      ChunkBins& b = bins_[k];
      b.scratch.clear();
      const size_t end = std::min(n, (k + 1) * kBinChunk);
      // Counted here and stored once: neighbouring chunks' counters share a
      // cache line, which the two threads would pass to and fro.
      uint64_t chunk_culled = 0, chunk_dropped = 0, chunk_paired = 0;
      auto bin_entry = [&](BinKind kind, uint32_t index, const PixelRect& r) {
        const uint32_t id = (uint32_t(kind) << kKindShift) | index;
        const int tx0 = tile_of_x_[size_t(r.x0)], tx1 = tile_of_x_[size_t(r.x1)];
        const int ty1 = tile_of_y_[size_t(r.y1)];
        for (int ty = tile_of_y_[size_t(r.y0)]; ty <= ty1; ++ty)
          for (int tx = tx0; tx <= tx1; ++tx) b.scratch.push_back({uint32_t(ty * tiles_x_ + tx), id});
      };
      auto bin = [&](size_t i) { bin_entry(BinKind(pending_[i].kind), slot_[i], box_of(pending_[i].kind, slot_[i])); };
      // Drops the entries of primitive i, the last binned.
      auto unbin = [&](size_t i) {
        const uint32_t id = (uint32_t(pending_[i].kind) << kKindShift) | slot_[i];
        while (!b.scratch.empty() && b.scratch.back().second == id) b.scratch.pop_back();
      };
      for (size_t i = k * kBinChunk; i < end; ++i) {
        const PendingPrim& p = pending_[i];
        if (!setup(p, slot_[i], chunk_dropped)) {
          ++chunk_culled;
          continue;
        }
        // The two halves of a quad drawn by a fast path: set up the second
        // here too, and draw both in one pass: with the first's planes when
        // the two have the same bits (every tier), else with each pixel's
        // own triangle's (the SIMD tiers' quad kernels).
        const bool pairable = p.sub == 1 && i + 1 < end && pending_[i + 1].sub == 2 &&
                              pending_[i + 1].vertex == p.vertex && kernels_[p.state].triangle != nullptr;
        bin(i);
        if (!pairable) continue;
        ++i;
        if (!setup(pending_[i], slot_[i], chunk_dropped)) {
          ++chunk_culled;
          continue;
        }
        TriangleSetup& a = triangles_[slot_[i - 1]];
        const TriangleSetup& second = triangles_[slot_[i]];
        if (detail::same_attributes(a, second)) {
          a.paired = true;
          std::copy(second.ea, second.ea + 3, a.ea2);
          std::copy(second.eb, second.eb + 3, a.eb2);
          std::copy(second.ec, second.ec + 3, a.ec2);
          a.box = detail::bounding(a.box, second.box);
          unbin(i - 1);  // and again with the joined box
          bin(i - 1);
        } else if (kernels_[p.state].quad != nullptr) {
          unbin(i - 1);
          bin_entry(BinKind::Quad, slot_[i - 1], detail::bounding(a.box, second.box));  // the second is the next slot
        } else {
          bin(i);
          continue;
        }
        ++chunk_paired;
      }
      culled[k] = chunk_culled, dropped[k] = chunk_dropped, paired[k] = chunk_paired;
      // Counting sort by tile; stable, so each bin keeps submission order.
      b.offsets.assign(tiles + 1, 0);
      for (const auto& e : b.scratch) ++b.offsets[e.first + 1];
      for (size_t t = 0; t < tiles; ++t) b.offsets[t + 1] += b.offsets[t];
      b.ids.resize(b.scratch.size());
      b.cursor.assign(b.offsets.begin(), b.offsets.end() - 1);
      for (const auto& e : b.scratch) b.ids[b.cursor[e.first]++] = e.second;
    });

    plan_work(chunks, tiles);
    std::vector<uint64_t> frags(work_.size(), 0), fast(work_.size(), 0);
    // One task per unit: the default partitioner would hand a heavy tile's
    // neighbouring strips to one thread together.
    tbb::parallel_for(tbb::blocked_range<size_t>(0, work_.size(), 1), [&](const tbb::blocked_range<size_t>& range) {
      for (size_t unit = range.begin(); unit != range.end(); ++unit) draw_unit(unit, chunks, frags, fast);
    }, tbb::simple_partitioner());

    stats_.primitives += n;
    stats_.batches += 1;
    if (opt_.progress) opt_.progress(stats_.primitives, total_primitives_);
    for (size_t c = 0; c < chunks; ++c) {
      stats_.culled += culled[c] - dropped[c];
      stats_.dropped += dropped[c];
    }
    for (uint64_t c : paired) stats_.paired_quads += c;
    for (size_t u = 0; u < work_.size(); ++u) {
      stats_.fragments += frags[u];
      stats_.fast_path_primitives += fast[u];
    }
    pending_.clear();
  }

  // The first two cache lines of a line's set-up (all an aliased line
  // reads; the smooth run kernel fetches the rest itself), a few bin
  // entries ahead: a tile's lines are scattered over its batch's set-ups,
  // which outgrow the L2, and the first read of each missed.
  void prefetch_line(uint32_t id) const {
    if (BinKind(id >> kKindShift) != BinKind::Line) return;
    const char* p = reinterpret_cast<const char*>(&lines_[id & ((1u << kKindShift) - 1)]);
    __builtin_prefetch(p);
    __builtin_prefetch(p + 64);
  }

  // Draws one work unit: its tile's bins, in submission order, clipped to its rows.
  void draw_unit(size_t unit, size_t chunks, std::vector<uint64_t>& frags, std::vector<uint64_t>& fast) {
    enforce_fp_environment();
    const WorkUnit& u = work_[unit];
    const size_t tile = u.tile;
    const int tx = int(tile % tiles_x_);
    const PixelRect clip{tx * ts_, u.y0, std::min(fb_.width(), (tx + 1) * ts_) - 1, u.y1};
    uint64_t nf = 0, nfast = 0;
    for (size_t k = 0; k < chunks; ++k) {
      const ChunkBins& b = bins_[k];
      const uint32_t end = b.offsets[tile + 1];
      for (uint32_t e = b.offsets[tile]; e < end; ++e) {
        if (e + kLinePrefetchAhead < end) prefetch_line(b.ids[e + kLinePrefetchAhead]);
        const uint32_t id = b.ids[e];
        const uint32_t index = id & ((1u << kKindShift) - 1);
        switch (BinKind(id >> kKindShift)) {
          case BinKind::Triangle: {
            const TriangleSetup& t = triangles_[index];
            const PipelineState& st = dl_.states()[t.state];
            const detail::StateKernels& sk = kernels_[t.state];
            if (sk.triangle != nullptr) {
              nf += sk.triangle(t, st, texture_of(st), sk.taps, fb_, clip);
              ++nfast;
            } else {
              nf += detail::raster_triangle_reference(t, st, texture_of(st), fb_, clip);
            }
            break;
          }
          case BinKind::Line: {
            const LineSetup& l = lines_[index];
            const PipelineState& st = dl_.states()[l.state];
            if (detail::LineBatchFn f = kernels_[l.state].lines) {
              // The run of lines that follows and that this kernel draws,
              // at once. The run may cross states: the kernel reads only
              // its class (blend, depth, format), and the table gives it
              // to a state only if it draws that state's lines.
              const LineSetup* run[kLineRun] = {&l};
              int count = 1;
              for (; count < kLineRun && e + 1 < end; ++count, ++e) {
                const uint32_t next = b.ids[e + 1];
                if (BinKind(next >> kKindShift) != BinKind::Line) break;
                const LineSetup& nl = lines_[next & ((1u << kKindShift) - 1)];
                if (kernels_[nl.state].lines != f) break;
                run[count] = &nl;
              }
              nf += f(run, count, st, fb_, clip);
              nfast += uint64_t(count);
            } else if (detail::LineRasterFn f = kernels_[l.state].line) {
              nf += f(l, st, fb_, clip);
              ++nfast;
            } else {
              nf += detail::raster_line(l, st, fb_, clip);
            }
            break;
          }
          case BinKind::Quad: {
            const TriangleSetup& t = triangles_[index];
            const PipelineState& st = dl_.states()[t.state];
            const detail::StateKernels& sk = kernels_[t.state];
            nf += sk.quad(t, triangles_[index + 1], st, texture_of(st), sk.taps, fb_, clip);
            nfast += 2;
            break;
          }
          case BinKind::Point: {
            const PointSetup& p = points_[index];
            nf += detail::raster_point(p, dl_.states()[p.state], fb_, clip);
            break;
          }
        }
      }
    }
    frags[unit] = nf;
    fast[unit] = u.first ? nfast : 0;  // a tile's primitives count once, however many strips draw it
  }

  // The raster tasks of one batch: a tile each, and heavy tiles cut into
  // strips of rows. A batch's primitives are neighbours in the octree order,
  // so most of its work falls in a few tiles; one task per tile left the
  // other threads idle at each batch's end (in the tornado splat frame the
  // largest tile, summed over the batches, was half the raster's work).
  // Strips are disjoint pixels, and each
  // walks its tile's bin in submission order, so every pixel still sees its
  // primitives in order: the image does not depend on the cut.
  void plan_work(size_t chunks, size_t tiles) {
    work_.clear();
    const int threads = tbb::this_task_arena::max_concurrency();
    uint64_t total = 0;
    tile_load_.assign(tiles, 0);
    for (size_t t = 0; t < tiles; ++t) {
      for (size_t k = 0; k < chunks; ++k) tile_load_[t] += bins_[k].offsets[t + 1] - bins_[k].offsets[t];
      total += tile_load_[t];
    }
    // A task of more than 1/(4 threads) of the batch's bin entries is cut.
    const uint64_t heavy = std::max<uint64_t>(1, total / (4 * uint64_t(threads)));
    for (size_t t = 0; t < tiles; ++t) {
      if (tile_load_[t] == 0) continue;
      const int y0 = int(t / tiles_x_) * ts_, y1 = std::min(fb_.height(), y0 + ts_) - 1;
      const int rows = y1 - y0 + 1;
      const uint64_t want = threads > 1 ? (tile_load_[t] + heavy - 1) / heavy : 1;
      const int strips = int(std::min<uint64_t>(want, uint64_t(std::max(1, rows / kMinStripRows))));
      for (int k = 0; k < strips; ++k)
        work_.push_back({uint32_t(t), y0 + rows * k / strips, y0 + rows * (k + 1) / strips - 1, k == 0});
    }
  }

  const DrawList& dl_;
  Framebuffer& fb_;
  RasterOptions opt_;
  int ts_, tiles_x_, tiles_y_;
  std::vector<int> tile_of_x_, tile_of_y_;  // a pixel column's (row's) tile: x / ts_
  std::vector<detail::StateKernels> kernels_;  // per DrawList state
  std::vector<uint8_t> drop_zero_alpha_;       // per DrawList state: zero-alpha triangles change nothing
  bool states_sign_safe_ = false;              // no state can write a -0 (float framebuffers)
  bool start_sign_clean_ = false;              // the framebuffer held no -0 or NaN at the start
  const detail::SetupFunctions& setup_;         // the tier's set-up copy
  BatchVector<PendingPrim>& pending_;
  BatchVector<uint32_t>& slot_;
  BatchVector<TriangleSetup>& triangles_;
  BatchVector<LineSetup>& lines_;
  BatchVector<PointSetup>& points_;
  std::vector<ChunkBins>& bins_;
  std::vector<WorkUnit>& work_;
  std::vector<uint64_t>& tile_load_;
  RasterStats stats_;
  uint64_t total_primitives_ = 0;  // as RasterStats counts them (a quad is two triangles)
};

}  // namespace

RasterStats rasterize(const DrawList& dl, Framebuffer& fb, const RasterOptions& options) {
  if (fb.width() != dl.width() || fb.height() != dl.height())
    throw std::invalid_argument("framebuffer is " + std::to_string(fb.width()) + "x" + std::to_string(fb.height()) +
                                " but the DrawList is " + std::to_string(dl.width()) + "x" +
                                std::to_string(dl.height()));
  if (options.tile_size < 4 || options.tile_size > kMaxTileSize)
    throw std::invalid_argument("tile size must be in 4.." + std::to_string(kMaxTileSize));
  if (options.batch_primitives < 1 || options.batch_primitives > kMaxBatchPrimitives)
    throw std::invalid_argument("batch size must be in 1..2^28 primitives");
  if (options.threads < 0 || options.threads > 1024) throw std::invalid_argument("thread count must be in 0..1024");
  enforce_fp_environment();
  const int threads = resolve_threads(options.threads);
  tbb::task_arena arena(threads);
  RasterStats stats;
  arena.execute([&] {
    thread_local BatchBuffers buffers;
    Rasterizer r(dl, fb, options, buffers);
    stats = r.run();
  });
  return stats;
}

}  // namespace refsplat
