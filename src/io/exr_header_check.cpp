#include "io/exr_header_check.h"

#include <cstring>
#include <stdexcept>

namespace refsplat::detail {

void check_exr_header(const uint8_t* data, size_t size, const std::string& name) {
  auto fail = [&](const std::string& why) {
    throw std::runtime_error("cannot read " + name + ": not a valid OpenEXR header: " + why);
  };
  static const uint8_t magic[4] = {0x76, 0x2f, 0x31, 0x01};
  if (size < 8 || std::memcmp(data, magic, 4) != 0) fail("no OpenEXR magic number");
  const uint32_t version = uint32_t(data[4]) | uint32_t(data[5]) << 8 | uint32_t(data[6]) << 16 | uint32_t(data[7]) << 24;
  const bool multipart = (version & 0x1000) != 0;
  size_t at = 8;
  // A null-terminated string of at most `most` characters starting at `at`.
  auto text = [&](const char* what) {
    const size_t start = at;
    while (at < size && data[at] != 0 && at - start < 256) ++at;
    if (at >= size || data[at] != 0) fail(std::string(what) + " without its terminator");
    return std::string(reinterpret_cast<const char*>(data + start), at++ - start);
  };
  for (int part = 0;; ++part) {
    if (at >= size) fail("the header has no end");
    if (data[at] == 0) {  // an empty header: the end of a multi-part list
      if (part == 0) fail("an empty header");
      break;
    }
    for (;;) {  // one header's attributes, up to its null byte
      if (at >= size) fail("the header has no end");
      if (data[at] == 0) {
        ++at;
        break;
      }
      const std::string attribute = text("an attribute name");
      text("an attribute type");
      if (size - at < 4) fail("attribute '" + attribute + "' has no size");
      const int32_t n = int32_t(uint32_t(data[at]) | uint32_t(data[at + 1]) << 8 | uint32_t(data[at + 2]) << 16 |
                                uint32_t(data[at + 3]) << 24);
      at += 4;
      if (n < 0 || size_t(n) > size - at)
        fail("attribute '" + attribute + "' claims " + std::to_string(n) + " bytes, the file has " +
             std::to_string(size - at) + " left");
      at += size_t(n);
    }
    if (!multipart) break;
  }
}

}  // namespace refsplat::detail
