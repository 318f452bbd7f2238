// The architecture check's driver (tests/arch_test.sh): prints the image hash
// of every golden case, one line each, so that an x86-64 build and an
// aarch64 build (under qemu) can be compared line by line. Cases: every
// built-in example (all five techniques, small), the demo DrawList and the
// random DrawList of every GL state class, each through every raster tier
// into float and 8-bit framebuffers.
#include <cstdio>
#include <exception>
#include <string>

#include "conformance/suite_cases.h"
#include "demo/demo_drawlist.h"
#include "io/image_hash.h"
#include "raster/renderer.h"
#include "scene/examples.h"
#include "scene/scene_volume_steps.h"
#include "splat/frame.h"
#include "../test_util.h"

using namespace refsplat;

namespace {

void print_hashes(const std::string& name, const DrawList& dl) {
  const std::pair<RasterPath, const char*> paths[] = {
      {RasterPath::Reference, "reference"}, {RasterPath::Scalar, "scalar"}, {RasterPath::Simd, "simd"}, {RasterPath::Wide, "wide"}};
  for (const auto& [path, path_name] : paths)
    for (const ColorFormat format : {ColorFormat::Float32, ColorFormat::Unorm8}) {
      Framebuffer fb(dl.width(), dl.height(), format);
      RasterOptions o;
      o.path = path;
      o.threads = 1;  // one thread: TBB's workers stall under qemu-user; natively the bytes are the same for any count
      o.tile_size = 32;
      rasterize(dl, fb, o);
      std::printf("%s %s %s %s\n", name.c_str(), path_name, format == ColorFormat::Float32 ? "float" : "unorm8",
                  hex64(hash_framebuffer(fb)).c_str());
    }
}

}  // namespace

int main() {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line at a time: qemu runs are slow to watch
  try {
    for (const std::string& example : example_names()) {
      Scene s = example_scene(example);
      s.size = std::min(s.size, 20);
      s.width = s.height = 96;
      s.threads = 1;
      const SceneRenderer r(s, procedural_scene_volume(s));
      print_hashes(example, r.draw_list(3));  // frame 3: animated techniques move
    }
    Scene icons = example_scene("tornado-noise");  // Noise Splats with icons and coloured dots (8.4)
    icons.size = 12;
    icons.width = icons.height = 96;
    icons.noise.icons = true;
    icons.noise.color_by = "height";
    icons.threads = 1;
    print_hashes("tornado-noise-icons", SceneRenderer(icons, procedural_scene_volume(icons)).draw_list(1));
    print_hashes("demo", make_demo_drawlist(128, 128));
    print_hashes("random-stream", test::random_drawlist(42, 96, 64, 1500));
    // The conformance suite's GL-rule cases: the suite must be the same
    // bytes on any machine (docs/conformance.md).
    for (const conformance::SuiteCase& c : conformance::gl_rule_cases()) print_hashes("suite-" + c.id, c.drawlist());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arch_hashes: %s\n", e.what());
    return 1;
  }
  return 0;
}
