// Line Bundles (thesis chapter 5): at each selected point, a bundle of short
// line segments placed at random in a unit cube, all along +z, stretched by
// the vector's magnitude, rotated so that z follows the vector, translated
// to the point with a small jitter, colour-jittered in HSV around a base
// colour, with a transparent tail and a slightly more transparent,
// optionally desaturated head; drawn back to front, depth-tested without
// depth writes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "raster/drawlist.h"
#include "volume/camera.h"
#include "volume/colormap.h"
#include "volume/field.h"

namespace refsplat {

struct LineBundleParams {
  int lines = 25;                 // nLines: segments per bundle
  bool smooth = true;             // smoothLines: anti-aliased lines
  float line_width = 1.0f;
  double splat_size = 1.0;        // the bundle's cube edge, in grid units
  double vec_scale = 1.0;         // VecScale: line length = splat_size * vec_scale * |v| / vec_reference
  double vec_reference = 0;       // the magnitude that gives full length; 0 = the data's largest
  double min_vec_length = 0;      // MinVecLength: bundles only where min <= |v| <= max
  double max_vec_length = 1e30;   // MaxVecLength
  glm::dvec3 vec_jitter{0.15, 0.15, 0.15};  // VecJitter: bundle translation jitter per axis, grid units
  glm::vec3 hsv_jitter{0.03f, 0.1f, 0.15f}; // HSVJitter: per-line jitter of hue, saturation, value
  glm::vec3 base_color{0.85f, 0.6f, 0.25f}; // BaseColor (homogeneous bundles)
  float opacity = 0.5f;           // BaseTrans as an opacity: alpha at the middle of a line
  double trans_scale = 0;         // TransScale: when > 0, alpha *= min(1, trans_scale |v| / vec_reference)
  bool head_and_tail = true;      // three vertices per line: tail alpha 0, head fades and desaturates
  float head_alpha = 0.7f;        // head alpha, as a fraction of the middle's
  float head_desaturation = 0.3f; // head saturation *= 1 - this
  bool lighting = false;          // ambient + diffuse from the line tangent (thesis 5.5)
  float ambient = 0.4f, diffuse = 0.9f;
  int table_size = 0;             // > 0: prebuilt bundles for this many quantised base colours
  uint64_t seed = 1;
};

// One bundle's segments in world space (for tests and other backends).
struct BundleLine {
  glm::dvec3 tail, middle, head;
  glm::vec4 tail_color, middle_color, head_color;
};

// Where colours come from: one base colour, or a colour map over a scalar.
struct BundleColoring {
  const Field* scalar = nullptr;  // colour-coded bundles when set
  const TransferFunction* tf = nullptr;
};

// The lines of the bundle at grid point p; empty when the vector is
// missing, zero, or outside [min_vec_length, max_vec_length].
std::vector<BundleLine> make_bundle(const Grid& grid, const Field& vectors, size_t p, const LineBundleParams& params,
                                    const BundleColoring& coloring, double vec_reference, const Camera& light);

// The largest magnitude of a vector field (the default vec_reference).
double largest_magnitude(const Field& vectors);

// Appends the state and the bundles of `order` to dl, in order, generated in
// parallel. Returns the number of bundles drawn.
size_t emit_line_bundles(DrawList& dl, const Grid& grid, const Field& vectors, const std::vector<uint32_t>& order,
                         const Camera& camera, const LineBundleParams& params, const BundleColoring& coloring,
                         int threads = 0);

}  // namespace refsplat
