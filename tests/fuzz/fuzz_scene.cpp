// libFuzzer target for the scene-file parser (JSON -> Scene, every
// technique's keys): any text must give a scene or a clean
// std::exception, never a crash, a hang or a huge allocation.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "io/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    refsplat::parse_scene(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception&) {
  }
  return 0;
}
