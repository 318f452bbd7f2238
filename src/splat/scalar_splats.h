// Scalar splatting: one splat per selected point, in drawing order, as the
// thesis's base classes draw them (6.8): constant squares, linear polygons,
// Gaussian triangle meshes or footprint-textured squares. Splats face the
// viewer (parallel to the image plane in orthographic views; normal along
// the ray through the centre in perspective) and are sized in grid units.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/drawlist.h"
#include "splat/scene.h"
#include "volume/colormap.h"
#include "volume/field.h"

namespace refsplat {

struct ScalarSplatConfig {
  SplatKind kind = SplatKind::Texture;
  OpticalModel model = OpticalModel::Over;
  const Kernel* kernel = nullptr;
  double splat_size = 1.0;      // grid units
  double texture_extent = 1.0;  // half-width of the textured square, grid units
  uint32_t texture = kNoTexture;
  float opacity_scale = 1.0f;
};

// What every splat and bundle is drawn with: depth test LESS without depth
// writes ("test but do not set", thesis 5.2) and over blending.
PipelineState translucent_state();

// The pipeline state the splats are drawn with (depth test without depth
// writes, thesis 5.2; blending per optical model; texturing for Texture).
PipelineState scalar_splat_state(const ScalarSplatConfig& cfg);

// Appends the state and the splats of `order` (grid indices) to dl. Runs in
// parallel over chunks; the DrawList is the same for every thread count.
// Returns the number of splats emitted (points behind a perspective eye are
// skipped).
size_t emit_scalar_splats(DrawList& dl, const Grid& grid, const Field& scalar, const std::vector<uint32_t>& order,
                          const Camera& camera, const TransferFunction& tf, const ScalarSplatConfig& cfg,
                          int threads = 0);

// The splat's orientation: unit vectors spanning its plane, u towards the
// image's right, v towards its top.
void splat_basis(const Camera& camera, const glm::dvec3& centre, glm::dvec3& u, glm::dvec3& v);

}  // namespace refsplat
