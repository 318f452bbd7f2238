// Textured Splats (thesis chapter 6): footprint-textured splats whose
// texture carries vector icons. The splat faces the viewer and is rotated
// about its normal so that the icons (+u) follow the vector projected onto
// its plane (6.3); the foreshortening row of the icon table is chosen from
// the vector's component in that plane (6.4); the phase column animates the
// icons (6.5), starting from a random phase seeded by the splat's octree node
// id. Colours (6.6): the BLEND env, I = Cp (1 - It) + Ct It and
// alpha = alpha_t alpha_p, with the icon colour Ct as env colour per splat.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "raster/drawlist.h"
#include "splat/technique.h"
#include "scene/technique_params.h"
#include "splat/vector_icons.h"
#include "volume/camera.h"
#include "volume/colormap.h"
#include "volume/field.h"
#include "volume/splat_points.h"

namespace refsplat {

struct TexturedColoring {
  const Field* scalar = nullptr;  // the volume-rendered scalar (VandS) or |v| (VecCloud, Vectors)
  const TransferFunction* tf = nullptr;
  const Field* icon_scalar = nullptr;  // VandS: the icons' colour variable (e.g. altitude)
  const TransferFunction* icon_tf = nullptr;
};

// The table phase of a splat at a frame (integer arithmetic, so a loop of
// loop_length frames closes exactly).
int icon_phase(uint64_t node_id, int frame, double speed, int phases, int loop_length, uint64_t seed);

// The rotation about the splat's normal that makes the texture's +u follow
// the vector v on screen (6.3), and the foreshortening row of a table of
// `foreshortening` rows from v's share in the splat's plane (6.4). us, vs
// span the splat (splat_basis); unit is the grid unit.
struct IconOrientation {
  double theta;  // radians
  int row;
};
IconOrientation icon_orientation(const Camera& cam, const glm::dvec3& centre, const glm::dvec3& us, const glm::dvec3& vs,
                                 const glm::dvec3& v, double unit, int foreshortening);

// Appends one state change (texture and env colour) and one quad per splat.
// texture_ids are the DrawList ids of the table's textures, row-major.
size_t emit_textured_splats(DrawList& dl, const SplatPoints& points, const Field& vectors, const Camera& camera,
                            const TexturedSplatParams& params, const TexturedColoring& coloring,
                            const IconTable& table, const std::vector<uint32_t>& texture_ids, int frame,
                            int threads = 0);

// The technique (splat/technique.h): the icon table is made once per scene
// and its textures are shared by every frame's DrawList.
class TexturedSplatTechnique {
 public:
  static TexturedSplatTechnique prepare(const TechniqueInputs& in, Selection& selection);
  size_t emit(DrawList& dl, const FrameInputs& frame) const;

 private:
  const Field* vectors_ = nullptr;
  TexturedSplatParams params_;
  TexturedColoring coloring_;
  std::shared_ptr<const IconTable> icons_;
  std::shared_ptr<const TransferFunction> icon_tf_;
};

}  // namespace refsplat
