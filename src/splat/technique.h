// The technique seam (DESIGN.md): every technique is one type with
//
//   static T prepare(const TechniqueInputs&, Selection&);  // once per scene
//   size_t emit(DrawList&, const FrameInputs&) const;        // once per frame
//
// prepare builds what does not change between frames (texture tables,
// transfer functions, reference magnitudes) and adds the fields the
// technique reads to the selection, so points where they are missing are
// never handed to it; emit appends one frame's state changes and primitives
// for the points, in their order, and returns the splats it drew. The frame
// driver knows the techniques only through splat/techniques.h.
#pragma once

#include <cstddef>

#include "raster/drawlist.h"
#include "scene/scene.h"
#include "splat/kernels.h"
#include "volume/camera.h"
#include "volume/colormap.h"
#include "volume/field.h"
#include "volume/selection.h"
#include "volume/splat_points.h"

namespace refsplat {

// What a technique is prepared from. The references outlive the technique.
struct TechniqueInputs {
  const Scene& scene;
  const Volume& volume;
  const Field& scalar;          // the scene's scalar (what the octree ranges and selection use)
  const TransferFunction& tf;   // its transfer function
  const Kernel& kernel;         // the scene's reconstruction kernel
  // For a volume that is a window of a larger one (Grid::window): every
  // field's summary over the whole, for what a technique takes from the
  // whole field. Null: the volume is whole.
  const FieldSummaries* whole = nullptr;
};

// A field's value range and largest magnitude over the whole volume: from
// in.whole when the volume is a window, else from the field itself.
std::optional<std::pair<float, float>> whole_value_range(const TechniqueInputs& in, const Field& scalar);
double whole_largest_magnitude(const TechniqueInputs& in, const Field& vectors);

// What a technique draws one frame from.
struct FrameInputs {
  const Camera& camera;
  const SplatPoints& points;  // the selected points, first to draw first
  int frame;                  // for animated techniques
  int threads;                // 0 = all cores
};

// The vector field a vector technique names; throws std::invalid_argument
// when it is absent or not a vector.
const Field& scene_vector_field(const TechniqueInputs& in);

}  // namespace refsplat
