// The scene tests' shared helper: the message a scene text is refused with.
#pragma once

#include <stdexcept>
#include <string>

#include "io/scene_file.h"

namespace refsplat::test {

// The error parse_scene() throws for `json`, or "" when it parses.
inline std::string scene_parse_error(const std::string& json) {
  try {
    parse_scene(json);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace refsplat::test
