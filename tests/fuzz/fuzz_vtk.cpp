// libFuzzer target for the vtk reader: any input must give a volume or a
// clean std::exception, never a crash, a hang or a huge allocation.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "io/volume_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    refsplat::read_vtk(data, size, "fuzz");
  } catch (const std::exception&) {
  }
  return 0;
}
