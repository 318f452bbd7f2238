// Generators build their primitives in parallel, one part per chunk of
// kSplatChunk splat points, and the DrawList takes the parts in traversal
// order, so the DrawList does not depend on the thread count. The copy into
// the DrawList is parallel too: done serially (with its first touch of the
// DrawList's pages) it was a quarter of a tornado line-bundle frame.
#pragma once

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <span>
#include <vector>

#include "splat/splat_common.h"
#include "util/threads.h"

namespace refsplat::detail {

template <class Table>
size_t total_size(const std::vector<Table>& parts) {
  size_t n = 0;
  for (const Table& p : parts) n += p.size();
  return n;
}

// Copies the parts, in order, into `out` (total_size(parts) elements) and
// frees them. Run it inside the caller's task arena.
template <class Table, class T>
void move_parts_into(std::vector<Table>& parts, std::span<T> out) {
  std::vector<size_t> offset(parts.size(), 0);
  size_t at = 0;
  for (size_t c = 0; c < parts.size(); ++c) offset[c] = at, at += parts[c].size();
  tbb::parallel_for(size_t(0), parts.size(), [&](size_t c) {
    std::copy(parts[c].begin(), parts[c].end(), out.begin() + std::ptrdiff_t(offset[c]));
    Table().swap(parts[c]);
  });
}

// Builds the primitives of `count` splat points on `threads` threads:
// fill(begin, end, part) appends the primitives of points [begin, end) to
// `part` and returns how many splats it drew; append(n) returns the
// DrawList's room for n entries. Returns the splats drawn.
template <class Table, class Fill, class Append>
size_t build_in_chunks(size_t count, int threads, Fill&& fill, Append&& append) {
  std::vector<Table> parts((count + kSplatChunk - 1) / kSplatChunk);
  std::vector<size_t> drawn(parts.size(), 0);
  tbb::task_arena arena(resolve_threads(threads));
  arena.execute([&] {
    tbb::parallel_for(size_t(0), parts.size(), [&](size_t c) {
      drawn[c] = fill(c * kSplatChunk, std::min(count, (c + 1) * kSplatChunk), parts[c]);
    });
  });
  const auto out = append(total_size(parts));
  arena.execute([&] { move_parts_into(parts, out); });
  size_t n = 0;
  for (size_t d : drawn) n += d;
  return n;
}

}  // namespace refsplat::detail
