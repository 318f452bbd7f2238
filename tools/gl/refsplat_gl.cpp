// refsplat-gl: replays a DrawList file through OpenGL in a headless context
// (EGL, or OSMesa where EGL cannot make one; --context chooses), reads back RGBA8 and writes the image, so that a GL
// implementation (Mesa's llvmpipe or softpipe via GALLIUM_DRIVER, or a GPU's
// vendor driver) can be compared with refsplat's output (`refsplat diff`).
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <chrono>
#include <cstdio>

#include "glreplay/gl_replay.h"
#include "io/atomic_file.h"
#include "io/drawlist_file.h"
#include "io/image_hash.h"
#include "io/image_io.h"

using namespace refsplat;

int main(int argc, char** argv) {
  CLI::App app{"refsplat-gl: replay a refsplat DrawList (.rsdl) through OpenGL and write the read-back image"};
  std::string in, out;
  bool alpha = false;
  std::string context = "auto";
  app.add_option("drawlist", in, "the .rsdl file")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", out, "output image (.png, .tif)")->required();
  app.add_flag("--alpha", alpha, "keep the alpha channel");
  app.add_option("--context", context, "the headless GL context: egl, osmesa, or auto (EGL, else OSMesa)")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  remove_temporaries_on_interrupt();
  try {
    const DrawList dl = read_drawlist_file(in);
    GlReplayer gl(dl.width(), dl.height(), parse_gl_context_kind(context));
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<uint8_t> rgba = gl.replay(dl);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<uint8_t> top(rgba.size());
    const size_t row = size_t(dl.width()) * 4;
    for (int y = 0; y < dl.height(); ++y)
      std::copy_n(rgba.data() + size_t(y) * row, row, top.data() + size_t(dl.height() - 1 - y) * row);
    write_rgba8_image(top, dl.width(), dl.height(), out, alpha);
    fmt::print("{}: {}x{}, {} primitives, {:.3f} s on {}, hash {}\n", out, dl.width(), dl.height(), dl.primitive_count(),
               secs, gl.renderer(), hex64(hash_bytes(rgba.data(), rgba.size())));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "refsplat-gl: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
