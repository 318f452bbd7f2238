#include "scene/scene_volume_steps.h"

#include "scene/hair_params.h"
#include "volume/procedural.h"
#include "volume/vertical.h"

namespace refsplat {

bool scene_needs_next_step(const Scene& s) { return s.technique == Technique::HairSplats && s.hairs.time_evolving; }

void add_next_step(Volume& v, const Volume& next) {
  for (const Field& f : next.fields()) {
    if (f.kind != FieldKind::Vector || !v.has(f.name)) continue;
    Field copy = f;
    copy.name = next_step_name(f.name);
    copy.origin = "the next time step of " + f.name;
    v.add(std::move(copy));
  }
}

Volume procedural_scene_volume(const Scene& s) {
  Volume v = procedural_volume(s.procedural, s.size, s.time);
  if (scene_needs_next_step(s))
    add_next_step(v, procedural_volume(s.procedural, s.size, s.hairs.next_time.value_or(s.time + 10)));
  return drawn_volume(std::move(v), s.vertical, s.z_scale, s.z_positive_down.value_or(false));
}

}  // namespace refsplat
