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
#include <vector>

#include <glm/vec3.hpp>

#include "raster/drawlist.h"
#include "splat/vector_icons.h"
#include "volume/camera.h"
#include "volume/colormap.h"
#include "volume/field.h"

namespace refsplat {

enum class TexturedTechnique {
  Vectors,   // vectors only: icons in the splat's colour (MODULATE, icons-only textures), optional stretch (6.7)
  VecCloud,  // a volume of |v| with icons of one colour (SoSplatVecCloud)
  VandS,     // any scalar volume-rendered, icons coloured from a third variable (SoSplatVandS)
};

struct TexturedSplatParams {
  TexturedTechnique technique = TexturedTechnique::VandS;
  double splat_size = 1.0;       // grid units; the textured square spans +-extent * size
  double phase_speed = 1.0 / 16;  // cycles of the phase table per frame
  bool per_splat_speed = false;  // speed scaled by |v| / vec_reference, clamped to [0, 1/4]
  double speed_scale = 4.0;      // the factor for per-splat speeds
  int loop_length = 16;          // frames after which the animation closes (a multiple of 16)
  glm::vec3 icon_color{1, 1, 1};  // VecCloud's icons, and VandS's without a colour variable
  bool stretch = false;          // Vectors: stretch along the projected vector by |v|
  double stretch_scale = 1.0;
  float opacity_scale = 1.0f;
  uint64_t seed = 1;
};

struct TexturedColoring {
  const Field* scalar = nullptr;  // the volume-rendered scalar (VandS) or |v| (VecCloud, Vectors)
  const TransferFunction* tf = nullptr;
  const Field* icon_scalar = nullptr;  // VandS: the icons' colour variable (e.g. altitude)
  const TransferFunction* icon_tf = nullptr;
};

// The table phase of a splat at a frame (integer arithmetic, so a loop of
// loop_length frames closes exactly).
int icon_phase(uint64_t node_id, int frame, double speed, int phases, int loop_length, uint64_t seed);

// Appends one state change (texture and env colour) and one quad per splat.
// texture_ids are the DrawList ids of the table's textures, row-major.
size_t emit_textured_splats(DrawList& dl, const Grid& grid, const Field& vectors, const std::vector<uint32_t>& order,
                            const Camera& camera, const TexturedSplatParams& params, const TexturedColoring& coloring,
                            const IconTable& table, const std::vector<uint32_t>& texture_ids, int frame,
                            int threads = 0);

}  // namespace refsplat
