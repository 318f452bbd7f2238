#include "util/memory_limit.h"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace refsplat {

std::optional<uint64_t> parse_memory_size(const std::string& text) {
  size_t i = 0;
  uint64_t n = 0;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
    const uint64_t d = uint64_t(text[i++] - '0');
    if (n > (UINT64_MAX - d) / 10) return std::nullopt;
    n = n * 10 + d;
  }
  if (i == 0 || n == 0) return std::nullopt;
  int shift = 0;
  if (i < text.size()) {
    switch (std::toupper(static_cast<unsigned char>(text[i]))) {
      case 'K': shift = 10; break;
      case 'M': shift = 20; break;
      case 'G': shift = 30; break;
      case 'T': shift = 40; break;
      default: return std::nullopt;
    }
    ++i;
    if (i < text.size() && (text[i] == 'i' || text[i] == 'I')) ++i;  // "GiB"
    if (i < text.size() && (text[i] == 'b' || text[i] == 'B')) ++i;
  }
  if (i != text.size()) return std::nullopt;
  if (shift > 0 && n > (UINT64_MAX >> shift)) return std::nullopt;
  return n << shift;
}

std::string memory_size_string(uint64_t bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double v = double(bytes);
  int u = 0;
  while (v >= 1024.0 && u < 6) v /= 1024.0, ++u;
  char buf[32];
  if (u == 0)
    std::snprintf(buf, sizeof buf, "%llu B", static_cast<unsigned long long>(bytes));
  else
    std::snprintf(buf, sizeof buf, "%.1f %s", v, units[u]);
  return buf;
}

namespace {

uint64_t physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return UINT64_MAX;  // unknown: no limit of our own
  return uint64_t(pages) * uint64_t(page);
}

}  // namespace

uint64_t memory_limit_bytes() {
  const char* env = std::getenv("REFSPLAT_MEMORY_LIMIT");
  if (env == nullptr || *env == '\0') return physical_memory();
  const auto v = parse_memory_size(env);
  if (!v)
    throw std::runtime_error(std::string("REFSPLAT_MEMORY_LIMIT is '") + env +
                             "': say a positive size in bytes, or with K, M, G or T (e.g. 8G)");
  return *v;
}

void check_memory(double bytes, const std::string& what) {
  const uint64_t limit = memory_limit_bytes();
  if (!(bytes <= double(limit)))  // NaN is refused too
    throw std::runtime_error(what + " needs " +
                             (std::isfinite(bytes) && bytes < 1.8e19 ? memory_size_string(uint64_t(bytes)) : std::string("more than 16 EiB")) +
                             ", over the memory limit of " + memory_size_string(limit) +
                             " (--memory-limit or REFSPLAT_MEMORY_LIMIT raises it)");
}

}  // namespace refsplat
