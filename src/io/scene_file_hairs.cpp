// The scene file's "hairs" section (docs/hair-splats.md).
#include <fmt/core.h>

#include "io/scene_json_p.h"
#include "scene/hair_params.h"
#include "scene/scene.h"

namespace refsplat::scene_json {

namespace {

// An array of numbers of any length (its length is checked against the
// segment count afterwards, by check_hair_params).
std::vector<double> number_list(const Obj& o, const char* k) {
  const json& v = o.at(k);
  if (!v.is_array()) Obj::fail(o.path(k), "expected an array of numbers, got " + type_name(v));
  return o.numbers(v, o.path(k), v.size());
}

std::vector<float> float_list(const Obj& o, const char* k) {
  std::vector<float> out;
  for (double d : number_list(o, k)) out.push_back(float(d));
  return out;
}

}  // namespace

void parse_hairs(const Obj& o, Scene& s) {
  o.only({"count", "segments", "percent_norm", "stiffness", "size", "jitter", "normal", "vector", "flip_normal", "color_space",
          "root_color", "vector_color", "root_blend", "vec_blend", "splat_blend", "hsv_jitter", "opacity", "contour",
          "width", "push", "surface", "surface_color", "time_evolving", "next_time", "smooth", "line_width"});
  HairParams& p = s.hairs;
  p.count = int(o.integer("count", 1, 1000, p.count));
  p.segments = int(o.integer("segments", 1, 64, p.segments));
  if (o.has("percent_norm")) p.percent_norm = number_list(o, "percent_norm");
  if (o.has("stiffness")) p.stiffness = number_list(o, "stiffness");
  p.splat_size = o.number("size", 0, 100, p.splat_size, true);
  p.jitter = o.vec3("jitter", p.jitter);
  p.normal = o.text("normal", p.normal);
  p.vector = o.text("vector", p.vector);
  p.flip_normal = o.flag("flip_normal", p.flip_normal);
  p.color_space = o.choice("color_space", {"hsv", "rgb"}, "hsv") == "hsv" ? HairColorSpace::Hsv : HairColorSpace::Rgb;
  p.root_color = o.color3("root_color", p.root_color);
  p.vector_color = o.color3("vector_color", p.vector_color);
  if (o.has("root_blend")) p.root_blend = float_list(o, "root_blend");
  if (o.has("vec_blend")) p.vec_blend = float_list(o, "vec_blend");
  if (o.has("splat_blend")) p.splat_blend = float_list(o, "splat_blend");
  const size_t verts = size_t(p.segments) + 1;
  if (o.has("hsv_jitter")) {
    // One [h, s, v] for every vertex, or one per vertex.
    const json& v = o.at("hsv_jitter");
    if (v.is_array() && !v.empty() && v[0].is_array()) {
      for (size_t n = 0; n < v.size(); ++n) {
        const auto t = o.numbers(v[n], fmt::format("{}[{}]", o.path("hsv_jitter"), n), 3, 0, 1);
        p.hsv_jitter.push_back({float(t[0]), float(t[1]), float(t[2])});
      }
    } else {
      const auto t = o.numbers(v, o.path("hsv_jitter"), 3, 0, 1);
      p.hsv_jitter.assign(verts, glm::vec3(float(t[0]), float(t[1]), float(t[2])));
    }
  }
  if (o.has("opacity")) {
    if (o.at("opacity").is_array()) {
      p.opacity = float_list(o, "opacity");
    } else {
      p.opacity.assign(verts, float(o.number("opacity", 0, 1, 1)));
    }
  }
  if (o.has("contour")) p.contour = o.number("contour", -1e30, 1e30, 0);
  p.width = o.number("width", 0, 1e6, p.width, true);
  p.push = o.number("push", -100, 100, p.push);
  p.draw_surface = o.flag("surface", p.draw_surface);
  p.surface_color = o.color3("surface_color", p.surface_color);
  p.time_evolving = o.flag("time_evolving", p.time_evolving);
  if (o.has("next_time")) p.next_time = o.number("next_time", -1e9, 1e9, 0);
  if (p.next_time && !p.time_evolving) Obj::fail(o.path("next_time"), "needs \"time_evolving\": true");
  p.smooth = o.flag("smooth", p.smooth);
  p.line_width = float(o.number("line_width", 0, 64, p.line_width, true));
  try {
    check_hair_params(with_hair_defaults(p));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("scene." + std::string(e.what()));
  }
}

}  // namespace refsplat::scene_json
