#include "scene/examples.h"

#include <stdexcept>

namespace refsplat {

std::vector<std::string> example_names() {
  return {"tornado", "tornado-line-bundles", "tornado-vands", "tornado-hairs", "tornado-hairs-time", "tornado-noise"};
}

Scene example_scene(const std::string& name) {
  if (name == "tornado-noise") {
    // Noise Splats (thesis 8-20): |v| volume-rendered, the positive
    // x-component of the velocity as the density of stretched dots.
    Scene s = example_scene("tornado");
    s.technique = Technique::NoiseSplats;
    s.size = 32;
    s.noise.field = "velocity_x";
    s.noise.range = std::make_pair(0.0f, 0.2f);
    s.noise.generator = NoiseGenerator::Stretched;
    s.noise.max_dots = 10;
    s.noise.granularity = 3;
    s.opacity = {{0.05f, 0.0f}, {0.12f, 0.08f}, {0.32f, 0.4f}};
    return s;
  }
  if (name == "tornado-hairs") {
    // A hairy surface (thesis 7-2): the |v| contour, hairs growing out of it
    // along grad |v| and bending into the velocity.
    Scene s = example_scene("tornado");
    s.technique = Technique::HairSplats;
    s.size = 48;
    s.select_range.reset();
    s.range = std::make_pair(0.1f, 0.32f);
    HairParams& h = s.hairs;
    h.contour = 0.2;
    h.flip_normal = true;  // grad |v| points into the tube's wall: grow outward
    h.width = 0.5;
    h.count = 4;
    h.segments = 6;
    h.percent_norm = {1.0, 0.8, 0.5, 0.2, 0.0, 0.0};
    h.stiffness = {0.25, 0.25, 0.3, 0.4, 0.6, 1.0};
    h.root_color = {0.0f, 0.0f, 0.1f};
    h.vector_color = {0.15f, 0.1f, 1.0f};
    h.opacity = {1.0f, 1.0f, 1.0f, 0.9f, 0.8f, 0.6f, 0.3f};
    return s;
  }
  if (name == "tornado-hairs-time") {
    // Time-evolving glyphs (thesis 7-5): hairs start along v(t) and end
    // along v(t + 10), black roots, pale pink heads, semi-transparent.
    Scene s = example_scene("tornado");
    s.technique = Technique::HairSplats;
    s.size = 32;
    s.select_range = std::make_pair(0.15f, 10.0f);
    s.range = std::make_pair(0.1f, 0.32f);
    HairParams& h = s.hairs;
    h.time_evolving = true;
    h.next_time = 40.0;
    h.count = 6;
    h.segments = 4;
    h.percent_norm = {1.0, 0.67, 0.33, 0.0};
    h.stiffness = {0.5, 0.5, 0.5, 0.5};
    h.root_color = {0.0f, 0.0f, 0.0f};
    h.vector_color = {0.95f, 0.25f, 1.0f};
    h.opacity = {0.5f, 0.5f, 0.5f, 0.4f, 0.3f};
    return s;
  }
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
    throw std::invalid_argument("unknown example '" + name + "' (known: tornado, tornado-line-bundles, tornado-vands, tornado-hairs, tornado-hairs-time, tornado-noise)");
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
