// Scalar splatting: one splat per selected point, in drawing order, as the
// thesis's base classes draw them (6.8): constant squares, linear polygons,
// Gaussian triangle meshes or footprint-textured squares. Splats face the
// viewer (parallel to the image plane in orthographic views; normal along
// the ray through the centre in perspective) and are sized in grid units.
#pragma once

#include <cstdint>
#include <memory>

#include "raster/drawlist.h"
#include "splat/technique.h"
#include "volume/colormap.h"
#include "volume/field.h"
#include "volume/splat_points.h"

namespace refsplat {

struct ScalarSplatParams {
  SplatKind kind = SplatKind::Texture;
  OpticalModel model = OpticalModel::Over;
  const Kernel* kernel = nullptr;
  double splat_size = 1.0;      // grid units
  double texture_extent = 1.0;  // half-width of the textured square, grid units
  uint32_t texture = kNoTexture;
  float opacity_scale = 1.0f;
};

// The pipeline state the splats are drawn with (depth test without depth
// writes, thesis 5.2; blending per optical model; texturing for Texture).
PipelineState scalar_splat_state(const ScalarSplatParams& params);

// Appends the state and the splats of `points` to dl. Runs in parallel over
// chunks; the DrawList is the same for every thread count. Returns the
// number of splats emitted (points behind a perspective eye are skipped).
size_t emit_scalar_splats(DrawList& dl, const SplatPoints& points, const Field& scalar, const Camera& camera,
                          const TransferFunction& tf, const ScalarSplatParams& params, int threads = 0);

// The technique (splat/technique.h): the scene's scalar splatted with its
// transfer function, kernel and splat kind.
class ScalarSplatTechnique {
 public:
  static ScalarSplatTechnique prepare(const TechniqueInputs& in, Selection& selection);
  size_t emit(DrawList& dl, const FrameInputs& frame) const;

 private:
  const Field* scalar_ = nullptr;
  const TransferFunction* tf_ = nullptr;
  ScalarSplatParams params_;
  std::shared_ptr<const Texture> footprint_;  // for SplatKind::Texture, shared by every frame's DrawList
};

}  // namespace refsplat
