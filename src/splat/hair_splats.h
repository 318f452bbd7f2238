// Hair Splats (thesis chapter 7, SoSplatHairs): at each selected point a
// few curves ("hairs") of line segments. Hair h starts at a random place in
// the splat's box (per-axis jitter, from the splat's own random stream);
// segment ns goes Stiffness[ns] splat sizes along
//   unit(PercentNorm[ns] * unit(normal) + (1 - PercentNorm[ns]) * unit(vector)),
// both fields taken at the splat point. Vertex colours are
//   Root * RootBlend + VectorColor * VecBlend + Splat * SplatBlend + jitter
// in HSV (hue wraps, S and V clamp) or in RGB (section 7.4's remedy), the
// splat colour from the transfer function; alpha per vertex. In a hairy
// surface (7.3) a hair is drawn only where its start lies within `width` of
// the contour to first order, and its root is moved towards the surface.
// Drawn as smooth or aliased lines, depth-tested without depth writes.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "raster/drawlist.h"
#include "scene/technique_params.h"
#include "splat/technique.h"
#include "volume/camera.h"
#include "volume/colormap.h"
#include "volume/field.h"
#include "volume/splat_points.h"

namespace refsplat {

// What the hairs read. normal, vector, scalar and tf are required;
// gradient (the scalar's) only for a hairy surface.
struct HairFields {
  const Field* normal = nullptr;
  const Field* vector = nullptr;
  const Field* scalar = nullptr;  // the splat colour (through tf) and the contour's field
  const TransferFunction* tf = nullptr;
  const Field* gradient = nullptr;
};

// One hair in world space: segments + 1 vertices, root first.
struct Hair {
  std::vector<glm::dvec3> vertices;
  std::vector<glm::vec4> colors;  // RGBA
};

// The thesis's colour sum in HSV (h in turns): the hue wraps into [0, 1), S
// and V clamp to [0, 1].
glm::vec3 blend_hair_hsv(glm::vec3 root, glm::vec3 head, glm::vec3 splat, float root_blend, float vec_blend,
                         float splat_blend, glm::vec3 jitter);
// The same sum in RGB: the splat colour (HSV) is jittered in HSV first,
// then the three RGB colours are weighted and clamped to [0, 1].
glm::vec3 blend_hair_rgb(glm::vec3 root, glm::vec3 head, glm::vec3 splat_hsv, float root_blend, float vec_blend,
                         float splat_blend, glm::vec3 jitter);

// The unit direction of each segment at a point with these normal and
// vector values: empty when either is zero (no direction).
std::vector<glm::dvec3> hair_directions(const HairParams& params, glm::dvec3 normal, glm::dvec3 vector);

// The hairs of one point (params complete: scene/hair_params.h); fewer than
// params.count in a hairy surface, none where a field is missing or zero.
std::vector<Hair> make_hairs(const Grid& grid, const HairFields& fields, const SplatPoint& point,
                             const HairParams& params);

// The technique (splat/technique.h). For a hairy surface, prepare tests
// every point's hairs once and hands the selection the points that have one.
class HairSplatTechnique {
 public:
  static HairSplatTechnique prepare(const TechniqueInputs& in, Selection& selection);
  size_t emit(DrawList& dl, const FrameInputs& frame) const;

 private:
  HairFields fields_;
  HairParams params_;
};

}  // namespace refsplat
