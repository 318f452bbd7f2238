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
#include "splat/technique.h"
#include "scene/technique_params.h"
#include "volume/camera.h"
#include "volume/colormap.h"
#include "volume/field.h"
#include "volume/splat_points.h"

namespace refsplat {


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
std::vector<BundleLine> make_bundle(const Grid& grid, const Field& vectors, const SplatPoint& point,
                                    const LineBundleParams& params, const BundleColoring& coloring,
                                    double vec_reference, const Camera& light);

// Appends the state and the bundles of `points` to dl, in order, generated
// in parallel. Returns the number of bundles drawn.
size_t emit_line_bundles(DrawList& dl, const SplatPoints& points, const Field& vectors, const Camera& camera,
                         const LineBundleParams& params, const BundleColoring& coloring, int threads = 0);

// The technique (splat/technique.h): bundles along the scene's vector
// field, one base colour or colour-coded by the scene's scalar.
class LineBundleTechnique {
 public:
  static LineBundleTechnique prepare(const TechniqueInputs& in, Selection& selection);
  size_t emit(DrawList& dl, const FrameInputs& frame) const;

 private:
  const Field* vectors_ = nullptr;
  LineBundleParams params_;
  BundleColoring coloring_;
};

}  // namespace refsplat
