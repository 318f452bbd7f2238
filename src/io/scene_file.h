// Scene files (JSON), documented key by key in docs/scene-file.md. Unknown
// keys, wrong types and out-of-range values are rejected with the key's
// path and a hint ("scene.splat.kind: ... (did you mean "texture"?)").
#pragma once

#include <string>

#include "scene/scene.h"

namespace refsplat {

// Throws std::runtime_error with a one-line message naming the key.
Scene parse_scene(const std::string& json_text);
Scene read_scene_file(const std::string& path);

}  // namespace refsplat
