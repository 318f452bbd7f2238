// Renders a scene with the installed library and prints the image's hash:
// the tornado's magnitude as texture splats, the scene given as JSON.
#include <cstdio>
#include <exception>

#include <refsplat/refsplat.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer OUT.png\n");
    return 2;
  }
  try {
    const refsplat::Scene scene = refsplat::parse_scene(R"({
      "data": {"procedural": "tornado", "size": 24},
      "selection": {"range": [0.08, 10]},
      "image": {"width": 128, "height": 128}
    })");
    const refsplat::SceneRenderer renderer(scene, refsplat::load_scene_volume(scene));
    const refsplat::Framebuffer fb = renderer.render(0, refsplat::RasterOptions{});
    refsplat::write_image(fb, argv[1]);
    std::printf("refsplat %s: %s, hash %s\n", REFSPLAT_VERSION, argv[1],
                refsplat::hex64(refsplat::hash_framebuffer(fb)).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
