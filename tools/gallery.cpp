#include "gallery.h"

#include "gallery_p.h"

#include <fmt/core.h>

#include <filesystem>
#include <algorithm>
#include <functional>
#include <stdexcept>

#include "io/animation.h"
#include "io/contact_sheet.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"
#include "splat/vector_icons.h"

namespace refsplat {

namespace {

// The tornado with homogeneous line bundles, as in the thesis's figures 5-1 to 5-31.
Scene bundle_base(int size, int threads) {
  Scene s = example_scene("tornado-line-bundles");
  s.size = 24;
  s.color_by_scalar = false;
  s.line_bundles.base_color = {0.9f, 0.55f, 0.2f};
  s.line_bundles.smooth = false;
  s.line_bundles.opacity = 0.3f;
  s.width = s.height = size;
  s.threads = threads;
  s.planes.clear();
  return s;
}

Panel panel(const std::string& label, const Scene& s, int frame = 0) { return render_panel(label, s, frame); }

void textured_gallery(const std::string& dir, int size, int threads, Sheets& sheet) {
  Scene base = example_scene("tornado-vands");
  base.width = base.height = size;
  base.threads = threads;
  const Kernel k(KernelKind::CrawfisMax);
  IconTableParams spec = base.icons;
  spec.seed = base.seed;
  const IconTable table(k, spec, IconTextureKind::IconsAndFootprint);
  const int n = spec.resolution;
  if (sheet.take())
    sheet("splat-texture", "Textured splat: one texture, opacity and intensity (figure 6-1)",
          {Panel{"opacity", channel_image(table.opacity(spec.foreshortening - 1, 0), n, size)},
           Panel{"intensity", channel_image(table.intensity(spec.foreshortening - 1, 0), n, size)}},
          2);
  for (const bool opacity : {false, true}) {
    if (!sheet.take()) continue;
    std::vector<Panel> p;
    for (int r = 0; r < spec.foreshortening; ++r)
      for (int ph = 0; ph < spec.phases; ++ph)
        p.push_back(Panel{"", channel_image(opacity ? table.opacity(r, ph) : table.intensity(r, ph), n, 64)});
    sheet(opacity ? "table-opacity" : "table-intensity",
          std::string("Texture table, ") + (opacity ? "opacity" : "intensity") +
              ": foreshortening down, animation phase across (figures 6-2 to 6-5)",
          p, spec.phases);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    Scene vectors = base;
    vectors.textured.technique = TexturedTechnique::Vectors;
    vectors.icon_color_by.clear();
    vectors.colormap = "cold-to-hot";
    vectors.textured.stretch = true;
    p.push_back(panel("Vectors (6-8): icons only, coloured by |v|, stretched", vectors));
    Scene cloud = base;
    cloud.textured.technique = TexturedTechnique::VecCloud;
    cloud.icon_color_by.clear();
    cloud.textured.icon_color = {1.0f, 0.85f, 0.3f};
    p.push_back(panel("VecCloud (6-9): |v| with yellow icons", cloud));
    p.push_back(panel("VandS (6-6): |v| grey, icons by height", base));
    sheet("techniques", "Textured splats: the three techniques", p, 3);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    std::vector<Framebuffer> frames;
    const SceneRenderer r(base, load_scene_volume(base));
    for (int f = 0; f < 16; ++f) {
      frames.push_back(r.render(f, RasterOptions{}));
      p.push_back(Panel{fmt::format("frame {}", f), frames.back()});
    }
    sheet("loop", "Textured splats: a 16-frame loop of the tornado (VandS, phase speed 1/16)", p, 8);
    const std::string gif = (std::filesystem::path(dir) / "loop.gif").string();
    write_gif(frames, 10, gif);
    sheet.files.push_back(gif);
  }
}

}  // namespace

// A texture channel as a grey image, enlarged with nearest-neighbour.
Framebuffer channel_image(const std::vector<float>& v, int n, int size) {
  Framebuffer fb(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float c = v[size_t(y * n / size) * size_t(n) + size_t(x * n / size)];
      const size_t p = size_t(y) * size_t(size) + size_t(x);
      for (int k = 0; k < 3; ++k) fb.plane_f32(k)[p] = c;
      fb.plane_f32(3)[p] = 1;
    }
  return fb;
}

Panel render_panel(const std::string& label, const Scene& s, int frame) {
  return Panel{label, SceneRenderer(s, load_scene_volume(s)).render(frame, RasterOptions{})};
}

std::vector<std::string> gallery_names() { return {"line-bundles", "textured-splats", "hair-splats", "noise-splats"}; }

Sheets::Sheets(std::string dir, Shard shard) : dir_(std::move(dir)), shard_(shard) {}

bool Sheets::take() {
  taken_ = next_++ % shard_.count == shard_.index;
  return taken_;
}

void Sheets::operator()(const std::string& name, const std::string& title, const std::vector<Panel>& panels, int cols) {
  if (!taken_) throw std::logic_error("gallery: sheet '" + name + "' written without take()");
  const std::string path = (std::filesystem::path(dir_) / (name + ".png")).string();
  write_contact_sheet(panels, cols, title, path);
  files.push_back(path);
}

std::vector<std::string> write_gallery(const std::string& technique, const std::string& dir, int size, int threads,
                                       Shard shard) {
  const std::vector<std::string> known = gallery_names();
  if (std::find(known.begin(), known.end(), technique) == known.end())
    throw std::runtime_error("unknown gallery '" + technique + "' (known: line-bundles, textured-splats, hair-splats, noise-splats)");
  std::filesystem::create_directories(dir);
  Sheets sheet(dir, shard);
  if (technique == "noise-splats") {
    noise_gallery(size, threads, sheet);
    return sheet.files;
  }
  if (technique == "hair-splats") {
    hair_gallery(size, threads, sheet);
    return sheet.files;
  }
  if (technique == "textured-splats") {
    textured_gallery(dir, size, threads, sheet);
    return sheet.files;
  }
  const Scene base = bundle_base(size, threads);
  if (sheet.take()) {
    std::vector<Panel> p;
    const std::pair<const char*, glm::vec3> jit[] = {{"HSV jitter 0", {0, 0, 0}},
                                                     {"HSV jitter 0.1", {0.1f, 0.1f, 0.1f}},
                                                     {"HSV jitter 0.3", {0.3f, 0.3f, 0.3f}},
                                                     {"full hue", {0.5f, 0.2f, 0.2f}}};
    for (const auto& [label, j] : jit) {
      Scene s = base;
      s.line_bundles.hsv_jitter = j;
      p.push_back(panel(label, s));
    }
    sheet("hsv-jitter", "Line bundles: colour jitter (figures 5-1 to 5-4)", p, 4);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    for (int n : {2, 25, 50}) {
      Scene s = base;
      s.line_bundles.lines = n;
      p.push_back(panel(fmt::format("{} lines", n), s));
    }
    Scene s = base;
    s.line_bundles.lines = 50;
    s.line_bundles.smooth = true;
    p.push_back(panel("50 lines, anti-aliased", s));
    sheet("lines", "Line bundles: lines per bundle (figures 5-8 to 5-11)", p, 4);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    for (double size_g : {0.5, 1.0, 1.5, 2.0})
      for (double vs : {0.5, 1.0, 1.5, 2.0}) {
        Scene s = base;
        s.line_bundles.splat_size = size_g;
        s.line_bundles.vec_scale = vs;
        p.push_back(panel(fmt::format("size {:.1f}, VecScale {:.1f}", size_g, vs), s));
      }
    sheet("size-vecscale", "Line bundles: splat size (rows) by vector scale (columns) (figures 5-12 to 5-27)", p, 4);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    for (float o : {0.1f, 0.5f, 1.0f}) {
      Scene s = base;
      s.line_bundles.opacity = o;
      p.push_back(panel(fmt::format("opacity {:.1f}", o), s));
    }
    Scene s = base;
    s.line_bundles.opacity = 1.0f;
    s.line_bundles.smooth = true;
    p.push_back(panel("opacity 1.0, anti-aliased", s));
    sheet("opacity", "Line bundles: opacity (figures 5-28 to 5-31)", p, 4);
  }
  if (sheet.take()) {
    std::vector<Panel> p;
    for (bool lit : {true, false}) {
      Scene s = base;
      s.color_by_scalar = true;
      s.colormap = "cold-to-hot";
      s.line_bundles.lighting = lit;
      p.push_back(panel(lit ? "colour-coded |v|, lit" : "colour-coded |v|, unlit", s));
    }
    sheet("color-coded", "Line bundles: colour-coded by velocity magnitude, with and without lighting (5-32, 5-33)", p, 2);
  }
  return sheet.files;
}

}  // namespace refsplat
