#include "bricks_command.h"

#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <optional>

#include "cluster/bricked_frame.h"
#include "cluster/comm.h"
#include "io/image_hash.h"
#include "io/image_io.h"
#include "io/scene_volume.h"
#include "job_failure.h"
#include "scene_commands.h"

namespace refsplat::cli {

bool render_is_bricked(const CommandLine& cl) { return cl.render.bricks > 0 || launcher_ranks() > 1; }

int run_bricked_render(const CommandLine& cl) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::unique_ptr<Comm> comm = job_comm();
  const bool lead = comm->rank() == 0;
  auto fail = [&](const std::string& why) { return report_job_failure(why, lead); };
  if (cl.render.bricks == 0)
    return fail(fmt::format("{} ranks would each draw the whole frame: give --bricks K to split it among them",
                            comm->size()));
  // Every rank reads the scene; the ranks agree on the outcome before
  // reading data, so one rank's bad scene stops them all.
  std::optional<Scene> scene;
  std::string error;
  try {
    scene = load_scene(cl.render.scene);
    if (cl.render.flags.threads) scene->threads = cl.render.flags.threads;
    scene->framebuffer = cl.render.flags.color_format(scene->framebuffer);
  } catch (const std::exception& e) {
    error = e.what();
  }
  error = comm->first_error(error);
  if (!error.empty()) return fail(error);
  RasterOptions opt = cl.render.flags.options();
  if (opt.threads == 0) opt.threads = scene->threads;
  // Each rank reads only its bricks' windows, unless the scene needs the
  // whole volume on every rank (an isosurface's mesh) or the user asks.
  const bool windows = !cl.render.whole_volume && !scene_isosurface(*scene);
  if (lead && !windows && !cl.render.whole_volume)
    std::fprintf(stderr, "refsplat: note: the isosurface needs the whole volume: every rank reads it whole\n");
  BrickedReport report;
  std::optional<Framebuffer> fb;
  if (windows) {
    try {
      fb = render_bricked_windows(*scene, cl.render.frame, cl.render.bricks, *comm, opt, &report);
    } catch (const std::exception& e) {
      return fail(e.what());  // the same message on every rank
    }
  } else {
    std::optional<SceneRenderer> sr;
    try {
      sr.emplace(*scene, lead ? scene_volume_warned(*scene) : load_scene_volume(*scene));
    } catch (const std::exception& e) {
      error = e.what();
    }
    error = comm->first_error(error);
    if (!error.empty()) return fail(error);
    try {
      fb = render_bricked(*sr, cl.render.frame, cl.render.bricks, *comm, opt, &report);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }
  if (!lead) return 0;
  for (const std::string& w : report.warnings) std::fprintf(stderr, "refsplat: warning: %s\n", w.c_str());
  write_image(*fb, cl.render.out, cl.render.flags.alpha);  // its failure: main's catch, exit 1
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  fmt::print("{}: {}x{}, {} bricks ({} with points) on {} rank{}, {:.3f} s, hash {}\n", cl.render.out, fb->width(),
             fb->height(), cl.render.bricks, report.bricks, comm->size(), comm->size() == 1 ? "" : "s", secs,
             hex64(hash_framebuffer(*fb)));
  for (size_t r = 0; r < report.ranks.size(); ++r) {
    const RankReport& x = report.ranks[r];
    const std::string held =
        windows ? fmt::format("{} nodes read in {:.3f} s, ", x.held_points, x.read_seconds) : std::string();
    fmt::print("  rank {}: {} bricks, {} points; {}render {:.3f} s, wait {:.3f} s, exchange {:.3f} s, fold {:.3f} s; "
               "sent {:.2f} MB, received {:.2f} MB\n",
               r, x.bricks, x.splat_points, held, x.render_seconds, x.wait_seconds, x.exchange_seconds, x.fold_seconds,
               x.bytes_sent / 1e6, x.bytes_received / 1e6);
  }
  return 0;
}

}  // namespace refsplat::cli
