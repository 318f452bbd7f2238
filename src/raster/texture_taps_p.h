// Bilinear tap tables (private header): for one texture, wrap pair and
// border colour, the 2x2 texels a LINEAR fetch reads, for every unwrapped
// index pair (i, j) in [-1, w - 1] x [-1, h - 1], with wrapping and the border
// colour built in. A fetch becomes one contiguous load of 4 * channels
// floats instead of four wrapped, bounds-checked reads (PERF-NOTES: this
// beat hardware gathers by about 35 %). The values are exactly those the
// reference path's fetch() reads, so filtering with them is bit-exact.
//
// Each entry holds one column's two taps, (i, j) then (i, j + 1), and the
// next column's entry follows it: the 4 * channels floats from entry(i, j)
// are (i, j) (i, j + 1) (i + 1, j) (i + 1, j + 1). A fetch's load is as
// before, and the table is half the size of one holding all four taps per
// entry, which matters where many textures are drawn in turn (VandS: 160
// icons).
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include "raster/texture.h"

namespace refsplat::detail {

struct TapTable {
  int width = 0, height = 0, channels = 0;
  int stride = 0;       // floats per entry (one column's two taps): 2 * channels
  int row_entries = 0;  // entries per row: columns -1 .. width
  std::vector<float> data;
  // Taps (i,j) (i,j+1) (i+1,j) (i+1,j+1), each `channels` values.
  const float* entry(int i, int j) const {
    return data.data() + (size_t(j + 1) * size_t(row_entries) + size_t(i + 1)) * size_t(stride);
  }
};

// Tables above this size are not built (the fast paths then fetch directly).
constexpr size_t kMaxTapTableBytes = size_t(8) << 20;

bool tap_table_fits(const Texture& tex);
TapTable build_tap_table(const Texture& tex, TexWrap wrap_s, TexWrap wrap_t, const Rgba& border);

// The tap tables of one texture, one per (wraps, border) it is sampled
// with, built on first use. A texture drawn in every frame of an animation
// is tabulated once, not once per rasterize() call. Thread-safe.
class TapCache {
 public:
  const TapTable* get(const Texture& tex, TexWrap wrap_s, TexWrap wrap_t, const Rgba& border);

 private:
  std::mutex mutex_;
  std::map<std::tuple<TexWrap, TexWrap, Rgba>, std::unique_ptr<TapTable>> tables_;
};

// The texture's table for the sampler, or nullptr when it has none or
// would not fit kMaxTapTableBytes.
const TapTable* tap_table_for(const Texture& tex, TexWrap wrap_s, TexWrap wrap_t, const Rgba& border);

}  // namespace refsplat::detail
