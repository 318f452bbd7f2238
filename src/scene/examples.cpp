#include "scene/examples.h"

#include <stdexcept>

namespace refsplat {

std::vector<std::string> example_names() { return {"tornado", "tornado-line-bundles", "tornado-vands"}; }

Scene example_scene(const std::string& name) {
  if (name == "tornado-vands") {
    // Velocity magnitude volume-rendered, icons coloured by height (thesis 6-6).
    Scene s = example_scene("tornado");
    s.technique = Technique::TexturedSplats;
    s.size = 32;
    s.textured.technique = TexturedTechnique::VandS;
    s.icon_color_by = "height";
    s.icon_colormap = "hot-to-cold";
    s.colormap = "grey";
    s.opacity = {{0.05f, 0.0f}, {0.15f, 0.08f}, {0.32f, 0.3f}};
    return s;
  }
  if (name == "tornado-line-bundles") {
    Scene s = example_scene("tornado");
    s.technique = Technique::LineBundles;
    s.size = 32;
    s.select_range = std::make_pair(0.15f, 10.0f);
    s.range = std::make_pair(0.1f, 0.32f);
    s.color_by_scalar = true;
    s.colormap = "cold-to-hot";
    s.line_bundles.lines = 25;
    s.line_bundles.opacity = 0.2f;
    s.line_bundles.splat_size = 1.5;
    s.line_bundles.vec_scale = 2.0;
    s.background = {0, 0, 0, 1};
    return s;
  }
  if (name != "tornado")
    throw std::invalid_argument("unknown example '" + name + "' (known: tornado, tornado-line-bundles, tornado-vands)");
  Scene s;
  s.procedural = "tornado";
  s.size = 48;
  s.scalar = "magnitude";
  s.colormap = "cold-to-hot";
  s.opacity = {{0.05f, 0.0f}, {0.12f, 0.03f}, {0.32f, 0.22f}};
  s.select_range = std::make_pair(0.08f, 10.0f);
  s.kind = SplatKind::Texture;
  s.splat_size = 1.0;
  s.projection = Projection::Perspective;
  s.eye = glm::dvec3(2.9, -1.7, 1.5);
  s.target = glm::dvec3(0.5, 0.5, 0.45);
  s.up = {0, 0, 1};
  s.width = s.height = 512;
  s.background = {0.02f, 0.02f, 0.04f, 1.0f};
  PlaneParams floor;
  floor.center = {0.5, 0.5, -0.02};
  floor.normal = {0, 0, 1};
  floor.size = 1.6;
  floor.color = {0.35f, 0.33f, 0.3f};
  s.planes.push_back(floor);
  return s;
}

}  // namespace refsplat
