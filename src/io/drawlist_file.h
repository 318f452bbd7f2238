// The DrawList file (.rsdl): a versioned little-endian binary recording of a
// DrawList, described byte by byte in docs/drawlist-format.md.
#pragma once

#include "util/version.h"

#include <cstdint>
#include <string>
#include <vector>

#include "raster/drawlist.h"

namespace refsplat {

constexpr uint32_t kDrawListFileVersion = REFSPLAT_DRAWLIST_VERSION;

std::vector<uint8_t> encode_drawlist(const DrawList& dl);
// Throws std::runtime_error naming the offset and the problem for any
// malformed, truncated or corrupted input; never allocates more than the
// input's size implies.
DrawList decode_drawlist(const uint8_t* data, size_t size);

// File versions; writing goes through a temporary file and a rename so a
// failed run never leaves a partial file.
void write_drawlist_file(const DrawList& dl, const std::string& path);
DrawList read_drawlist_file(const std::string& path);

}  // namespace refsplat
