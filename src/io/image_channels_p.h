// Channels as read to RGBA (private to src/io, shared by the PNG reader and
// the image plugin): gray fills R, G and B; a missing alpha is 1.
#pragma once

#include <cstddef>

namespace refsplat::detail {

inline void expand_to_rgba(const float* values, int channels, size_t pixels, float* rgba) {
  for (size_t i = 0; i < pixels; ++i) {
    const float* s = values + i * size_t(channels);
    float* d = rgba + i * 4;
    d[0] = s[0];
    d[1] = channels >= 3 ? s[1] : s[0];
    d[2] = channels >= 3 ? s[2] : s[0];
    d[3] = channels == 4 ? s[3] : (channels == 2 ? s[1] : 1.0f);
  }
}

}  // namespace refsplat::detail
