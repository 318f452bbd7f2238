#include "gallery.h"

#include <fmt/core.h>

#include <filesystem>
#include <functional>
#include <stdexcept>

#include "io/contact_sheet.h"
#include "splat/frame.h"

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

Panel panel(const std::string& label, const Scene& s) {
  return Panel{label, SceneRenderer(s).render(0, RasterOptions{})};
}

}  // namespace

std::vector<std::string> gallery_names() { return {"line-bundles"}; }

std::vector<std::string> write_gallery(const std::string& technique, const std::string& dir, int size, int threads) {
  if (technique != "line-bundles") throw std::runtime_error("unknown gallery '" + technique + "' (known: line-bundles)");
  std::filesystem::create_directories(dir);
  std::vector<std::string> files;
  auto sheet = [&](const std::string& name, const std::string& title, const std::vector<Panel>& panels, int cols) {
    const std::string path = (std::filesystem::path(dir) / (name + ".png")).string();
    write_contact_sheet(panels, cols, title, path);
    files.push_back(path);
  };
  const Scene base = bundle_base(size, threads);
  {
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
  {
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
  {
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
  {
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
  {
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
  return files;
}

}  // namespace refsplat
