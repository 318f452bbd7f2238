// Which raster thread owns which pixels, for the cell schedule (private
// header; renderer.cpp, RasterSchedule::Cells).
//
// Each thread owns one run of whole rows, for the whole rasterize() call,
// the runs cut where the rows' estimated costs come nearest to each thread's
// even share (balanced_cuts()). The framebuffer is drawn in cells: bands of
// rows, each cut at the tile columns. Each thread walks the whole DrawList,
// sets up the primitives that may reach its rows and draws them there. No
// pixel, set-up or bin is written by one thread and read by another: on
// this project's machine the tile schedule (set-ups by chunk, drawing by
// tile, a barrier between) spent twice the set-up CPU time and 30 % more
// drawing time on two threads than on one in a texture-splat frame
// (docs/performance.md, "The cell schedule").
//
// The cuts fall on any row. Runs of whole cells (64 rows by a tile) left the
// two threads of the hair-splat frame 40 and 56 ms apart: a fifth of its
// work lay in one cell.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace refsplat::detail {

// The bands of rows the cells are cut from: a tile's rows in bands of at
// most `rows` (a divisor of the tile size), each band cut again where a
// thread's run begins, so that every band lies in one thread's rows. The
// first band of every tile row starts at that tile's first row, so a
// primitive's per-tile counts (RasterStats::fast_path_primitives) are kept
// once whatever the thread count.
class RowBands {
 public:
  // Bands of at most `max_rows` rows, at least four a thread where the image
  // is tall enough, also cut at `cuts` (rows, in 0..height).
  RowBands(int height, int tile_size, int threads, int max_rows, std::span<const int> cuts) {
    const int want = std::clamp(height / (4 * std::max(1, threads)), 1, std::max(1, max_rows));
    int rows = 1;
    for (int d = std::min(want, tile_size); d >= 1; --d)
      if (tile_size % d == 0) {
        rows = d;
        break;
      }
    for (int y = 0; y < height; y += rows) first_.push_back(y);
    for (int y : cuts)
      if (y > 0 && y < height) first_.push_back(y);
    std::sort(first_.begin(), first_.end());
    first_.erase(std::unique(first_.begin(), first_.end()), first_.end());
    first_.push_back(height);
  }
  int count() const { return int(first_.size()) - 1; }
  int first_row(int band) const { return first_[size_t(band)]; }
  int last_row(int band) const { return first_[size_t(band) + 1] - 1; }

 private:
  std::vector<int> first_;  // each band's first row, then the height
};

// The rows each of `threads` threads owns, by the rows' estimated costs:
// thread t owns rows cuts[t] .. cuts[t + 1] - 1 (cuts has threads + 1
// entries, 0 first and the height last), each cut where the running sum of
// costs comes nearest to its thread's even share. So a primitive is set up
// by two threads only where it crosses a cut, and the threads' loads differ
// by about one row's cost. Only which thread draws a pixel depends on the
// costs, never what is drawn there.
inline std::vector<int> balanced_cuts(std::span<const uint64_t> row_cost, int threads) {
  const size_t n = row_cost.size();
  std::vector<uint64_t> prefix(n + 1, 0);
  for (size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + row_cost[i] + 1;  // + 1: no row is free
  std::vector<int> cuts(size_t(threads) + 1, int(n));
  cuts[0] = 0;
  size_t begin = 0;
  for (int t = 1; t < threads; ++t) {
    // The cut nearest the share: prefix[end] within half a row of it.
    const uint64_t total = prefix[n], k = uint64_t(t), m = uint64_t(threads);
    const uint64_t share = total / m * k + total % m * k / m;  // floor(total * k / m), without overflow
    size_t end = size_t(std::lower_bound(prefix.begin() + std::ptrdiff_t(begin), prefix.end(), share) - prefix.begin());
    if (end > begin && share - prefix[end - 1] < prefix[end] - share) --end;
    end = std::min(end, n);
    cuts[size_t(t)] = int(end);
    begin = end;
  }
  return cuts;
}

// A range of rows (or columns) that holds every one a primitive's set-up can
// give it (its box, before clipping), from its vertices' coordinates lo..hi
// alone: [floor(lo - margin) - 1, floor(hi + margin) + 1], clamped to the
// framebuffer's 0..size-1. `margin` is 0 for a triangle (pixels whose centres
// lie between the snapped vertices), line_margin() for a line,
// point_margin() for a point. Empty (first > last) when the range misses
// the framebuffer. The set-up itself decides what is drawn: this range only
// decides which threads run it (CellOwners.* check that it holds the box).
//
// It is computed for every primitive of a call (once, in a pass that all
// threads then read), so it is float arithmetic without a floor() call
// (the baseline x86-64 build has no rounding instruction): lo and hi are
// clamped first to within size + 16 of the framebuffer, which keeps every
// value below 2^16 and its float error below 1/256 pixel, far inside the
// slack; a is then clamped to -2 or more, so floor(a) is int(a + 2) - 2.
struct Extent {
  int first, last;
  bool empty() const { return first > last; }
};

// lo and hi must not be NaN (callers test them); margin as extent_margin()
// gives it.
inline Extent conservative_extent(float lo, float hi, float margin, int size) {
  const float near = float(size) + 16.0f, top = float(size) + 1.0f;
  const float a = std::clamp(std::clamp(lo, -near, near) - margin, -2.0f, top);
  const float b = std::clamp(std::clamp(hi, -near, near) + margin, -2.0f, top);
  const int first = int(a + 2.0f) - 2 - 1, last = int(b + 2.0f) - 2 + 1;
  return {std::max(first, 0), std::min(last, size - 1)};
}

// A smooth line's box is the pixels from one left of its rectangle's corners
// (half its width from the segment) to one right; an aliased line's box
// reaches 0.5 w + 2 from its ends, w its width rounded (at most the width +
// 0.5, at least 1), with no pixel more, so the extent's own pixel of slack
// takes 1 of those 2. Each margin has 1/64 pixel to spare for the float
// rounding of the set-up's corners and of conservative_extent().
inline double line_margin(float line_width, bool smooth) {
  if (smooth) return 0.5 * double(line_width) * (1.0 + 1e-6) + 1.0 / 64;
  return 0.5 * std::max(double(line_width) + 0.5, 1.0) + 1.0 + 1.0 / 64;
}
// A point's square reaches half its size, rounded, at least 1.
inline double point_margin(float point_size) { return 0.5 * std::max(double(point_size) + 0.5, 1.0) + 1.0 / 64; }

// A margin as conservative_extent() takes it: rounded up to a float, and a
// NaN, negative, infinite or larger one as size + 8 (every pixel).
inline float extent_margin(double margin, int size) {
  const double cap = double(size) + 8.0;
  if (!(margin >= 0.0) || margin > cap) return float(cap);
  const float m = float(margin);
  return double(m) < margin ? std::nextafter(m, 2.0f * m + 1.0f) : m;
}

}  // namespace refsplat::detail
