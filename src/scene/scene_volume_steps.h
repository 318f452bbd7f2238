// What a scene's volume is made of besides its file: the procedural field a
// scene without a data file draws, and the next time step's vector fields
// that time-evolving hairs read (thesis 7.4). io/scene_volume.h loads files
// with these; a program with no io (the architecture check) uses them alone.
#pragma once

#include "scene/scene.h"
#include "volume/field.h"

namespace refsplat {

// Whether the scene reads a vector field's next time step (time-evolving hairs).
bool scene_needs_next_step(const Scene& s);

// Adds each vector field V of `next` that v also has to v, as
// next_step_name(V) (scene/hair_params.h).
void add_next_step(Volume& v, const Volume& next);

// The procedural field the scene names (data.procedural, size, time), with
// its next time step where the scene needs one (hairs.next_time, default
// data.time + 10), drawn as the scene says (volume/vertical.h). Throws
// std::invalid_argument for a bad name or size.
Volume procedural_scene_volume(const Scene& s);

}  // namespace refsplat
