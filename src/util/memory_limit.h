// The memory limit: the most bytes one request of refsplat's (a volume, a
// framebuffer, an image read back, a texture table, a frame's DrawList) may
// ask for. A request over it is refused before anything is allocated, with
// a message naming the size and the limit (docs/reliability.md).
//
// The limit is REFSPLAT_MEMORY_LIMIT when set (bytes, or with a K, M, G or T
// suffix, powers of 1024; the command line's --memory-limit sets it), else
// the machine's physical memory. It is read from the environment on every
// check, so the plugins, loaded as separate objects, see the same limit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace refsplat {

// Parses "512M", "2G", "1048576"; nothing for anything else (0, negative,
// a bad suffix, a number that does not fit in 64 bits).
std::optional<uint64_t> parse_memory_size(const std::string& text);

// "1.5 GiB", "512 MiB", "300 B".
std::string memory_size_string(uint64_t bytes);

// The limit in bytes (see above). A malformed REFSPLAT_MEMORY_LIMIT is an
// error, not silently the default.
uint64_t memory_limit_bytes();

// Throws std::runtime_error "WHAT needs SIZE, over the memory limit of
// LIMIT (...)" when bytes is over the limit. bytes is a double so a product
// of dimensions cannot wrap before it is checked.
void check_memory(double bytes, const std::string& what);

}  // namespace refsplat
