// HSV conversions for the generators' inner loops (private header): inline,
// so that a line bundle's per-line colours do not wait on a call each, and
// built with the project's floating-point flags (contraction off), so they
// give the bits of the public hsv_to_rgb() and jitter_hsv() in colormap.h,
// which call them.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

namespace refsplat::detail {

inline glm::vec3 hsv_to_rgb(glm::vec3 hsv) {
  float h = hsv.x - std::floor(hsv.x);
  const float s = std::clamp(hsv.y, 0.0f, 1.0f), v = std::clamp(hsv.z, 0.0f, 1.0f);
  h *= 6;
  const int i = std::min(5, int(h));
  const float f = h - float(i);
  const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  // The sector's (r, g, b) picked from (v, p, q, t) by a table, not by a
  // switch: a line bundle's jittered hues cross sectors at random, and the
  // switch's jump mispredicted often enough to be 4 % of a bundle frame.
  static constexpr unsigned char kPick[6][3] = {{0, 3, 1}, {2, 0, 1}, {1, 0, 3}, {1, 2, 0}, {3, 1, 0}, {0, 1, 2}};
  const float vpqt[4] = {v, p, q, t};
  const unsigned char* k = kPick[i < 0 ? 5 : i];  // (i < 0 only for a NaN hue: the switch's default)
  return {vpqt[k[0]], vpqt[k[1]], vpqt[k[2]]};
}

// Adds a jitter to an HSV colour: the hue wraps around, S and V clamp.
inline glm::vec3 jitter_hsv(glm::vec3 hsv, glm::vec3 delta) {
  float h = hsv.x + delta.x;
  h = h - std::floor(h);
  return {h, std::clamp(hsv.y + delta.y, 0.0f, 1.0f), std::clamp(hsv.z + delta.z, 0.0f, 1.0f)};
}

}  // namespace refsplat::detail
