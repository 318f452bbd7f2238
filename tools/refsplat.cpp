// The refsplat command line.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <string>

#include "demo_scene.h"
#include "io/drawlist_file.h"
#include "io/image_hash.h"
#include "io/image_io.h"
#include "raster/renderer.h"

using namespace refsplat;

namespace {

struct RasterFlags {
  int threads = 0;
  int tile = 64;
  size_t batch = 1 << 16;
  bool reference = false;
  std::string format = "float";

  void add_to(CLI::App* cmd) {
    cmd->add_option("--threads", threads, "worker threads (0: all cores)")->check(CLI::Range(0, 1024));
    cmd->add_option("--tile", tile, "tile size in pixels")->check(CLI::Range(4, 1024));
    cmd->add_option("--batch", batch, "primitives per binning batch")->check(CLI::Range(1, 1 << 28));
    cmd->add_flag("--reference", reference, "force the generic reference raster path");
    cmd->add_option("--framebuffer", format, "colour buffer: float (32-bit) or unorm8 (8-bit, as a GPU read-back)")
        ->check(CLI::IsMember({"float", "unorm8"}));
  }
  RasterOptions options() const { return {threads, tile, batch, reference}; }
  ColorFormat color_format() const { return format == "unorm8" ? ColorFormat::Unorm8 : ColorFormat::Float32; }
};

void render_and_write(const DrawList& dl, const RasterFlags& flags, const std::string& out) {
  Framebuffer fb(dl.width(), dl.height(), flags.color_format());
  const auto t0 = std::chrono::steady_clock::now();
  const RasterStats st = rasterize(dl, fb, flags.options());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_image(fb, out);
  fmt::print("{}: {}x{}, {} primitives ({} culled), {} fragments, {:.3f} s, hash {}\n", out, dl.width(), dl.height(),
             st.primitives, st.culled, st.fragments, secs, hex64(hash_framebuffer(fb)));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"refsplat: a deterministic software renderer for splat-based volume visualisation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "refsplat 0.1.0 (DrawList file version " + std::to_string(kDrawListFileVersion) + ")");

  auto* demo = app.add_subcommand("demo", "render the built-in raster demo DrawList (no data needed)");
  std::string demo_out, demo_record;
  int demo_size = 512;
  RasterFlags demo_flags;
  demo->add_option("-o,--output", demo_out, "output image (.png, .exr, .tif)")->required();
  demo->add_option("--size", demo_size, "image width and height")->check(CLI::Range(16, 16384));
  demo->add_option("--record", demo_record, "also write the DrawList to this .rsdl file");
  demo_flags.add_to(demo);

  auto* replay = app.add_subcommand("replay", "render a recorded DrawList (.rsdl) file");
  std::string replay_in, replay_out;
  RasterFlags replay_flags;
  replay->add_option("drawlist", replay_in, "the .rsdl file")->required()->check(CLI::ExistingFile);
  replay->add_option("-o,--output", replay_out, "output image (.png, .exr, .tif)")->required();
  replay_flags.add_to(replay);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    if (*demo) {
      const DrawList dl = make_demo_drawlist(demo_size, demo_size);
      if (!demo_record.empty()) write_drawlist_file(dl, demo_record);
      render_and_write(dl, demo_flags, demo_out);
    } else if (*replay) {
      render_and_write(read_drawlist_file(replay_in), replay_flags, replay_out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "refsplat: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
