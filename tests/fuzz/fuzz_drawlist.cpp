// libFuzzer target for the .rsdl DrawList reader: any bytes must give a
// DrawList or a clean std::exception. The envelope is repaired first (the
// magic written, the FNV-1a checksum recomputed, docs/drawlist-format.md),
// or almost every mutation would stop at the checksum and the tables behind
// it would go unfuzzed; the checksum itself has its own tests. A DrawList
// that decodes is also rasterized (at most 64 x 64 pixels, one thread), so
// what the reader lets through is safe to draw.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <vector>

#include "io/drawlist_file.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  if (size >= 16) {
    static const uint8_t magic[8] = {'R', 'S', 'D', 'L', '\r', '\n', 0x1a, '\n'};
    std::memcpy(bytes.data(), magic, 8);
    uint64_t h = 14695981039346656037ull;  // FNV-1a 64 over all but the last 8 bytes
    for (size_t i = 0; i + 8 < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
    for (int i = 0; i < 8; ++i) bytes[size - 8 + size_t(i)] = uint8_t(h >> (8 * i));
  }
  try {
    const refsplat::DrawList dl = refsplat::decode_drawlist(bytes.data(), bytes.size());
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
