#include "scene_commands.h"

#include <cstdio>

#include "io/scene_file.h"
#include "io/scene_volume.h"
#include "scene/examples.h"

namespace refsplat::cli {

Scene load_scene(const SceneSource& src) {
  if (!src.example.empty()) return example_scene(src.example);
  return read_scene_file(src.file);
}

Volume scene_volume_warned(const Scene& scene) {
  std::vector<std::string> warnings;
  Volume v = load_scene_volume(scene, &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "refsplat: warning: %s\n", w.c_str());
  return v;
}

void warn_if_culled(uint64_t culled, uint64_t primitives) {
  if (primitives > 0 && double(culled) > 0.05 * double(primitives))
    std::fprintf(stderr,
                 "refsplat: warning: %llu of %llu primitives (%.0f%%) were culled (outside the image or degenerate); "
                 "the camera may not frame the volume (camera.eye, camera.target, data.z_scale)\n",
                 static_cast<unsigned long long>(culled), static_cast<unsigned long long>(primitives),
                 100.0 * double(culled) / double(primitives));
}

std::string dropped_note(uint64_t dropped) {
  return dropped == 0 ? std::string() : ", " + std::to_string(dropped) + " skipped as changing no pixel";
}

}  // namespace refsplat::cli
