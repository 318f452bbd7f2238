#include "cluster/shard.h"

#include <charconv>
#include <stdexcept>

namespace refsplat {

namespace {

// A whole decimal number and nothing else.
bool parse_int(std::string_view s, int& out) {
  if (s.empty() || s.size() > 6) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

std::string Shard::tag() const { return whole() ? std::string() : std::to_string(index) + "-of-" + std::to_string(count); }

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_int(std::string_view(text).substr(0, slash), s.index) ||
      !parse_int(std::string_view(text).substr(slash + 1), s.count))
    throw std::invalid_argument("--shard '" + text + "': expected K/N, shard K of N counted from 0 (such as 0/4)");
  if (s.count < 1 || s.count > 100000)
    throw std::invalid_argument("--shard '" + text + "': N must be 1 to 100000");
  if (s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard '" + text + "': K counts from 0 and must be below N (0 to " +
                                std::to_string(s.count - 1) + ")");
  return s;
}

std::vector<int> shard_frames(int frames, Shard shard) {
  std::vector<int> out;
  for (int f = shard.index; f < frames; f += shard.count) out.push_back(f);
  return out;
}

}  // namespace refsplat
