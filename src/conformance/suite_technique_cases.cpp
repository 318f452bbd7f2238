// The techniques set: each technique's typical frames, made from scene
// files (kept in the suite beside their DrawLists) on the procedural
// tornado, small enough that the whole set replays in seconds.
#include <string>

#include "conformance/suite_cases.h"
#include "io/scene_file.h"
#include "splat/frame.h"
#include "io/scene_volume.h"

namespace refsplat::conformance {
namespace {

// The parts every technique scene shares: the tornado at `size`³, a
// 128 x 128 perspective view, and what is particular to the case.
std::string scene(int size, const std::string& rest) {
  return "{\n  \"refsplat_scene\": 1,\n  \"data\": {\"procedural\": \"tornado\", \"size\": " + std::to_string(size) +
         "},\n  \"camera\": {\"projection\": \"perspective\", \"eye\": [2.9, -1.7, 1.5], \"target\": [0.5, 0.5, 0.45], "
         "\"up\": [0, 0, 1]},\n  \"image\": {\"width\": 128, \"height\": 128, \"background\": [0.02, 0.02, 0.04, 1]},\n" +
         rest + "\n}\n";
}

const char* kOpacity = "[[0.05, 0.0], [0.12, 0.05], [0.32, 0.35]]";

std::string scalar_scene(const std::string& kind, const std::string& kernel, const std::string& model) {
  return scene(16, std::string("  \"scalar\": \"magnitude\",\n  \"transfer_function\": {\"colormap\": \"cold-to-hot\", "
                               "\"opacity\": ") +
                       kOpacity + "},\n  \"selection\": {\"range\": [0.08, 10]},\n  \"splat\": {\"kind\": \"" + kind +
                       "\", \"kernel\": \"" + kernel + "\"},\n  \"optical_model\": \"" + model + "\"");
}

}  // namespace

std::vector<SuiteCase> technique_cases() {
  std::vector<SuiteCase> cases;
  auto add = [&](std::string id, std::string feature, std::string tolerance, std::string json, int frame = 0) {
    cases.push_back({std::move(id), "techniques", std::move(feature), std::move(tolerance), std::move(json), frame, {}});
  };
  for (const char* kind : {"constant", "polygon", "gaussian-mesh", "texture"})
    add(std::string("scalar-") + kind, std::string("scalar splatting, ") + kind +
                                           " splats, Crawfis's max kernel, over (thesis 3, 6.8)",
        std::string(kind) == "texture" ? "splats-textured" : "splats-shaded", scalar_scene(kind, "crawfis-max", "over"));
  for (const char* kernel : {"gaussian", "max-quadratic"})
    add(std::string("scalar-texture-") + kernel, std::string("scalar splatting, texture splats, the ") + kernel +
                                                     " kernel (thesis 3.3)",
        "splats-textured", scalar_scene("texture", kernel, "over"));
  add("scalar-emission", "scalar splatting, the emission model (ONE, ONE) (thesis 3.4)", "splats-textured",
      scalar_scene("texture", "crawfis-max", "emission"));
  add("scalar-absorption", "scalar splatting, the absorption model (ZERO, ONE_MINUS_SRC_ALPHA) (thesis 3.4)",
      "splats-textured", scalar_scene("texture", "crawfis-max", "absorption"));
  add("scalar-opaque-plane", "scalar splats over an opaque lit plane: depth test without depth writes (thesis 6.7)",
      "splats-textured",
      scene(24, std::string("  \"scalar\": \"magnitude\",\n  \"transfer_function\": {\"opacity\": ") + kOpacity +
                    "},\n  \"selection\": {\"range\": [0.08, 10]},\n  \"opaque\": {\"planes\": [{\"center\": [0.5, 0.5, "
                    "0.4], \"normal\": [0, 0, 1], \"size\": 0.8, \"color\": [0.35, 0.33, 0.3]}]}"));
  for (const char* smooth : {"true", "false"})
    add(std::string("line-bundles-") + (smooth[0] == 't' ? "smooth" : "aliased"),
        std::string("Line Bundles, 25 ") + (smooth[0] == 't' ? "anti-aliased" : "aliased") +
            " lines a bundle, colour-coded (thesis 5)",
        smooth[0] == 't' ? "line-bundles-smooth" : "line-bundles-aliased",
        scene(16, std::string("  \"technique\": \"line-bundles\",\n  \"selection\": {\"range\": [0.15, 10]},\n"
                              "  \"transfer_function\": {\"range\": [0.1, 0.32]},\n  \"line_bundles\": {\"lines\": 25, "
                              "\"smooth\": ") +
                      smooth + ", \"opacity\": 0.3, \"size\": 1.5, \"vec_scale\": 2.0, \"color_by_scalar\": true}"));
  for (const char* kind : {"vectors", "veccloud"})
    add(std::string("textured-") + kind, std::string("Textured Splats, ") + kind + " (thesis 6.3, 6.4)", "splats-icons",
        scene(16, std::string("  \"technique\": \"textured-splats\",\n  \"textured\": {\"kind\": \"") + kind +
                      "\"},\n  \"transfer_function\": {\"opacity\": " + kOpacity + "}"));
  for (int frame : {0, 5})
    add("textured-vands-frame-" + std::to_string(frame),
        "Textured Splats, VandS, frame " + std::to_string(frame) + " of its loop (thesis 6.5, 6.6)", "splats-icons",
        scene(16, std::string("  \"technique\": \"textured-splats\",\n  \"textured\": {\"kind\": \"vands\", \"icon_color_by\": \"height\", "
                              "\"icon_colormap\": \"hot-to-cold\"},\n"
                              "  \"transfer_function\": {\"colormap\": \"grey\", \"opacity\": ") +
                      kOpacity + "}"),
        frame);
  add("hair-splats-surface", "Hair Splats, a hairy surface with its opaque contour (thesis 7.2)", "hairs",
      scene(24, "  \"technique\": \"hair-splats\",\n  \"transfer_function\": {\"range\": [0.1, 0.32]},\n"
                "  \"hairs\": {\"contour\": 0.2, \"flip_normal\": true, \"width\": 0.5, \"count\": 3, \"segments\": 4}"));
  add("hair-splats-time", "Hair Splats, time-evolving glyphs (thesis 7.3)", "hairs",
      scene(16, "  \"technique\": \"hair-splats\",\n  \"selection\": {\"range\": [0.15, 10]},\n"
                "  \"transfer_function\": {\"range\": [0.1, 0.32]},\n"
                "  \"hairs\": {\"time_evolving\": true, \"next_time\": 40, \"count\": 4, \"segments\": 4, \"opacity\": 0.5}"));
  for (int frame : {0, 3})
    add("noise-splats-frame-" + std::to_string(frame),
        "Noise Splats, stretched dots of the x-velocity, frame " + std::to_string(frame) + " (thesis 8)", "splats-icons",
        scene(16, std::string("  \"technique\": \"noise-splats\",\n  \"transfer_function\": {\"opacity\": ") + kOpacity +
                      "},\n  \"noise\": {\"field\": \"velocity_x\", \"range\": [0, 0.2], \"generator\": \"stretched\", "
                      "\"max_dots\": 10, \"granularity\": 3}"),
        frame);
  return cases;
}

std::vector<SuiteCase> suite_cases(const std::string& set) {
  if (set == "core") return gl_rule_cases();
  if (set == "techniques") return technique_cases();
  if (set == "all") {
    std::vector<SuiteCase> all = gl_rule_cases();
    for (SuiteCase& c : technique_cases()) all.push_back(std::move(c));
    return all;
  }
  throw std::invalid_argument("unknown suite set '" + set + "' (known: core, techniques, all)");
}

DrawList case_drawlist(const SuiteCase& c, int threads) {
  if (c.drawlist) return c.drawlist();
  Scene s = parse_scene(c.scene_json);
  s.threads = threads;
  const SceneRenderer sr(s, load_scene_volume(s));
  return sr.draw_list(c.frame);
}

}  // namespace refsplat::conformance
