// Generators build their primitives in parallel, one part per chunk of
// splats, and the DrawList takes the parts in traversal order. The copy is
// parallel too: done serially (with its first touch of the DrawList's
// pages) it was a quarter of a tornado line-bundle frame.
#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <span>
#include <vector>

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

}  // namespace refsplat::detail
