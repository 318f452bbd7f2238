// The scene file reader's JSON helpers (src/io/scene_file*.cpp): one
// object being read, with its key path for messages, and typed getters that
// reject wrong types, ranges and unknown keys with that path.
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace refsplat::scene_json {

using nlohmann::json;

inline size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

inline std::string hint(const std::string& got, const std::vector<std::string>& known) {
  std::string best;
  size_t bd = 1000;
  for (const auto& k : known) {
    const size_t d = edit_distance(got, k);
    if (d < bd) bd = d, best = k;
  }
  return bd <= std::max<size_t>(2, got.size() / 3) ? fmt::format(" (did you mean \"{}\"?)", best) : "";
}

inline std::string type_name(const json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number_integer() || j.is_number_unsigned()) return "an integer";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  return "an object";
}

// One JSON object being read, with its path for messages.
class Obj {
 public:
  Obj(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j.is_object()) fail(path_, "expected an object, got " + type_name(j));
  }

  [[noreturn]] static void fail(const std::string& path, const std::string& why) {
    throw std::runtime_error(path + ": " + why);
  }

  // Rejects keys outside `known`.
  void only(const std::vector<std::string>& known) const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (std::find(known.begin(), known.end(), it.key()) == known.end())
        fail(path_ + "." + it.key(), "unknown key" + hint(it.key(), known));
  }

  bool has(const char* k) const { return j_.contains(k); }
  const json& at(const char* k) const { return j_.at(k); }
  std::string path(const char* k) const { return path_ + "." + k; }

  Obj object(const char* k) const { return Obj(j_.at(k), path(k)); }

  double number(const char* k, double lo, double hi, double def, bool open_lo = false) const {
    if (!has(k)) return def;
    const json& v = at(k);
    if (!v.is_number()) fail(path(k), "expected a number, got " + type_name(v));
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi || (open_lo && d == lo))
      fail(path(k), fmt::format("must be in {}{}, {}], got {}", open_lo ? "(" : "[", lo, hi, d));
    return d;
  }

  int64_t integer(const char* k, int64_t lo, int64_t hi, int64_t def) const {
    if (!has(k)) return def;
    const json& v = at(k);
    if (!(v.is_number_integer() || v.is_number_unsigned())) fail(path(k), "expected an integer, got " + type_name(v));
    const int64_t n = v.is_number_unsigned() ? int64_t(std::min<uint64_t>(v.get<uint64_t>(), uint64_t(INT64_MAX))) : v.get<int64_t>();
    if (n < lo || n > hi) fail(path(k), fmt::format("must be in {}..{}, got {}", lo, hi, n));
    return n;
  }

  std::string choice(const char* k, const std::vector<std::string>& options, const std::string& def) const {
    if (!has(k)) return def;
    const json& v = at(k);
    if (!v.is_string()) fail(path(k), "expected a string, got " + type_name(v));
    const std::string s = v.get<std::string>();
    if (std::find(options.begin(), options.end(), s) == options.end()) {
      std::string all;
      for (const auto& o : options) all += (all.empty() ? "" : ", ") + o;
      fail(path(k), "expected one of " + all + "; got \"" + s + "\"" + hint(s, options));
    }
    return s;
  }

  std::string text(const char* k, const std::string& def) const {
    if (!has(k)) return def;
    const json& v = at(k);
    if (!v.is_string() || v.get<std::string>().empty()) fail(path(k), "expected a non-empty string, got " + type_name(v));
    return v.get<std::string>();
  }

  std::vector<double> numbers(const json& v, const std::string& p, size_t n, double lo = -1e300, double hi = 1e300) const {
    if (!v.is_array() || v.size() != n) fail(p, fmt::format("expected an array of {} numbers, got {}", n, type_name(v)));
    std::vector<double> out;
    for (size_t i = 0; i < n; ++i) {
      if (!v[i].is_number()) fail(fmt::format("{}[{}]", p, i), "expected a number, got " + type_name(v[i]));
      const double d = v[i].get<double>();
      if (!std::isfinite(d) || d < lo || d > hi) fail(fmt::format("{}[{}]", p, i), fmt::format("must be in [{}, {}], got {}", lo, hi, d));
      out.push_back(d);
    }
    return out;
  }

  bool flag(const char* k, bool def) const {
    if (!has(k)) return def;
    const json& v = at(k);
    if (!v.is_boolean()) fail(path(k), "expected true or false, got " + type_name(v));
    return v.get<bool>();
  }

  glm::dvec3 vec3(const char* k, glm::dvec3 def) const {
    if (!has(k)) return def;
    const auto v = numbers(at(k), path(k), 3);
    return {v[0], v[1], v[2]};
  }

  glm::vec3 color3(const char* k, glm::vec3 def) const {
    if (!has(k)) return def;
    const auto v = numbers(at(k), path(k), 3, 0, 1);
    return {float(v[0]), float(v[1]), float(v[2])};
  }

 private:
  const json& j_;
  std::string path_;
};

// The "hairs" section (src/io/scene_file_hairs.cpp), read after the scalar.
void parse_hairs(const Obj& hairs, Scene& s);
// The "noise" section (src/io/scene_file_noise.cpp).
void parse_noise(const Obj& noise, Scene& s);

}  // namespace refsplat::scene_json
