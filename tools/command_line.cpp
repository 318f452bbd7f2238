#include "command_line.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "gallery.h"
#include "cluster/shard.h"
#include "io/animation.h"
#include "io/drawlist_file.h"
#include "progress.h"
#include "scene/examples.h"
#include "util/memory_limit.h"
#include "util/version.h"

namespace refsplat::cli {

RasterOptions RasterFlags::options() const {
  RasterOptions o;
  o.threads = threads;
  o.tile_size = tile;
  o.batch_primitives = batch;
  if (!path.empty()) o.path = raster_path_from_string(path);
  if (reference) o.path = RasterPath::Reference;
  return o;
}

ColorFormat RasterFlags::color_format(ColorFormat def) const {
  if (format.empty()) return def;
  return format == "unorm8" ? ColorFormat::Unorm8 : ColorFormat::Float32;
}

namespace {

void add_raster_flags(CLI::App* cmd, RasterFlags& f, bool with_format = true) {
  cmd->add_flag("-q,--quiet", f.quiet, "no progress display (it shows on a terminal for work over a second)")
      ->each([](const std::string&) { set_quiet(true); });
  cmd->add_option("--threads", f.threads, "worker threads (0: all cores, or the scene's setting)")->check(CLI::Range(0, 1024));
  cmd->add_option("--tile", f.tile, "tile size in pixels")->check(CLI::Range(4, 1024))->capture_default_str();
  cmd->add_option("--batch", f.batch, "primitives per binning batch")->check(CLI::Range(1, 1 << 28))->capture_default_str();
  cmd->add_flag("--reference", f.reference, "force the generic reference raster path (the same as --path reference)");
  cmd->add_option("--path", f.path, "raster kernel tier: reference, scalar, simd or wide (default: wide, or REFSPLAT_RASTER_PATH)")
      ->check(CLI::IsMember({"reference", "scalar", "simd", "wide"}));
  cmd->add_flag("--alpha", f.alpha, "keep the framebuffer's alpha channel in the image (default: RGB)");
  if (with_format)
    cmd->add_option("--framebuffer", f.format, "colour buffer: float (32-bit) or unorm8 (8-bit, as a GPU read-back)")
        ->check(CLI::IsMember({"float", "unorm8"}));
}

// The scene's drawlist_chunk_mb, overridden.
void add_chunk_flag(CLI::App* cmd, int& mb) {
  const std::string fallback = std::to_string(Scene{}.drawlist_chunk_bytes >> 20);  // the scene file's default
  cmd->add_option("--drawlist-chunk-mb", mb,
                  "draw the splats in DrawLists of about this many MiB, one after another, so that memory does not "
                  "grow with the splat count (0: all at once; default: the scene's drawlist_chunk_mb, " +
                      fallback + "); the same image either way")
      ->check(CLI::Range(0, 1 << 20));
}

void add_scene_source(CLI::App* cmd, SceneSource& s, const char* what) {
  cmd->add_option("scene", s.file, what)->check(CLI::ExistingFile);
  cmd->add_option("--example", s.example, "a built-in scene instead of a file: tornado")
      ->check(CLI::IsMember(example_names()));
}

void need_one(const SceneSource& s) {
  if (s.file.empty() == s.example.empty()) throw std::runtime_error("give either a scene file or --example NAME");
}

}  // namespace

CommandLineParser::CommandLineParser(CommandLine& cl)
    : cl_(cl), app_(std::make_unique<CLI::App>("refsplat: a deterministic software renderer for splat-based volume visualisation")) {
  CLI::App& app = *app_;
  app.require_subcommand(1);
  app.set_version_flag("--version", "refsplat " REFSPLAT_VERSION " (DrawList file version " +
                                        std::to_string(kDrawListFileVersion) + ")");
  app.add_option("--memory-limit", cl.memory_limit,
                 "refuse any one volume, framebuffer, image or DrawList larger than this (e.g. 8G; default: the "
                 "machine's memory, or REFSPLAT_MEMORY_LIMIT)")
      ->check([](const std::string& v) {
        return parse_memory_size(v) ? std::string() : "'" + v + "' is not a size (say e.g. 512M or 8G)";
      });

  auto* render = app.add_subcommand("render", "render a scene file (or a built-in example) to an image");
  add_scene_source(render, cl.render.scene, "the scene file (JSON, docs/scene-file.md)");
  render->add_option("-o,--output", cl.render.out, "output image (.png, .exr, .tif)")->required();
  render->add_option("--frame", cl.render.frame, "frame index (for orbiting cameras)")->check(CLI::NonNegativeNumber);
  auto* bricks = render->add_option("--bricks", cl.render.bricks,
                     "draw the volume as K bricks (octree subtrees; K a power of eight) folded in visibility order, "
                     "spread over mpirun's ranks; the same bytes for any rank count (docs/clusters.md)")
      ->check(CLI::Range(1, 1 << 24));
  render->add_flag("--whole-volume", cl.render.whole_volume,
                   "with --bricks: every rank reads and prepares the whole volume, instead of only its bricks' "
                   "windows (the same bytes)")
      ->needs(bricks);
  add_chunk_flag(render, cl.render.drawlist_chunk_mb);
  add_raster_flags(render, cl.render.flags);

  auto* record = app.add_subcommand("record", "write the DrawList a scene draws (.rsdl, docs/drawlist-format.md)");
  add_scene_source(record, cl.record.scene, "the scene file");
  record->add_option("-o,--output", cl.record.out, "output DrawList file (.rsdl)")->required();
  record->add_option("--frame", cl.record.frame, "frame index")->check(CLI::NonNegativeNumber);

  auto* info = app.add_subcommand("info", "say what a scene will draw: counts, bounds, memory");
  add_scene_source(info, cl.info.scene, "a scene file, or a volume file (.nc, .vtk, .nrrd, .nhdr, .json)");

  auto* animate = app.add_subcommand("animate", "render a frame sequence (an orbit, or the icons' time dynamics)");
  auto& an = cl.animate;
  add_scene_source(animate, an.scene, "the scene file");
  animate->add_option("--frames", an.frames, "number of frames")->check(CLI::Range(1, 100000));
  animate->add_option("-o,--output", an.out, "frame file pattern (default image_%04d.png)");
  animate->add_flag("--time-series", an.time_series,
                    "one frame per time step of the scene's data file, with the colour range fixed across steps");
  animate->add_option("--gif", an.gif, "also write the frames as one looping animated GIF");
  animate->add_option("--fps", an.fps, "GIF frame rate")->check(CLI::Range(0.1, 100.0));
  animate->add_option("--jobs", an.jobs, "frames rendered at once (the frames are the same either way)")->check(CLI::Range(1, 256));
  animate->add_option("--shard", an.shard,
                      "render only shard K of N (counted from 0): frames f with f mod N = K, for a scheduler's job "
                      "array (under mpirun each rank is a shard by itself)");
  animate->add_flag("--resume", an.resume,
                    "keep the frames an earlier run of the same job finished (checked by hash against its manifest) "
                    "and render the rest");
  add_chunk_flag(animate, an.drawlist_chunk_mb);
  add_raster_flags(animate, an.flags);

  auto* diff = app.add_subcommand("diff", "compare two images (exit 0 pass, 1 warn, 2 fail, 3 sizes differ, 4 unreadable)");
  auto& d = cl.diff;
  diff->add_option("a", d.a, "first image")->required();
  diff->add_option("b", d.b, "second image")->required();
  diff->add_option("--fail", d.fail, "a pixel fails when a channel differs by more than this (0..1)");
  diff->add_option("--warn", d.warn, "a pixel warns when a channel differs by more than this");
  diff->add_option("--failpercent", d.fail_percent, "fail only when more than this percentage of pixels fail");
  diff->add_option("--warnpercent", d.warn_percent, "warn only when more than this percentage of pixels warn");
  diff->add_option("--heatmap", d.heatmap, "write a heat map of the differences (PNG)");
  diff->add_option("--drawlist", d.drawlist, "the DrawList both images came from: name the primitives at the worst pixel");

  auto* gallery = app.add_subcommand("gallery", "contact sheets of a technique's parameter sweeps (thesis figures)");
  auto& g = cl.gallery;
  gallery->add_option("technique", g.technique, "line-bundles, textured-splats, hair-splats or noise-splats")
      ->required()
      ->check(CLI::IsMember(gallery_names()));
  gallery->add_option("-o,--output", g.dir, "output directory")->required();
  gallery->add_option("--panel-size", g.panel_size, "panel width and height in pixels")->check(CLI::Range(32, 2048));
  gallery->add_option("--threads", g.threads, "worker threads (0: all cores)")->check(CLI::Range(0, 1024));
  gallery->add_option("--shard", g.shard,
                      "write only shard K of N (counted from 0): sheets s with s mod N = K, in the gallery's order "
                      "(under mpirun each rank is a shard by itself)");

  auto* demo = app.add_subcommand("demo", "render the built-in raster demo DrawList (no data needed)");
  demo->add_option("-o,--output", cl.demo.out, "output image (.png, .exr, .tif)")->required();
  demo->add_option("--size", cl.demo.size, "image width and height")->check(CLI::Range(16, 16384));
  demo->add_option("--record", cl.demo.record, "also write the DrawList to this .rsdl file");
  add_raster_flags(demo, cl.demo.flags);

  auto* replay = app.add_subcommand("replay", "render a recorded DrawList (.rsdl) file");
  replay->add_option("drawlist", cl.replay.in, "the .rsdl file")->required()->check(CLI::ExistingFile);
  replay->add_option("-o,--output", cl.replay.out, "output image (.png, .exr, .tif)")->required();
  add_raster_flags(replay, cl.replay.flags);

  auto* suite = app.add_subcommand("suite", "the conformance kit: export a suite, replay it through OpenGL, check "
                                            "any renderer's images (docs/conformance.md)");
  suite->require_subcommand(1);
  auto& su = cl.suite;
  auto* sx = suite->add_subcommand("export", "write the suite's DrawLists, scenes, reference images and manifest");
  sx->add_option("dir", su.dir, "the suite folder (made if absent)")->required();
  sx->add_option("--set", su.set, "core (the GL rules), techniques (typical frames) or all")
      ->check(CLI::IsMember({"core", "techniques", "all"}))
      ->capture_default_str();
  sx->add_option("--threads", su.threads, "worker threads (0: all cores; the files are the same either way)")
      ->check(CLI::Range(0, 1024));
  auto* sr = suite->add_subcommand("run", "replay every case through OpenGL (refsplat-gl) and check the read-backs "
                                          "(exit 0 pass, 1 warn, 2 fail, 4 a damaged suite)");
  sr->add_option("dir", su.dir, "the suite folder")->required();
  sr->add_flag("--gl", su.gl, "replay through OpenGL in a headless context")->required();
  sr->add_option("--context", su.context, "egl, osmesa, or auto (EGL, else OSMesa)")
      ->check(CLI::IsMember({"auto", "egl", "osmesa"}))
      ->capture_default_str();
  sr->add_option("-o,--output", su.out, "folder for the read-backs, report.html and junit.xml (default DIR/gl-CONTEXT)");
  auto* sc = suite->add_subcommand("check", "check another renderer's images, named <case id>.png (or .exr, .tif), "
                                            "against the suite (exit 0 pass, 1 warn, 2 fail, 4 a damaged suite)");
  sc->add_option("dir", su.dir, "the suite folder")->required();
  sc->add_option("--images", su.images, "the folder of the images to check")->required();
  sc->add_option("-o,--output", su.out, "folder for report.html and junit.xml (default: the images' folder)");
  for (CLI::App* sub : {sx, sr, sc}) sub->callback([&su, sub] { su.action = sub->get_name(); });
}

CommandLineParser::~CommandLineParser() = default;

std::optional<int> CommandLineParser::parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App& app = *app_;
  CommandLine& cl = cl_;
  cl = CommandLine{};  // the options hold references into cl: reset in place
  app.clear();
  // A first word that is no command and no option: name the commands
  // (CLI11 would only say that one is required).
  if (argc > 1 && argv[1][0] != '-' && argv[1][0] != '\0') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      err << "unknown command '" << argv[1] << "' (the commands: " << names << "; refsplat --help says more)\n";
      return kUsageError;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end with 0; every usage error with one code,
    // sysexits' EX_USAGE, apart from every other outcome (diff's 1-4 too).
    return app.exit(e, out, err) == 0 ? 0 : kUsageError;
  }
  for (const CLI::App* sub : app.get_subcommands()) cl.command = sub->get_name();
  if (!cl.memory_limit.empty()) ::setenv("REFSPLAT_MEMORY_LIMIT", cl.memory_limit.c_str(), 1);
  return std::nullopt;
}

std::optional<int> parse_command_line(int argc, const char* const* argv, CommandLine& cl, std::ostream& out,
                                      std::ostream& err) {
  CommandLineParser parser(cl);
  return parser.parse(argc, argv, out, err);
}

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

bool info_reads_volume_file(const CommandLine& cl) {
  const std::string ext = std::filesystem::path(cl.info.scene.file).extension().string();
  return cl.info.scene.example.empty() && !cl.info.scene.file.empty() && ext != ".json" && ext != ".JSON";
}

void check_command_line(const CommandLine& cl) {
  const std::string& c = cl.command;
  if (c == "render") {
    need_one(cl.render.scene);
    check_outputs({cl.render.out});
  } else if (c == "record") {
    need_one(cl.record.scene);
    check_outputs({cl.record.out});
  } else if (c == "info") {
    if (!info_reads_volume_file(cl)) need_one(cl.info.scene);
  } else if (c == "animate") {
    need_one(cl.animate.scene);
    // The pattern and every output, before any work.
    check_outputs({frame_path(cl.animate.out, 0), cl.animate.gif});
    if (!cl.animate.shard.empty()) parse_shard(cl.animate.shard);
  } else if (c == "gallery") {
    if (!cl.gallery.shard.empty()) parse_shard(cl.gallery.shard);
  } else if (c == "diff") {
    check_outputs({cl.diff.heatmap});
  } else if (c == "demo") {
    check_outputs({cl.demo.out, cl.demo.record});
  } else if (c == "replay") {
    check_outputs({cl.replay.out});
  } else if (c == "suite" && cl.suite.action == "check") {
    check_outputs({(std::filesystem::path(cl.suite.out.empty() ? cl.suite.images : cl.suite.out) / "report.html").string()});
  }
}

}  // namespace refsplat::cli
