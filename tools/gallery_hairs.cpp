// `refsplat gallery hair-splats`: the thesis's figures 7-1 to 7-5 on the
// tornado, and sweeps of each Hair Splats parameter group.
#include <fmt/core.h>

#include "gallery_p.h"
#include "scene/examples.h"

namespace refsplat {

namespace {

Scene sized(Scene s, int size, int threads) {
  s.width = s.height = size;
  s.threads = threads;
  return s;
}

}  // namespace

void hair_gallery(int size, int threads, Sheets& sheet) {
  const Scene surface = sized(example_scene("tornado-hairs"), size, threads);
  const Scene glyphs = sized(example_scene("tornado-hairs-time"), size, threads);
  if (sheet.take()) {
    Scene sparse = surface;  // 7-1: one hair per point
    sparse.hairs.count = 1;
    Scene several = surface;  // 7-2: several, with a long last segment along the flow
    several.hairs.count = 8;
    several.hairs.stiffness.back() = 2.0;
    Scene close = several;  // 7-3: a close-up of 7-2
    close.zoom = 3.5;
    close.target = glm::dvec3(0.55, 0.35, 0.75);
    sheet("hairy-surfaces", "Hairy surfaces on the tornado's |v| = 0.2 contour (figures 7-1, 7-2, 7-3)",
          {render_panel("7-1: one hair per point", sparse), render_panel("7-2: eight hairs per point", several),
           render_panel("7-3: close-up of 7-2", close)},
          3);
  }
  if (sheet.take()) {
    Scene one = glyphs;  // 7-4: one opaque hair per point, black root, pink head
    one.hairs.count = 1;
    one.hairs.opacity.assign(5, 1.0f);
    one.hairs.vector_color = {0.95f, 0.35f, 1.0f};
    Scene many = glyphs;  // 7-5: eighteen fairly transparent hairs per point
    many.hairs.count = 18;
    many.hairs.opacity.assign(5, 0.15f);
    sheet("time-glyphs", "Time-evolving glyphs: v(t = 0) to v(t = 40) (figures 7-4, 7-5)",
          {render_panel("7-4: one opaque hair per point", one), render_panel("7-5: eighteen transparent hairs", many)}, 2);
  }
  if (sheet.take()) {
    struct Profile {
      const char* label;
      std::vector<double> percent_norm, stiffness;
    };
    const Profile profiles[] = {
        {"normal only (PercentNorm 1)", {1, 1, 1, 1, 1, 1}, {0.3, 0.3, 0.3, 0.3, 0.3, 0.3}},
        {"vector only (PercentNorm 0)", {0, 0, 0, 0, 0, 0}, {0.3, 0.3, 0.3, 0.3, 0.3, 0.3}},
        {"abrupt bend", {1, 1, 1, 0, 0, 0}, {0.3, 0.3, 0.3, 0.3, 0.3, 0.3}},
        {"smooth bend", {1, 0.8, 0.6, 0.4, 0.2, 0}, {0.3, 0.3, 0.3, 0.3, 0.3, 0.3}},
        {"long wispy ends (Stiffness 3)", {1, 0.5, 0, 0, 0, 0}, {0.2, 0.2, 0.3, 0.5, 1.5, 3.0}},
        {"short stiff tufts", {1, 0.9, 0.8, 0.7, 0.6, 0.5}, {0.1, 0.1, 0.1, 0.1, 0.1, 0.1}},
    };
    std::vector<Panel> p;
    for (const Profile& pr : profiles) {
      Scene s = surface;
      s.hairs.percent_norm = pr.percent_norm;
      s.hairs.stiffness = pr.stiffness;
      p.push_back(render_panel(pr.label, s));
    }
    sheet("profiles", "Hair shapes: PercentNorm and Stiffness per segment (section 7.2)", p, 3);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    for (int n : {1, 3, 8, 16}) {
      Scene s = surface;
      s.hairs.count = n;
      p.push_back(render_panel(fmt::format("{} hairs per point", n), s));
    }
    sheet("hairs-per-splat", "Hairs per splat point: several are needed for a continuous texture (7.2)", p, 4);
  }
  if (sheet.take()) {
    // Seven vertices: root, splat and head weights.
    struct Blend {
      const char* label;
      std::vector<float> root, vec, splat;
      float jitter = 0.02f;
    };
    const Blend blends[] = {
        {"splat colour only", {0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 1}},
        {"root -> splat -> head", {1, 0.6, 0.2, 0, 0, 0, 0}, {0, 0, 0, 0, 0.3, 0.6, 1}, {0, 0.4, 0.8, 1, 0.7, 0.4, 0}},
        {"root -> head", {1, 0.83f, 0.67f, 0.5f, 0.33f, 0.17f, 0}, {0, 0.17f, 0.33f, 0.5f, 0.67f, 0.83f, 1}, {0, 0, 0, 0, 0, 0, 0}},
        {"splat with HSV jitter 0.2", {0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 1}, 0.2f},
    };
    std::vector<Panel> p;
    for (const Blend& b : blends) {
      Scene s = surface;
      s.hairs.root_color = {0.6f, 1.0f, 0.5f};  // a dark blue root
      s.hairs.vector_color = {0.12f, 0.8f, 1.0f};  // an orange head
      s.hairs.root_blend = b.root;
      s.hairs.vec_blend = b.vec;
      s.hairs.splat_blend = b.splat;
      s.hairs.hsv_jitter.assign(7, glm::vec3(b.jitter));
      p.push_back(render_panel(b.label, s));
    }
    sheet("color-blends", "Vertex colours: root, splat and head colour weights, HSV jitter (7.2)", p, 4);
  }
  if (sheet.take()) {
    // 7.4's problem and its remedy: heads fading to white and roots to black.
    std::vector<Panel> p;
    for (const bool rgb : {false, true}) {
      Scene s = glyphs;
      s.hairs.count = 3;
      s.hairs.opacity.assign(5, 0.8f);
      s.hairs.color_space = rgb ? HairColorSpace::Rgb : HairColorSpace::Hsv;
      s.hairs.root_color = {0, 0, 0};
      s.hairs.vector_color = rgb ? glm::vec3(1, 1, 1) : glm::vec3(0, 0, 1);  // white (HSV white has hue 0, red)
      s.hairs.root_blend = {1, 0.5f, 0, 0, 0};
      s.hairs.splat_blend = {0, 0.5f, 1, 0.5f, 0};
      s.hairs.vec_blend = {0, 0, 0, 0.5f, 1};
      p.push_back(render_panel(rgb ? "RGB: black, splat, white" : "HSV: white drags red in", s));
    }
    sheet("color-space", "Black roots and white heads: HSV sums drag a hue in, RGB sums do not (7.4)", p, 2);
  }
}

}  // namespace refsplat
