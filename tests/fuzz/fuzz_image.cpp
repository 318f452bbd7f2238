// libFuzzer target for the image reader refsplat diff uses (OpenImageIO
// behind the image plugin): any bytes, written to a file whose extension
// the first byte picks (PNG, EXR, TIFF, PPM), must give an image or a clean
// std::exception.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "io/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const ext[] = {".png", ".exr", ".tif", ".ppm"};
  static const std::string dir = [] {
    const char* t = std::getenv("TMPDIR");
    return std::string(t && *t ? t : "/tmp");
  }();
  const std::string path = dir + "/refsplat_fuzz_image_" + std::to_string(::getpid()) + ext[data[0] % 4];
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    refsplat::read_image(path);
  } catch (const std::exception&) {
  }
  std::remove(path.c_str());
  return 0;
}
