// The refsplat command line.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/format.h>
#include <unistd.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <string>

#include "scene/names.h"
#include "demo/demo_drawlist.h"
#include "gallery.h"
#include "progress.h"
#include "io/animation.h"
#include "io/cf_time.h"
#include "io/atomic_file.h"
#include "io/drawlist_file.h"
#include "io/image_compare.h"
#include "io/image_hash.h"
#include "io/image_io.h"
#include "io/scene_file.h"
#include "io/volume_file.h"
#include "raster/renderer.h"
#include "util/version.h"
#include "volume/derived.h"
#include "io/scene_volume.h"
#include "scene/examples.h"
#include "splat/frame.h"

using namespace refsplat;
using refsplat::cli::Progress;
using refsplat::cli::Stage;

namespace {

struct RasterFlags {
  int threads = 0;
  int tile = RasterOptions{}.tile_size;
  size_t batch = RasterOptions{}.batch_primitives;
  bool reference = false;
  std::string path;
  bool alpha = false;
  bool quiet = false;
  std::string format;

  void add_to(CLI::App* cmd, bool with_format = true) {
    cmd->add_flag("-q,--quiet", quiet, "no progress display (it shows on a terminal for work over a second)")
        ->each([](const std::string&) { cli::set_quiet(true); });
    cmd->add_option("--threads", threads, "worker threads (0: all cores, or the scene's setting)")->check(CLI::Range(0, 1024));
    cmd->add_option("--tile", tile, "tile size in pixels")->check(CLI::Range(4, 1024))->capture_default_str();
    cmd->add_option("--batch", batch, "primitives per binning batch")->check(CLI::Range(1, 1 << 28))->capture_default_str();
    cmd->add_flag("--reference", reference, "force the generic reference raster path (the same as --path reference)");
    cmd->add_option("--path", path, "raster kernel tier: reference, scalar or simd (default: simd, or REFSPLAT_RASTER_PATH)")
        ->check(CLI::IsMember({"reference", "scalar", "simd"}));
    cmd->add_flag("--alpha", alpha, "keep the framebuffer's alpha channel in the image (default: RGB)");
    if (with_format)
      cmd->add_option("--framebuffer", format, "colour buffer: float (32-bit) or unorm8 (8-bit, as a GPU read-back)")
          ->check(CLI::IsMember({"float", "unorm8"}));
  }
  RasterOptions options() const {
    RasterOptions o;
    o.threads = threads;
    o.tile_size = tile;
    o.batch_primitives = batch;
    if (!path.empty()) o.path = raster_path_from_string(path);
    if (reference) o.path = RasterPath::Reference;
    return o;
  }
  ColorFormat color_format(ColorFormat def) const {
    if (format.empty()) return def;
    return format == "unorm8" ? ColorFormat::Unorm8 : ColorFormat::Float32;
  }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Most primitives outside the image is a camera that misses the volume
// (an eye inside a stretched volume, a far target): say so.
void warn_if_culled(uint64_t culled, uint64_t primitives) {
  if (primitives > 0 && double(culled) > 0.05 * double(primitives))
    std::fprintf(stderr,
                 "refsplat: warning: %llu of %llu primitives (%.0f%%) were culled (outside the image or degenerate); "
                 "the camera may not frame the volume (camera.eye, camera.target, data.z_scale)\n",
                 static_cast<unsigned long long>(culled), static_cast<unsigned long long>(primitives),
                 100.0 * double(culled) / double(primitives));
}

void render_drawlist(const DrawList& dl, const RasterFlags& flags, ColorFormat format, const std::string& out) {
  Framebuffer fb(dl.width(), dl.height(), format);
  const auto t0 = std::chrono::steady_clock::now();
  RasterOptions opt = flags.options();
  std::optional<Progress> bar(std::in_place, "raster");
  opt.progress = [&](uint64_t d, uint64_t t) { (*bar)(d, t); };
  const RasterStats st = rasterize(dl, fb, opt);
  bar.reset();  // clears its line before the summary
  const double secs = seconds_since(t0);
  write_image(fb, out, flags.alpha);
  fmt::print("{}: {}x{}, {} primitives ({} culled), {} fragments, {:.3f} s, hash {}\n", out, dl.width(), dl.height(),
             st.primitives, st.culled, st.fragments, secs, hex64(hash_framebuffer(fb)));
  warn_if_culled(st.culled, st.primitives);
}

// Primitives of dl whose window-space bounds hold pixel (x, y) (bottom-up),
// as "Kind #n (command c)", the first `most` of them.
std::vector<std::string> primitives_covering(const DrawList& dl, int x, int y, size_t most) {
  std::vector<std::string> out;
  uint32_t state = 0;
  uint64_t n = 0;
  for (size_t ci = 0; ci < dl.commands().size() && out.size() < most; ++ci) {
    const Command& c = dl.commands()[ci];
    if (c.op == Op::SetState) state = c.index;
    const PipelineState& st = dl.states()[state];
    auto check = [&](float x0, float y0, float x1, float y1, const char* kind, uint64_t index) {
      if (x + 1 > x0 && x < x1 && y + 1 > y0 && y < y1 && out.size() < most)
        out.push_back(fmt::format("{} #{} (command {}, state {})", kind, index, ci, state));
    };
    if (c.op == Op::Triangles || c.op == Op::Quads) {
      const uint32_t per = c.op == Op::Triangles ? 3 : 4;
      for (uint32_t i = 0; i < c.count; i += per, ++n) {
        float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
        for (uint32_t k = 0; k < per; ++k) {
          const Vertex& v = dl.vertices()[c.index + i + k];
          x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
        }
        check(x0, y0, x1, y1, per == 3 ? "triangle" : "quad", n);
      }
    } else if (c.op == Op::Lines || c.op == Op::Points) {
      const uint32_t per = c.op == Op::Lines ? 2 : 1;
      const float r = 0.5f * (c.op == Op::Lines ? st.line_width : st.point_size) + 1.0f;
      for (uint32_t i = 0; i < c.count; i += per, ++n) {
        const LineVertex& a = dl.line_vertices()[c.index + i];
        const LineVertex& b = dl.line_vertices()[c.index + i + per - 1];
        check(std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::max(a.x, b.x) + r, std::max(a.y, b.y) + r,
              per == 2 ? "line" : "point", n);
      }
    }
  }
  return out;
}

// One line per field: kind, value range, missing points.
void print_fields(const Volume& v) {
  for (const Field& f : v.fields()) {
    const std::string derived = fmt::format("{}", fmt::join(derivable_names(f), ", "));
    const std::string units = f.units.empty() ? "" : ", " + f.units;
    if (f.kind == FieldKind::Scalar) {
      const auto r = value_range(f);
      double sum = 0;
      size_t n = 0;
      for (float x : f.data)
        if (x == x) sum += x, ++n;
      fmt::print("  {} (scalar{}{}): range {}, mean {}, {} missing; derives {}\n", f.name, units,
                 f.origin.empty() ? "" : ", " + f.origin, r ? fmt::format("[{:g}, {:g}]", r->first, r->second) : "none",
                 n ? fmt::format("{:g}", sum / double(n)) : "none", f.missing, derived);
    } else {
      fmt::print("  {} (vector{}{}): {} missing; derives {}\n", f.name, units, f.origin.empty() ? "" : ", " + f.origin,
                 f.missing, derived);
    }
  }
}

// The scene's volume, with what its reader noticed shown as warnings.
Volume scene_volume_warned(const Scene& scene) {
  std::vector<std::string> warnings;
  Volume v = load_scene_volume(scene, &warnings);
  for (const std::string& w : warnings) std::fprintf(stderr, "refsplat: warning: %s\n", w.c_str());
  return v;
}

// Every output a command will write, checked before any work: a directory
// that does not exist or cannot be written to fails now, not after the
// last frame. Empty paths are skipped.
void check_outputs(std::initializer_list<std::string> paths) {
  for (const std::string& out : paths) {
    if (out.empty()) continue;
    const std::filesystem::path dir = std::filesystem::path(out).parent_path();
    const std::string d = dir.empty() ? "." : dir.string();
    std::error_code ec;
    if (!std::filesystem::is_directory(d, ec))
      throw std::runtime_error("cannot write " + out + ": directory " + d + " does not exist");
    if (::access(d.c_str(), W_OK) != 0) throw std::runtime_error("cannot write " + out + ": " + std::strerror(errno));
  }
}

// What a frame draws, in the technique's own terms.
std::string technique_summary(const Scene& s, const FrameInfo& fi) {
  switch (s.technique) {
    case Technique::LineBundles:
      return fmt::format("{} line bundles of {} {} lines (width {:g})", fi.splats, s.line_bundles.lines,
                         s.line_bundles.smooth ? "smooth" : "aliased", s.line_bundles.line_width);
    case Technique::TexturedSplats: {
      const char* kind = s.textured.technique == TexturedTechnique::Vectors    ? "Vectors"
                         : s.textured.technique == TexturedTechnique::VecCloud ? "VecCloud"
                                                                               : "VandS";
      return fmt::format("{} textured splats ({}, icon table {}x{} of {}x{} texels)", fi.splats, kind,
                         s.icons.foreshortening, s.icons.phases, s.icons.resolution, s.icons.resolution);
    }
    case Technique::HairSplats:
      return fmt::format("hairs at {} splat points, up to {} of {} {} segments each{}", fi.splats, s.hairs.count,
                         s.hairs.segments, s.hairs.smooth ? "smooth" : "aliased",
                         s.hairs.contour ? fmt::format(" (hairy surface at {:g})", *s.hairs.contour)
                         : s.hairs.time_evolving ? std::string(" (time-evolving)")
                                                 : std::string());
    case Technique::NoiseSplats:
      return fmt::format("{} noise splats ({} of '{}', table {}x{}{})", fi.splats, to_string(s.noise.generator),
                         s.noise.field, s.noise.rows, s.noise.columns, s.noise.icons ? ", with vector icons" : "");
    case Technique::Scalar:
      break;
  }
  return fmt::format("{} scalar splats ({}, {} kernel, {})", fi.splats, to_string(s.kind), to_string(s.kernel),
                     to_string(s.model));
}

Scene load_scene(const std::string& file, const std::string& example) {
  if (!example.empty()) return example_scene(example);
  return read_scene_file(file);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"refsplat: a deterministic software renderer for splat-based volume visualisation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "refsplat " REFSPLAT_VERSION " (DrawList file version " + std::to_string(kDrawListFileVersion) + ")");

  // render
  auto* render = app.add_subcommand("render", "render a scene file (or a built-in example) to an image");
  std::string render_scene, render_example, render_out;
  int render_frame = 0;
  RasterFlags render_flags;
  render->add_option("scene", render_scene, "the scene file (JSON, docs/scene-file.md)")->check(CLI::ExistingFile);
  render->add_option("--example", render_example, "a built-in scene instead of a file: tornado")
      ->check(CLI::IsMember(example_names()));
  render->add_option("-o,--output", render_out, "output image (.png, .exr, .tif)")->required();
  render->add_option("--frame", render_frame, "frame index (for orbiting cameras)")->check(CLI::NonNegativeNumber);
  render_flags.add_to(render);

  // record
  auto* record = app.add_subcommand("record", "write the DrawList a scene draws (.rsdl, docs/drawlist-format.md)");
  std::string record_scene, record_example, record_out;
  int record_frame = 0;
  record->add_option("scene", record_scene, "the scene file")->check(CLI::ExistingFile);
  record->add_option("--example", record_example, "a built-in scene instead of a file: tornado")
      ->check(CLI::IsMember(example_names()));
  record->add_option("-o,--output", record_out, "output DrawList file (.rsdl)")->required();
  record->add_option("--frame", record_frame, "frame index")->check(CLI::NonNegativeNumber);

  // info
  auto* info = app.add_subcommand("info", "say what a scene will draw: counts, bounds, memory");
  std::string info_scene, info_example;
  info->add_option("scene", info_scene, "a scene file, or a volume file (.nc, .vtk, .nrrd, .nhdr, .json)")
      ->check(CLI::ExistingFile);
  info->add_option("--example", info_example, "a built-in scene instead of a file: tornado")
      ->check(CLI::IsMember(example_names()));

  // animate
  auto* animate = app.add_subcommand("animate", "render a frame sequence (an orbit, or the icons' time dynamics)");
  std::string anim_scene, anim_example, anim_out, anim_gif;
  int anim_frames = 16, anim_jobs = 1;
  double anim_fps = 10;
  RasterFlags anim_flags;
  animate->add_option("scene", anim_scene, "the scene file")->check(CLI::ExistingFile);
  animate->add_option("--example", anim_example, "a built-in scene instead of a file")->check(CLI::IsMember(example_names()));
  animate->add_option("--frames", anim_frames, "number of frames")->check(CLI::Range(1, 100000));
  bool anim_time_series = false;
  anim_out = "image_%04d.png";
  animate->add_option("-o,--output", anim_out, "frame file pattern (default image_%04d.png)");
  animate->add_flag("--time-series", anim_time_series,
                    "one frame per time step of the scene's data file, with the colour range fixed across steps");
  animate->add_option("--gif", anim_gif, "also write the frames as one looping animated GIF");
  animate->add_option("--fps", anim_fps, "GIF frame rate")->check(CLI::Range(0.1, 100.0));
  animate->add_option("--jobs", anim_jobs, "frames rendered at once (the frames are the same either way)")->check(CLI::Range(1, 256));
  anim_flags.add_to(animate);

  // diff
  auto* diff = app.add_subcommand("diff", "compare two images (exit 0 pass, 1 warn, 2 fail, 3 sizes differ, 4 unreadable)");
  std::string diff_a, diff_b, diff_heat, diff_dl;
  double diff_fail = 1e-6, diff_warn = 1e-6, diff_failpct = 0, diff_warnpct = 0;
  diff->add_option("a", diff_a, "first image")->required();
  diff->add_option("b", diff_b, "second image")->required();
  diff->add_option("--fail", diff_fail, "a pixel fails when a channel differs by more than this (0..1)");
  diff->add_option("--warn", diff_warn, "a pixel warns when a channel differs by more than this");
  diff->add_option("--failpercent", diff_failpct, "fail only when more than this percentage of pixels fail");
  diff->add_option("--warnpercent", diff_warnpct, "warn only when more than this percentage of pixels warn");
  diff->add_option("--heatmap", diff_heat, "write a heat map of the differences (PNG)");
  diff->add_option("--drawlist", diff_dl, "the DrawList both images came from: name the primitives at the worst pixel");

  // gallery
  auto* gallery = app.add_subcommand("gallery", "contact sheets of a technique's parameter sweeps (thesis figures)");
  std::string gallery_technique, gallery_dir;
  int gallery_size = 256, gallery_threads = 0;
  gallery->add_option("technique", gallery_technique, "line-bundles, textured-splats, hair-splats or noise-splats")->required()->check(CLI::IsMember(gallery_names()));
  gallery->add_option("-o,--output", gallery_dir, "output directory")->required();
  gallery->add_option("--panel-size", gallery_size, "panel width and height in pixels")->check(CLI::Range(32, 2048));
  gallery->add_option("--threads", gallery_threads, "worker threads (0: all cores)")->check(CLI::Range(0, 1024));

  // demo and replay: the raster core on its own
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

  remove_temporaries_on_interrupt();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  auto need_one = [](const std::string& file, const std::string& example) {
    if (file.empty() == example.empty()) throw std::runtime_error("give either a scene file or --example NAME");
  };
  try {
    if (*render) {
      need_one(render_scene, render_example);
      check_outputs({render_out});
      Scene scene = load_scene(render_scene, render_example);
      if (render_flags.threads) scene.threads = render_flags.threads;
      scene.framebuffer = render_flags.color_format(scene.framebuffer);
      const auto t0 = std::chrono::steady_clock::now();
      std::optional<Stage> stage(std::in_place, "preparing the scene and building the DrawList");
      const SceneRenderer sr(scene, scene_volume_warned(scene));
      FrameInfo fi;
      const DrawList dl = sr.draw_list(render_frame, &fi);
      stage.reset();
      const double t_build = seconds_since(t0);
      fmt::print("{} points, {} selected, {} splats, {} opaque triangles, DrawList built in {:.3f} s\n", fi.points,
                 fi.selected, fi.splats, fi.opaque_triangles, t_build);
      render_drawlist(dl, render_flags, scene.framebuffer, render_out);
    } else if (*record) {
      need_one(record_scene, record_example);
      check_outputs({record_out});
      const Scene scene = load_scene(record_scene, record_example);
      const SceneRenderer sr(scene, scene_volume_warned(scene));
      FrameInfo fi;
      const DrawList dl = sr.draw_list(record_frame, &fi);
      write_drawlist_file(dl, record_out);
      fmt::print("{}: {} primitives ({} splats), {} states, {} textures\n", record_out, dl.primitive_count(), fi.splats,
                 dl.states().size(), dl.textures().size());
    } else if (*info && info_example.empty() && !info_scene.empty() &&
               std::filesystem::path(info_scene).extension() != ".json" &&
               std::filesystem::path(info_scene).extension() != ".JSON") {
      // A volume file: variables, dimensions, ranges, missing values.
      const TimeSeries ts = read_volume_file(info_scene);
      const Grid& g = *ts.grid;
      fmt::print("{}: {}x{}x{} points ({}), {} time step{}\n", info_scene, g.dim(0), g.dim(1), g.dim(2),
                 g.is_regular() ? "regular" : "rectilinear", ts.steps.size(), ts.steps.size() == 1 ? "" : "s");
      for (int a = 0; a < 3; ++a)
        fmt::print("  {}: {:g} .. {:g}{}{}\n", "xyz"[a], g.coord(a, 0), g.coord(a, g.dim(a) - 1),
                   g.increasing(a) ? "" : " (decreasing)",
                   g.period(a) > 0 ? fmt::format(" (periodic, {:g})", g.period(a)) : std::string());
      if (!ts.times.empty())
        fmt::print("  time: {}{}\n", cf_time_string(ts.times.front(), ts.time_units, ts.calendar),
                   ts.times.size() > 1 ? " .. " + cf_time_string(ts.times.back(), ts.time_units, ts.calendar) : "");
      print_fields(ts.steps[0]);
      for (const std::string& w : ts.warnings) fmt::print("  warning: {}\n", w);
    } else if (*info) {
      need_one(info_scene, info_example);
      const Scene scene = load_scene(info_scene, info_example);
      const SceneRenderer sr(scene, scene_volume_warned(scene));
      FrameInfo fi;
      const DrawList dl = sr.draw_list(0, &fi);
      const Grid& g = sr.volume().grid();
      if (scene.file.empty())
        fmt::print("data: procedural {}, {} points a side{}\n", scene.procedural, scene.size,
                   scene.procedural == "tornado" ? fmt::format(", time {:g}", scene.time) : std::string());
      else
        fmt::print("data: {}, time step {}\n", scene.file, scene.time_step);
      fmt::print("grid: {}x{}x{} ({} points), bounds ({:g}, {:g}, {:g}) .. ({:g}, {:g}, {:g}) as drawn\n", g.dim(0),
                 g.dim(1), g.dim(2), g.point_count(), g.lower().x, g.lower().y, g.lower().z, g.upper().x, g.upper().y,
                 g.upper().z);
      print_fields(sr.volume());
      fmt::print("draws: {}, of {} selected points; {} opaque triangles\n", technique_summary(scene, fi), fi.selected,
                 fi.opaque_triangles);
      const Framebuffer fb(scene.width, scene.height, scene.framebuffer);
      const double scene_mb = double(sr.memory_bytes()) / 1e6, dl_mb = double(dl.memory_bytes()) / 1e6,
                   fb_mb = double(fb.memory_bytes()) / 1e6;
      fmt::print("image: {}x{} {}, {} primitives\n", scene.width, scene.height, to_string(scene.framebuffer),
                 dl.primitive_count());
      // The generators' parts are freed as they are copied into the DrawList,
      // so the peak is about the sum (measured: 823 MB reported, 830 MB of
      // resident memory above the program's own for a 2048^2 line-bundle frame).
      fmt::print("memory: scene {:.1f} MB, DrawList {:.1f} MB ({:.1f} MB as a file), framebuffer {:.1f} MB; "
                 "about {:.1f} MB in all, besides the program's own\n",
                 scene_mb, dl_mb, encode_drawlist(dl).size() / 1e6, fb_mb, scene_mb + dl_mb + fb_mb);
    } else if (*animate) {
      need_one(anim_scene, anim_example);
      Scene scene = load_scene(anim_scene, anim_example);
      if (anim_flags.threads) scene.threads = anim_flags.threads;
      scene.framebuffer = anim_flags.color_format(scene.framebuffer);
      // Check the pattern and every output before any work.
      check_outputs({frame_path(anim_out, 0), anim_gif});
      if (anim_time_series) {
        // One frame per time step, the colour range fixed over all of them.
        if (scene.file.empty()) throw std::runtime_error("--time-series needs a scene with a data file");
        const TimeSeries ts = load_scene_time_series(scene);  // read once, drawn step by step
        for (const std::string& w : ts.warnings) std::fprintf(stderr, "refsplat: warning: %s\n", w.c_str());
        if (!scene.range) {
          float lo = INFINITY, hi = -INFINITY;
          for (const Volume& v : ts.steps) {
            // A derived scalar (wind_magnitude) is made on a copy of the step.
            std::optional<Volume> derived;
            if (!v.has(scene.scalar)) derived.emplace(v);
            const Field& f = derived ? field_or_derived(*derived, scene.scalar) : v.field(scene.scalar);
            if (const auto r = value_range(f)) lo = std::min(lo, r->first), hi = std::max(hi, r->second);
          }
          if (lo > hi) throw std::runtime_error("'" + scene.scalar + "' has no values in any time step");
          scene.range = std::make_pair(lo, hi);
        }
        anim_frames = int(ts.steps.size());
        // Time-evolving hairs draw each step with the next one: one frame fewer.
        if (scene.technique == Technique::HairSplats && scene.hairs.time_evolving) {
          if (--anim_frames < 1) throw std::runtime_error(scene.file + ": time-evolving hairs need two time steps, the file has one");
        }
        std::vector<Framebuffer> steps;  // kept for the GIF only
        for (int f = 0; f < anim_frames; ++f) {
          Scene step = scene;
          step.time_step = f;
          const SceneRenderer sr(step, scene_volume_of_step(step, ts, size_t(f)));
          FrameInfo fi;
          Framebuffer fb = sr.render(0, anim_flags.options(), &fi);
          warn_if_culled(fi.culled, fi.primitives);
          write_image(fb, frame_path(anim_out, f), anim_flags.alpha);
          fmt::print("{}: time {}, hash {}\n", frame_path(anim_out, f),
                     cf_time_string(ts.times[size_t(f)], ts.time_units, ts.calendar), hex64(hash_framebuffer(fb)));
          if (!anim_gif.empty()) steps.push_back(std::move(fb));
        }
        if (!anim_gif.empty()) {
          write_gif(steps, anim_fps, anim_gif);
          fmt::print("{}: {} frames\n", anim_gif, anim_frames);
        }
        return 0;
      }
      std::optional<Stage> preparing(std::in_place, "preparing the scene");
      const SceneRenderer sr(scene, scene_volume_warned(scene));
      preparing.reset();
      std::vector<Framebuffer> frames;
      frames.reserve(size_t(anim_frames));
      for (int f = 0; f < anim_frames; ++f) frames.emplace_back(scene.width, scene.height, scene.framebuffer);
      std::vector<std::pair<uint64_t, uint64_t>> culled(static_cast<size_t>(anim_frames));  // (culled, primitives) per frame
      std::optional<Progress> bar(std::in_place, "frames");
      std::atomic<int> done{0};
      const auto t0 = std::chrono::steady_clock::now();
      tbb::task_arena arena(anim_jobs);
      arena.execute([&] {
        tbb::parallel_for(0, anim_frames, [&](int f) {
          FrameInfo fi;
          frames[size_t(f)] = sr.render(f, anim_flags.options(), &fi);
          culled[size_t(f)] = {fi.culled, fi.primitives};
          write_image(frames[size_t(f)], frame_path(anim_out, f), anim_flags.alpha);
          (*bar)(uint64_t(++done), uint64_t(anim_frames));
        });
      });
      bar.reset();  // clears its line before the list
      for (const auto& [c, p] : culled)
        if (double(c) > 0.05 * double(p)) {
          warn_if_culled(c, p);  // once, for the first such frame
          break;
        }
      for (int f = 0; f < anim_frames; ++f)
        fmt::print("{}: hash {}\n", frame_path(anim_out, f), hex64(hash_framebuffer(frames[size_t(f)])));
      if (!anim_gif.empty()) {
        write_gif(frames, anim_fps, anim_gif);
        fmt::print("{}: {} frames\n", anim_gif, anim_frames);
      }
      fmt::print("{} frames in {:.2f} s\n", anim_frames, seconds_since(t0));
    } else if (*diff) {
      ImageF a, b;
      try {
        a = read_image(diff_a);
        b = read_image(diff_b);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "refsplat: error: %s\n", e.what());
        return 4;
      }
      const CompareResult fr = compare_images(a, b, diff_fail);
      if (fr.size_mismatch) {
        fmt::print("FAIL: sizes differ ({}x{} vs {}x{})\n", a.width, a.height, b.width, b.height);
        return 3;
      }
      const CompareResult wr = compare_images(a, b, diff_warn);
      fmt::print("mean error {:.6g}, RMS {:.6g}, PSNR {:.2f} dB, max error {:.6g} at pixel ({}, {}) channel {}\n",
                 fr.mean_error, fr.rms_error, fr.psnr, fr.max_error, fr.max_x, fr.max_y, "RGBA"[fr.max_channel]);
      const double fail_pct = 100.0 * double(fr.pixels_over) / double(fr.pixels);
      const double warn_pct = 100.0 * double(wr.pixels_over) / double(wr.pixels);
      fmt::print("{} pixels ({:.4f}%) over the fail threshold {:g}, {} ({:.4f}%) over the warn threshold {:g}\n",
                 fr.pixels_over, fail_pct, diff_fail, wr.pixels_over, warn_pct, diff_warn);
      if (!diff_heat.empty()) write_heat_map(a, b, std::max(fr.max_error, 1e-6), diff_heat);
      if (!diff_dl.empty() && fr.max_error > 0) {
        const DrawList dl = read_drawlist_file(diff_dl);
        const int gy = dl.height() - 1 - fr.max_y;  // the DrawList's rows are bottom-up
        const auto prims = primitives_covering(dl, fr.max_x, gy, 10);
        fmt::print("primitives at the worst pixel ({}, {} in window coordinates): {}\n", fr.max_x, gy,
                   prims.empty() ? std::string("none") : fmt::format("{}", fmt::join(prims, "; ")));
      }
      if (fr.pixels_over > 0 && fail_pct > diff_failpct) {
        fmt::print("FAIL\n");
        return 2;
      }
      if (wr.pixels_over > 0 && warn_pct > diff_warnpct) {
        fmt::print("WARNING\n");
        return 1;
      }
      fmt::print("PASS\n");
    } else if (*gallery) {
      for (const std::string& f : write_gallery(gallery_technique, gallery_dir, gallery_size, gallery_threads))
        fmt::print("{}\n", f);
    } else if (*demo) {
      check_outputs({demo_out, demo_record});
      const DrawList dl = make_demo_drawlist(demo_size, demo_size);
      if (!demo_record.empty()) write_drawlist_file(dl, demo_record);
      render_drawlist(dl, demo_flags, demo_flags.color_format(ColorFormat::Float32), demo_out);
    } else if (*replay) {
      check_outputs({replay_out});
      render_drawlist(read_drawlist_file(replay_in), replay_flags, replay_flags.color_format(ColorFormat::Float32),
                      replay_out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "refsplat: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
