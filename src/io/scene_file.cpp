#include "io/scene_file.h"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.h"
#include "io/scene_json_p.h"
#include "scene/names.h"
#include "volume/colormap.h"

namespace refsplat {

namespace {

using nlohmann::json;
using scene_json::Obj;
using scene_json::type_name;

Scene parse(const json& root) {
  Scene s;
  const Obj top(root, "scene");
  top.only({"refsplat_scene", "technique", "data", "scalar", "vector", "transfer_function", "selection", "splat",
            "line_bundles", "textured", "hairs", "noise", "optical_model", "order", "camera", "image", "opaque", "seed", "threads",
            "drawlist_chunk_mb"});
  top.integer("refsplat_scene", 1, 1, 1);
  {
    const std::string t =
        top.choice("technique", {"scalar", "line-bundles", "textured-splats", "hair-splats", "noise-splats"}, "scalar");
    s.technique = t == "scalar"            ? Technique::Scalar
                  : t == "line-bundles"    ? Technique::LineBundles
                  : t == "textured-splats" ? Technique::TexturedSplats
                  : t == "hair-splats"     ? Technique::HairSplats
                                           : Technique::NoiseSplats;
  }
  if (top.has("textured")) {
    const Obj t = top.object("textured");
    t.only({"kind", "size", "phase_speed", "per_splat_speed", "speed_scale", "loop_length", "icon_color", "stretch",
            "stretch_scale", "icon_color_by", "icon_colormap", "icons"});
    TexturedSplatParams& p = s.textured;
    const std::string k = t.choice("kind", {"vectors", "veccloud", "vands"}, "vands");
    p.technique = k == "vectors" ? TexturedTechnique::Vectors : k == "veccloud" ? TexturedTechnique::VecCloud : TexturedTechnique::VandS;
    p.splat_size = t.number("size", 0, 10, p.splat_size, true);
    p.phase_speed = t.number("phase_speed", 0, 1, p.phase_speed);
    p.per_splat_speed = t.flag("per_splat_speed", p.per_splat_speed);
    p.speed_scale = t.number("speed_scale", 0, 1e6, p.speed_scale);
    p.loop_length = int(t.integer("loop_length", 16, 4096, p.loop_length));
    if (p.loop_length % 16 != 0) Obj::fail(t.path("loop_length"), fmt::format("must be a multiple of 16, got {}", p.loop_length));
    p.icon_color = t.color3("icon_color", p.icon_color);
    p.stretch = t.flag("stretch", p.stretch);
    p.stretch_scale = t.number("stretch_scale", 0, 100, p.stretch_scale);
    s.icon_color_by = t.text("icon_color_by", "");
    s.icon_colormap = t.choice("icon_colormap", ColorMap::names(), s.icon_colormap);
    if (t.has("icons")) {
      const Obj ic = t.object("icons");
      ic.only({"resolution", "foreshortening", "phases", "count", "extent", "texture_type"});
      IconTableParams& is = s.icons;
      is.resolution = int(ic.integer("resolution", 4, 1024, is.resolution));
      is.foreshortening = int(ic.integer("foreshortening", 1, 256, is.foreshortening));
      is.phases = int(ic.integer("phases", 1, 256, is.phases));
      if (is.resolution % is.phases != 0)
        Obj::fail(ic.path("phases"), fmt::format("the resolution ({}) must be a multiple of the phase count ({})", is.resolution, is.phases));
      is.icons = int(ic.integer("count", 0, 1000, is.icons));
      is.extent = ic.number("extent", 0.1, 10, is.extent, true);
      is.type = ic.choice("texture_type", {"u8", "float"}, "u8") == "u8" ? TexelType::U8 : TexelType::F32;
    }
  }
  s.vector = top.text("vector", s.vector);
  if (top.has("line_bundles")) {
    const Obj b = top.object("line_bundles");
    b.only({"lines", "smooth", "width", "size", "vec_scale", "vec_reference", "min_vec_length", "max_vec_length",
            "vec_jitter", "hsv_jitter", "base_color", "opacity", "trans_scale", "head_and_tail", "head_alpha",
            "head_desaturation", "lighting", "ambient", "diffuse", "table_size", "color_by_scalar"});
    LineBundleParams& p = s.line_bundles;
    p.lines = int(b.integer("lines", 1, 10000, p.lines));
    p.smooth = b.flag("smooth", p.smooth);
    p.line_width = float(b.number("width", 0, 64, p.line_width, true));
    p.splat_size = b.number("size", 0, 100, p.splat_size, true);
    p.vec_scale = b.number("vec_scale", 0, 1e6, p.vec_scale);
    p.vec_reference = b.number("vec_reference", 0, 1e30, p.vec_reference);
    p.min_vec_length = b.number("min_vec_length", 0, 1e30, p.min_vec_length);
    p.max_vec_length = b.number("max_vec_length", 0, 1e30, p.max_vec_length);
    if (p.max_vec_length < p.min_vec_length) Obj::fail(b.path("max_vec_length"), "must be at least min_vec_length");
    p.vec_jitter = b.vec3("vec_jitter", p.vec_jitter);
    if (b.has("hsv_jitter")) {
      const auto v = b.numbers(b.at("hsv_jitter"), b.path("hsv_jitter"), 3, 0, 1);
      p.hsv_jitter = {float(v[0]), float(v[1]), float(v[2])};
    }
    p.base_color = b.color3("base_color", p.base_color);
    p.opacity = float(b.number("opacity", 0, 1, p.opacity));
    p.trans_scale = b.number("trans_scale", 0, 1e6, p.trans_scale);
    p.head_and_tail = b.flag("head_and_tail", p.head_and_tail);
    p.head_alpha = float(b.number("head_alpha", 0, 1, p.head_alpha));
    p.head_desaturation = float(b.number("head_desaturation", 0, 1, p.head_desaturation));
    p.lighting = b.flag("lighting", p.lighting);
    p.ambient = float(b.number("ambient", 0, 10, p.ambient));
    p.diffuse = float(b.number("diffuse", 0, 10, p.diffuse));
    p.table_size = int(b.integer("table_size", 0, 4096, p.table_size));
    s.color_by_scalar = b.flag("color_by_scalar", s.color_by_scalar);
  }
  if (top.has("data")) {
    const Obj d = top.object("data");
    d.only({"procedural", "size", "time", "file", "variables", "vector", "vector_scale", "time_step", "vertical", "z_scale",
            "z_positive"});
    s.file = d.text("file", "");
    auto names = [&](const char* key) {
      std::vector<std::string> out;
      if (!d.has(key)) return out;
      const json& v = d.at(key);
      if (!v.is_array()) Obj::fail(d.path(key), "expected an array of variable names, got " + type_name(v));
      for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_string()) Obj::fail(fmt::format("{}[{}]", d.path(key), i), "expected a variable name");
        out.push_back(v[i].get<std::string>());
      }
      return out;
    };
    s.file_variables = names("variables");
    s.file_vector = names("vector");
    if (!s.file_vector.empty() && (s.file_vector.size() < 2 || s.file_vector.size() > 3))
      Obj::fail(d.path("vector"), "needs 2 or 3 component variables");
    if (!s.file_vector.empty()) s.vector = "wind";
    s.vector_scale = d.vec3("vector_scale", s.vector_scale);
    s.time_step = int(d.integer("time_step", 0, 1000000, 0));
    s.procedural = d.choice("procedural", {"tornado", "gravity", "sines"}, s.procedural);
    s.size = int(d.integer("size", 2, 1024, s.size));
    s.time = d.number("time", -1e9, 1e9, s.time);
    s.vertical = parse_vertical_axis(d.choice("vertical", {"coordinate", "index", "log"}, "coordinate"));
    s.z_scale = d.number("z_scale", 0, 1e6, s.z_scale, true);
    const std::string positive = d.choice("z_positive", {"auto", "up", "down"}, "auto");
    if (positive != "auto") s.z_positive_down = positive == "down";
  }
  s.scalar = top.text("scalar", !s.file_variables.empty()      ? s.file_variables[0]
                                : s.procedural == "tornado" ? "magnitude"
                                : s.procedural == "gravity" ? "potential"
                                                            : "sines");
  if (top.has("hairs")) scene_json::parse_hairs(top.object("hairs"), s);
  if (top.has("noise")) scene_json::parse_noise(top.object("noise"), s);
  if (top.has("transfer_function")) {
    const Obj t = top.object("transfer_function");
    t.only({"colormap", "range", "opacity", "opacity_scale"});
    s.colormap = t.choice("colormap", ColorMap::names(), s.colormap);
    if (t.has("range")) {
      const json& r = t.at("range");
      if (!(r.is_string() && r.get<std::string>() == "data")) {
        if (r.is_string()) Obj::fail(t.path("range"), "expected \"data\" or [lo, hi]");
        const auto v = t.numbers(r, t.path("range"), 2);
        if (!(v[1] >= v[0])) Obj::fail(t.path("range"), "needs lo <= hi");
        s.range = std::make_pair(float(v[0]), float(v[1]));
      }
    }
    if (t.has("opacity")) {
      const json& o = t.at("opacity");
      if (!o.is_array()) Obj::fail(t.path("opacity"), "expected an array of [value, alpha] pairs, got " + type_name(o));
      for (size_t i = 0; i < o.size(); ++i) {
        const std::string p = fmt::format("{}[{}]", t.path("opacity"), i);
        if (!o[i].is_array() || o[i].size() != 2) Obj::fail(p, "expected a [value, alpha] pair");
        const auto v = t.numbers(o[i], p, 2);
        if (v[1] < 0 || v[1] > 1) Obj::fail(p + "[1]", fmt::format("alpha must be in [0, 1], got {}", v[1]));
        if (!s.opacity.empty() && !(float(v[0]) > s.opacity.back().first))
          Obj::fail(p + "[0]", "opacity points must be in increasing value order");
        s.opacity.push_back({float(v[0]), float(v[1])});
      }
    }
    s.opacity_scale = float(t.number("opacity_scale", 0, 1000, s.opacity_scale));
  }
  if (top.has("selection")) {
    const Obj t = top.object("selection");
    t.only({"range", "stride"});
    if (t.has("range")) {
      const auto v = t.numbers(t.at("range"), t.path("range"), 2);
      if (!(v[1] >= v[0])) Obj::fail(t.path("range"), "needs lo <= hi");
      s.select_range = std::make_pair(float(v[0]), float(v[1]));
    }
    s.stride = int(t.integer("stride", 1, 1024, s.stride));
  }
  if (top.has("splat")) {
    const Obj t = top.object("splat");
    t.only({"kind", "kernel", "size", "texture_size", "texture_type", "extent"});
    s.kind = splat_kind_from_string(t.choice("kind", {"constant", "polygon", "gaussian-mesh", "texture"}, "texture"));
    s.kernel = kernel_from_string(t.choice("kernel", {"crawfis-max", "gaussian", "max-quadratic"}, "crawfis-max"));
    s.splat_size = t.number("size", 0, 10, s.splat_size, true);
    s.texture_size = int(t.integer("texture_size", 2, 1024, s.texture_size));
    s.texture_type = t.choice("texture_type", {"u8", "float"}, "u8") == "u8" ? TexelType::U8 : TexelType::F32;
    s.texture_extent = t.number("extent", 0.1, 10, s.texture_extent, true);
  }
  s.model = optical_model_from_string(top.choice("optical_model", {"over", "emission", "absorption"}, "over"));
  s.order = top.choice("order", {"octree", "depth"}, "octree") == "octree" ? DrawOrder::Octree : DrawOrder::DepthSorted;
  if (top.has("camera")) {
    const Obj c = top.object("camera");
    c.only({"projection", "eye", "target", "up", "fovy", "zoom", "orbit_frames"});
    s.projection = c.choice("projection", {"orthographic", "perspective"}, "orthographic") == "orthographic"
                       ? Projection::Orthographic
                       : Projection::Perspective;
    if (c.has("eye")) s.eye = c.vec3("eye", {});
    if (c.has("target")) s.target = c.vec3("target", {});
    s.up = c.vec3("up", s.up);
    s.fovy = c.number("fovy", 0, 179, s.fovy, true);
    s.zoom = c.number("zoom", 0, 1000, s.zoom, true);
    s.orbit_frames = int(c.integer("orbit_frames", 0, 100000, 0));
  }
  if (top.has("image")) {
    const Obj i = top.object("image");
    i.only({"width", "height", "background", "framebuffer"});
    s.width = int(i.integer("width", 1, 16384, s.width));
    s.height = int(i.integer("height", 1, 16384, s.height));
    if (i.has("background")) {
      const auto v = i.numbers(i.at("background"), i.path("background"), 4, 0, 1);
      s.background = {float(v[0]), float(v[1]), float(v[2]), float(v[3])};
    }
    s.framebuffer = i.choice("framebuffer", {"float", "unorm8"}, "float") == "float" ? ColorFormat::Float32 : ColorFormat::Unorm8;
  }
  if (top.has("opaque")) {
    const Obj o = top.object("opaque");
    o.only({"planes", "isosurface"});
    if (o.has("planes")) {
      const json& ps = o.at("planes");
      if (!ps.is_array()) Obj::fail(o.path("planes"), "expected an array of planes, got " + type_name(ps));
      for (size_t n = 0; n < ps.size(); ++n) {
        const Obj p(ps[n], fmt::format("{}[{}]", o.path("planes"), n));
        p.only({"center", "normal", "size", "color"});
        PlaneParams plane;
        plane.center = p.vec3("center", plane.center);
        plane.normal = p.vec3("normal", plane.normal);
        if (!(glm::length(plane.normal) > 0)) Obj::fail(p.path("normal"), "must not be zero");
        plane.size = p.number("size", 0, 1e6, plane.size, true);
        plane.color = p.color3("color", plane.color);
        s.planes.push_back(plane);
      }
    }
    if (o.has("isosurface")) {
      const Obj p = o.object("isosurface");
      p.only({"field", "value", "color"});
      IsosurfaceParams iso;
      iso.field = p.text("field", s.scalar);
      if (!p.has("value")) Obj::fail(p.path("value"), "missing: the isosurface needs a value");
      iso.value = float(p.number("value", -1e30, 1e30, 0));
      iso.color = p.color3("color", iso.color);
      s.isosurface = iso;
    }
  }
  s.seed = uint64_t(top.integer("seed", 0, INT64_MAX, 1));
  s.threads = int(top.integer("threads", 0, 1024, 0));
  const int64_t chunk_mb = top.integer("drawlist_chunk_mb", 0, 1 << 20, int64_t(s.drawlist_chunk_bytes >> 20));
  s.drawlist_chunk_bytes = size_t(chunk_mb) << 20;
  return s;
}

}  // namespace

Scene parse_scene(const std::string& text) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    // "[json.exception.out_of_range.406] number overflow parsing '1e400'":
    // the library's tag means nothing to a user; its sentence does.
    std::string why = e.what();
    if (const size_t tag = why.find("] "); why.rfind("[json.exception.", 0) == 0 && tag != std::string::npos)
      why = why.substr(tag + 2);
    // A number too large for a double names no position: find it.
    if (const size_t q = why.find("parsing '"); q != std::string::npos) {
      const std::string literal = why.substr(q + 9, why.find('\'', q + 9) - (q + 9));
      if (const size_t at = literal.empty() ? std::string::npos : text.find(literal); at != std::string::npos) {
        const size_t line = size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n')) + 1;
        const size_t column = at - (text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1) + 1;
        why += " at line " + std::to_string(line) + ", column " + std::to_string(column);
      }
    }
    throw std::runtime_error("scene: not valid JSON: " + why);
  }
  try {
    return parse(root);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("scene: ") + e.what());
  }
}

Scene read_scene_file(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  try {
    Scene s = parse_scene(std::string(bytes.begin(), bytes.end()));
    // A data file is found relative to the scene file.
    if (!s.file.empty() && std::filesystem::path(s.file).is_relative())
      s.file = (std::filesystem::path(path).parent_path() / s.file).string();
    return s;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace refsplat
