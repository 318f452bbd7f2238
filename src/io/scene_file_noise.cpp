// The scene file's "noise" section (docs/noise-splats.md).
#include <fmt/core.h>

#include "io/scene_json_p.h"
#include "scene/names.h"
#include "scene/scene.h"
#include "volume/colormap.h"

namespace refsplat::scene_json {

void parse_noise(const Obj& o, Scene& s) {
  o.only({"field", "range", "generator", "rows", "columns", "max_amplitude", "max_dots", "granularity", "color",
          "color_by", "colormap", "texture_size", "sparkle", "loop_length", "icons"});
  NoiseParams& p = s.noise;
  p.field = o.text("field", p.field);
  if (o.has("range")) {
    const auto v = o.numbers(o.at("range"), o.path("range"), 2);
    if (!(v[1] > v[0])) Obj::fail(o.path("range"), "needs lo < hi");
    p.range = std::make_pair(float(v[0]), float(v[1]));
  }
  p.generator = noise_generator_from_string(o.choice("generator", noise_generator_names(), to_string(p.generator)));
  p.rows = int(o.integer("rows", 1, 256, p.rows));
  p.columns = int(o.integer("columns", 1, 64, p.columns));
  p.max_amplitude = o.number("max_amplitude", 0, 1, p.max_amplitude);
  p.max_dots = int(o.integer("max_dots", 0, 100000, p.max_dots));
  p.granularity = o.number("granularity", 0.5, 256, p.granularity);
  p.color = o.color3("color", p.color);
  p.color_by = o.text("color_by", p.color_by);
  p.colormap = o.choice("colormap", ColorMap::names(), p.colormap);
  p.texture_size = int(o.integer("texture_size", 4, 1024, p.texture_size));
  if (p.granularity > p.texture_size / 4.0)
    Obj::fail(o.path("granularity"), fmt::format("must be at most texture_size / 4 = {} texels", p.texture_size / 4.0));
  p.sparkle = o.flag("sparkle", p.sparkle);
  p.loop_length = int(o.integer("loop_length", 1, 4096, p.loop_length));
  p.icons = o.flag("icons", p.icons);
  if (p.icons && p.generator == NoiseGenerator::WhiteNoise)
    Obj::fail(o.path("icons"), "the combined icon table needs a dot generator, not white-noise");
}

}  // namespace refsplat::scene_json
