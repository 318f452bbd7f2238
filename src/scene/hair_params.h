// Hair Splats' parameters (scene/technique_params.h) made whole: the default
// profiles of a scene that gives only a segment count, the checks that name
// the offending key, and the fields a hair scene reads.
#pragma once

#include <string>

#include "scene/scene.h"

namespace refsplat {

// Fills every empty per-segment or per-vertex array with its default for
// p.segments: the direction turns from the normal (PercentNorm 1) to the
// vector (0) in equal steps, segments 0.4 splat sizes long, colours go root
// -> splat -> head (root weight 1 - 2t, head 2t - 1, clamped at 0, splat the
// rest, t = vertex / segments), opaque, with a small HSV jitter.
HairParams with_hair_defaults(HairParams p);

// Throws std::invalid_argument("hairs.<key>: ...") for a count or segment
// count out of range, arrays of the wrong length, non-finite entries,
// negative stiffness, or a width that is not positive.
void check_hair_params(const HairParams& p);

// The fields a hair scene's curves follow, defaults resolved: "normal" is
// the scalar's gradient (S_gradient), or in time-evolving mode the vector
// field itself; "vector" is the scene's vector field, or in time-evolving
// mode its next time step (next_step_name). `vector` is the scene's vector
// field name once known (the volume's only vector when the scene names none).
std::string hair_normal_field(const Scene& s, const std::string& vector);
std::string hair_vector_field(const Scene& s, const std::string& vector);

// The name the next time step's copy of a vector field has in a volume
// loaded for time-evolving hairs: "velocity" -> "velocity_next".
std::string next_step_name(const std::string& vector);

}  // namespace refsplat
