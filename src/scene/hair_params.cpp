#include "scene/hair_params.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace refsplat {

HairParams with_hair_defaults(HairParams p) {
  const int s = std::max(p.segments, 1);
  const size_t segs = size_t(s), verts = size_t(s) + 1;
  if (p.percent_norm.empty())
    for (size_t n = 0; n < segs; ++n) p.percent_norm.push_back(s == 1 ? 0.5 : 1.0 - double(n) / double(s - 1));
  if (p.stiffness.empty()) p.stiffness.assign(segs, 0.4);
  const bool root = p.root_blend.empty(), vec = p.vec_blend.empty(), splat = p.splat_blend.empty();
  for (size_t v = 0; v < verts; ++v) {
    const float t = float(v) / float(s);
    const float r = std::max(0.0f, 1.0f - 2.0f * t), h = std::max(0.0f, 2.0f * t - 1.0f);
    if (root) p.root_blend.push_back(r);
    if (vec) p.vec_blend.push_back(h);
    if (splat) p.splat_blend.push_back(1.0f - r - h);
  }
  if (p.hsv_jitter.empty()) p.hsv_jitter.assign(verts, glm::vec3(0.02f, 0.05f, 0.05f));
  if (p.opacity.empty()) p.opacity.assign(verts, 1.0f);
  return p;
}

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& why) {
  throw std::invalid_argument("hairs." + key + ": " + why);
}

template <class T>
void check_length(const std::string& key, const std::vector<T>& v, size_t n, const char* what) {
  if (v.size() != n)
    fail(key, "expected " + std::to_string(n) + " entries (" + what + "), got " + std::to_string(v.size()));
}

void check_finite(const std::string& key, double x, size_t at) {
  if (!std::isfinite(x)) fail(key + "[" + std::to_string(at) + "]", "must be a finite number");
}

}  // namespace

void check_hair_params(const HairParams& p) {
  if (p.count < 1 || p.count > 1000) fail("count", "must be in 1..1000, got " + std::to_string(p.count));
  if (p.segments < 1 || p.segments > 64) fail("segments", "must be in 1..64, got " + std::to_string(p.segments));
  const size_t segs = size_t(p.segments), verts = segs + 1;
  check_length("percent_norm", p.percent_norm, segs, "one per segment");
  check_length("stiffness", p.stiffness, segs, "one per segment");
  for (size_t n = 0; n < segs; ++n) {
    check_finite("percent_norm", p.percent_norm[n], n);
    check_finite("stiffness", p.stiffness[n], n);
    if (p.stiffness[n] < 0) fail("stiffness[" + std::to_string(n) + "]", "must not be negative");
  }
  const char* per_vertex = "one per vertex: segments + 1";
  check_length("root_blend", p.root_blend, verts, per_vertex);
  check_length("vec_blend", p.vec_blend, verts, per_vertex);
  check_length("splat_blend", p.splat_blend, verts, per_vertex);
  check_length("hsv_jitter", p.hsv_jitter, verts, per_vertex);
  check_length("opacity", p.opacity, verts, per_vertex);
  for (size_t v = 0; v < verts; ++v) {
    check_finite("root_blend", p.root_blend[v], v);
    check_finite("vec_blend", p.vec_blend[v], v);
    check_finite("splat_blend", p.splat_blend[v], v);
    for (int c = 0; c < 3; ++c) check_finite("hsv_jitter", p.hsv_jitter[v][c], v);
    if (!(p.opacity[v] >= 0 && p.opacity[v] <= 1)) fail("opacity[" + std::to_string(v) + "]", "must be in [0, 1]");
  }
  if (!(p.splat_size > 0) || !std::isfinite(p.splat_size)) fail("size", "must be positive");
  for (int a = 0; a < 3; ++a)
    if (!(p.jitter[a] >= 0) || !std::isfinite(p.jitter[a])) fail("jitter", "must be finite and not negative");
  if (p.contour && !std::isfinite(*p.contour)) fail("contour", "must be a finite number");
  if (!(p.width > 0) || !std::isfinite(p.width)) fail("width", "must be positive");
  if (!std::isfinite(p.push)) fail("push", "must be a finite number");
  if (!(p.line_width > 0) || !(p.line_width <= 64)) fail("line_width", "must be in (0, 64]");
}

std::string next_step_name(const std::string& vector) { return vector + "_next"; }

std::string hair_normal_field(const Scene& s, const std::string& vector) {
  if (!s.hairs.normal.empty()) return s.hairs.normal;
  return s.hairs.time_evolving ? vector : s.scalar + "_gradient";
}

std::string hair_vector_field(const Scene& s, const std::string& vector) {
  if (!s.hairs.vector.empty()) return s.hairs.vector;
  return s.hairs.time_evolving ? next_step_name(vector) : vector;
}

}  // namespace refsplat
