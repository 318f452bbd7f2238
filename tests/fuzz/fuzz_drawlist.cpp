// libFuzzer target for the .rsdl DrawList reader: any bytes must give a
// DrawList or a clean std::exception. A DrawList that decodes is also
// rasterized (at most 64 x 64 pixels, one thread), so what the reader lets
// through is safe to draw.
#include <cstddef>
#include <cstdint>
#include <exception>

#include "io/drawlist_file.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const refsplat::DrawList dl = refsplat::decode_drawlist(data, size);
    if (dl.width() <= 64 && dl.height() <= 64 && dl.primitive_count() <= 4096) {
      refsplat::Framebuffer fb(dl.width(), dl.height(), refsplat::ColorFormat::Float32);
      refsplat::RasterOptions opt;
      opt.threads = 1;
      refsplat::rasterize(dl, fb, opt);
    }
  } catch (const std::exception&) {
  }
  return 0;
}
