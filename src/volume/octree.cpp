#include "volume/octree.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "util/threads.h"

namespace refsplat {

namespace {

// Spreads the low 21 bits of v so that bit b moves to bit 3b.
uint64_t spread3(uint32_t v) {
  uint64_t x = v & 0x1fffff;
  x = (x | (x << 32)) & 0x1f00000000ffffull;
  x = (x | (x << 16)) & 0x1f0000ff0000ffull;
  x = (x | (x << 8)) & 0x100f00f00f00f00full;
  x = (x | (x << 4)) & 0x10c30c30c30c30c3ull;
  x = (x | (x << 2)) & 0x1249249249249249ull;
  return x;
}

}  // namespace

uint64_t Octree::node_id(int level, uint32_t x, uint32_t y, uint32_t z) {
  return (uint64_t(level) << 58) | spread3(x) | (spread3(y) << 1) | (spread3(z) << 2);
}

Octree::Octree(const Grid& grid, std::vector<const Field*> range_fields, int threads) : grid_(&grid) {
  const auto& d = grid.dims();
  for (int level = 0;; ++level) {
    const std::array<int, 3> ld{(d[0] + (1 << level) - 1) >> level, (d[1] + (1 << level) - 1) >> level,
                                (d[2] + (1 << level) - 1) >> level};
    level_dims_.push_back(ld);
    if (ld[0] == 1 && ld[1] == 1 && ld[2] == 1) {
      top_ = level;
      break;
    }
  }
  for (const Field* f : range_fields) {
    if (f == nullptr || f->kind != FieldKind::Scalar || f->data.size() != grid.point_count())
      throw std::invalid_argument("octree ranges need scalar fields on the octree's grid");
  }
  fields_ = std::move(range_fields);
  ranges_.resize(fields_.size());
  const int nthreads = resolve_threads(threads);
  tbb::task_arena arena(nthreads);
  constexpr float inf = std::numeric_limits<float>::infinity();
  for (size_t s = 0; s < fields_.size(); ++s) {
    const std::vector<float>& v = fields_[s]->data;
    auto& levels = ranges_[s];
    levels.resize(size_t(top_) + 1);
    for (int level = 1; level <= top_; ++level) {
      const auto& ld = level_dims_[size_t(level)];
      std::vector<float>& out = levels[size_t(level)];
      out.assign(2 * size_t(ld[0]) * size_t(ld[1]) * size_t(ld[2]), 0.0f);
      arena.execute([&] {
        tbb::parallel_for(0, ld[2], [&](int z) {
          for (int y = 0; y < ld[1]; ++y)
            for (int x = 0; x < ld[0]; ++x) {
              float lo = inf, hi = -inf;
              for (int c = 0; c < 8; ++c) {
                const int cx = 2 * x + (c & 1), cy = 2 * y + ((c >> 1) & 1), cz = 2 * z + (c >> 2);
                if (!exists(level - 1, cx, cy, cz)) continue;
                if (level == 1) {
                  const float val = v[grid.index(cx, cy, cz)];
                  if (val == val) {  // not missing
                    lo = val < lo ? val : lo;
                    hi = val > hi ? val : hi;
                  }
                } else {
                  const float* r = range(int(s), level - 1, cx, cy, cz);
                  lo = r[0] < lo ? r[0] : lo;
                  hi = r[1] > hi ? r[1] : hi;
                }
              }
              float* o = &out[2 * ((size_t(z) * size_t(ld[1]) + size_t(y)) * size_t(ld[0]) + size_t(x))];
              o[0] = lo;
              o[1] = hi;
            }
        });
      });
    }
  }
}

int Octree::slot(const Field& f) const {
  for (size_t s = 0; s < fields_.size(); ++s)
    if (fields_[s] == &f) return int(s);
  return -1;
}

size_t Octree::memory_bytes() const {
  size_t n = sizeof(*this) + level_dims_.size() * sizeof(level_dims_[0]);
  for (const auto& levels : ranges_)
    for (const auto& r : levels) n += r.size() * sizeof(float);
  return n;
}

}  // namespace refsplat
