#include "raster/texture_sample_p.h"
#include "raster/texture_taps_p.h"

namespace refsplat::detail {

bool tap_table_fits(const Texture& tex) {
  const size_t entries = size_t(tex.width() + 2) * size_t(tex.height() + 1);
  return entries * 2 * size_t(tex.channels()) * sizeof(float) <= kMaxTapTableBytes;
}

TapTable build_tap_table(const Texture& tex, TexWrap wrap_s, TexWrap wrap_t, const Rgba& border) {
  TapTable t;
  t.width = tex.width();
  t.height = tex.height();
  t.channels = tex.channels();
  t.stride = 2 * t.channels;
  t.row_entries = t.width + 2;
  t.data.resize(size_t(t.row_entries) * size_t(t.height + 1) * size_t(t.stride));
  for (int j = -1; j < t.height; ++j)
    for (int i = -1; i <= t.width; ++i) {
      float* e = t.data.data() + (size_t(j + 1) * size_t(t.row_entries) + size_t(i + 1)) * size_t(t.stride);
      const int is = wrap_index(i, wrap_s, t.width);
      const int j0 = wrap_index(j, wrap_t, t.height), j1 = wrap_index(j + 1, wrap_t, t.height);
      for (int c = 0; c < t.channels; ++c) {
        e[c] = fetch(tex, border, is, j0, c);
        e[t.channels + c] = fetch(tex, border, is, j1, c);
      }
    }
  return t;
}

const TapTable* TapCache::get(const Texture& tex, TexWrap wrap_s, TexWrap wrap_t, const Rgba& border) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<TapTable>& table = tables_[std::make_tuple(wrap_s, wrap_t, border)];
  if (table == nullptr) table = std::make_unique<TapTable>(build_tap_table(tex, wrap_s, wrap_t, border));
  return table.get();
}

const TapTable* tap_table_for(const Texture& tex, TexWrap wrap_s, TexWrap wrap_t, const Rgba& border) {
  if (tex.tap_cache() == nullptr || !tap_table_fits(tex)) return nullptr;
  return tex.tap_cache()->get(tex, wrap_s, wrap_t, border);
}

}  // namespace refsplat::detail
