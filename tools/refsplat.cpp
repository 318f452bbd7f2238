// The refsplat command line.
#include <fmt/core.h>
#include <fmt/format.h>
#include <unistd.h>


#include <chrono>
#include <filesystem>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "scene/names.h"
#include "demo/demo_drawlist.h"
#include "gallery.h"
#include "command_line.h"
#include "progress.h"
#include "suite_command.h"
#include "animate_command.h"
#include "bricks_command.h"
#include "scene_commands.h"
#include "conformance/primitives_covering.h"
#include "io/cf_time.h"
#include "io/atomic_file.h"
#include "io/drawlist_file.h"
#include "io/image_compare.h"
#include "io/image_hash.h"
#include "io/image_io.h"
#include "io/volume_file.h"
#include "raster/renderer.h"
#include "util/version.h"
#include "volume/derived.h"
#include "splat/frame.h"

using namespace refsplat;
using refsplat::cli::Progress;
using refsplat::cli::Stage;
using namespace refsplat::cli;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
  fmt::print("{}: {}x{}, {} primitives ({} culled{}), {} fragments, {:.3f} s, hash {}\n", out, dl.width(), dl.height(),
             st.primitives, st.culled, dropped_note(st.dropped), st.fragments, secs, hex64(hash_framebuffer(fb)));
  warn_if_culled(st.culled, st.primitives);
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

}  // namespace

int main(int argc, char** argv) {
  remove_temporaries_on_interrupt();
  CommandLine cl;
  if (const auto code = parse_command_line(argc, argv, cl, std::cout, std::cerr)) return *code;
  const std::string& command = cl.command;
  auto& d = cl.diff;
  try {
    check_command_line(cl);
    if (command == "render" && render_is_bricked(cl)) {
      return run_bricked_render(cl);
    } else if (command == "render") {
      Scene scene = load_scene(cl.render.scene);
      if (cl.render.flags.threads) scene.threads = cl.render.flags.threads;
      if (cl.render.drawlist_chunk_mb >= 0) scene.drawlist_chunk_bytes = size_t(cl.render.drawlist_chunk_mb) << 20;
      scene.framebuffer = cl.render.flags.color_format(scene.framebuffer);
      std::optional<Stage> stage(std::in_place, "preparing the scene");
      const SceneRenderer sr(scene, scene_volume_warned(scene));
      stage.reset();
      RasterOptions opt = cl.render.flags.options();
      std::optional<Progress> bar(std::in_place, "drawing");
      opt.progress = [&](uint64_t d, uint64_t t) { (*bar)(d, t); };
      FrameInfo fi;
      const Framebuffer fb = sr.render(cl.render.frame, opt, &fi);
      bar.reset();  // clears its line before the summary
      fmt::print("{} points, {} selected, {} splats, {} opaque triangles, DrawList built in {:.3f} s{}\n", fi.points,
                 fi.selected, fi.splats, fi.opaque_triangles, fi.build_seconds,
                 fi.chunks > 1 ? fmt::format(" ({} chunks of up to {:.1f} MB)", fi.chunks, fi.largest_chunk_bytes / 1e6)
                               : std::string());
      write_image(fb, cl.render.out, cl.render.flags.alpha);
      fmt::print("{}: {}x{}, {} primitives ({} culled{}), {} fragments, {:.3f} s, hash {}\n", cl.render.out,
                 fb.width(), fb.height(), fi.primitives, fi.culled, dropped_note(fi.dropped), fi.fragments,
                 fi.raster_seconds, hex64(hash_framebuffer(fb)));
      warn_if_culled(fi.culled, fi.primitives);
    } else if (command == "record") {
      const Scene scene = load_scene(cl.record.scene);
      const SceneRenderer sr(scene, scene_volume_warned(scene));
      FrameInfo fi;
      const DrawList dl = sr.draw_list(cl.record.frame, &fi);
      write_drawlist_file(dl, cl.record.out);
      fmt::print("{}: {} primitives ({} splats), {} states, {} textures\n", cl.record.out, dl.primitive_count(), fi.splats,
                 dl.states().size(), dl.textures().size());
    } else if (command == "info" && info_reads_volume_file(cl)) {
      const std::string& info_scene = cl.info.scene.file;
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
    } else if (command == "info") {
      const Scene scene = load_scene(cl.info.scene);
      const SceneRenderer sr(scene, scene_volume_warned(scene));
      // Counted chunk by chunk, as render draws it: the whole DrawList of a
      // large frame would not fit where its chunks do.
      FrameInfo fi;
      sr.draw_chunks(0, [](const DrawList&, const SceneRenderer::ChunkPosition&) {}, &fi);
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
      fmt::print("image: {}x{} {}, {} primitives\n", scene.width, scene.height, to_string(scene.framebuffer),
                 fi.primitives);
      const double scene_mb = double(sr.memory_bytes()) / 1e6, fb_mb = double(fb.memory_bytes()) / 1e6,
                   chunk_mb = double(fi.largest_chunk_bytes) / 1e6;
      // A chunk and the generators' parts it is copied from are held at once
      // (measured: 1.09 GB peak resident for a 256^3 frame of 422 MB of scene
      // and 268 MB chunks).
      if (fi.chunks <= 1) {
        const DrawList dl = sr.draw_list(0);
        const double dl_mb = double(dl.memory_bytes()) / 1e6;
        fmt::print("memory: scene {:.1f} MB, DrawList {:.1f} MB ({:.1f} MB as a file), framebuffer {:.1f} MB; "
                   "about {:.1f} MB in all, besides the program's own\n",
                   scene_mb, dl_mb, encode_drawlist(dl).size() / 1e6, fb_mb, scene_mb + 2 * dl_mb + fb_mb);
      } else {
        fmt::print("memory: scene {:.1f} MB, DrawList {:.1f} MB drawn in {} chunks of up to {:.1f} MB "
                   "(drawlist_chunk_mb; record writes it whole), framebuffer {:.1f} MB; about {:.1f} MB in all, "
                   "besides the program's own\n",
                   scene_mb, double(fi.drawlist_bytes) / 1e6, fi.chunks, chunk_mb, fb_mb,
                   scene_mb + 2 * chunk_mb + fb_mb);
      }
    } else if (command == "animate") {
      return run_animate_command(cl);  // reports its own errors, once for all ranks
    } else if (command == "diff") {
      ImageF a, b;
      try {
        a = read_image(d.a);
        b = read_image(d.b);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "refsplat: error: %s\n", e.what());
        return 4;
      }
      const CompareResult fr = compare_images(a, b, d.fail);
      if (fr.size_mismatch) {
        fmt::print("FAIL: sizes differ ({}x{} vs {}x{})\n", a.width, a.height, b.width, b.height);
        return 3;
      }
      const CompareResult wr = compare_images(a, b, d.warn);
      fmt::print("mean error {:.6g}, RMS {:.6g}, PSNR {:.2f} dB, max error {:.6g} at pixel ({}, {}) channel {}\n",
                 fr.mean_error, fr.rms_error, fr.psnr, fr.max_error, fr.max_x, fr.max_y, "RGBA"[fr.max_channel]);
      const double fail_pct = 100.0 * double(fr.pixels_over) / double(fr.pixels);
      const double warn_pct = 100.0 * double(wr.pixels_over) / double(wr.pixels);
      fmt::print("{} pixels ({:.4f}%) over the fail threshold {:g}, {} ({:.4f}%) over the warn threshold {:g}\n",
                 fr.pixels_over, fail_pct, d.fail, wr.pixels_over, warn_pct, d.warn);
      if (!d.heatmap.empty()) write_heat_map(a, b, std::max(fr.max_error, 1e-6), d.heatmap);
      if (!d.drawlist.empty() && fr.max_error > 0) {
        const DrawList dl = read_drawlist_file(d.drawlist);
        const int gy = dl.height() - 1 - fr.max_y;  // the DrawList's rows are bottom-up
        const auto prims = conformance::primitives_covering(dl, fr.max_x, gy, 10);
        fmt::print("primitives at the worst pixel ({}, {} in window coordinates): {}\n", fr.max_x, gy,
                   prims.empty() ? std::string("none") : fmt::format("{}", fmt::join(prims, "; ")));
      }
      if (fr.pixels_over > 0 && fail_pct > d.fail_percent) {
        fmt::print("FAIL\n");
        return 2;
      }
      if (wr.pixels_over > 0 && warn_pct > d.warn_percent) {
        fmt::print("WARNING\n");
        return 1;
      }
      fmt::print("PASS\n");
    } else if (command == "gallery") {
      return run_gallery_command(cl);  // reports its own errors, once for all ranks
    } else if (command == "demo") {
      const DrawList dl = make_demo_drawlist(cl.demo.size, cl.demo.size);
      if (!cl.demo.record.empty()) write_drawlist_file(dl, cl.demo.record);
      render_drawlist(dl, cl.demo.flags, cl.demo.flags.color_format(ColorFormat::Float32), cl.demo.out);
    } else if (command == "suite") {
      return run_suite_command(cl);  // its errors: the catch below
    } else if (command == "replay") {
      render_drawlist(read_drawlist_file(cl.replay.in), cl.replay.flags,
                      cl.replay.flags.color_format(ColorFormat::Float32), cl.replay.out);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "refsplat: error: %s\n", e.what());
    // diff's and suite check's 1 means "warn": their errors are 4.
    return command == "diff" || (command == "suite" && cl.suite.action != "export") ? 4 : 1;
  }
  return 0;
}
