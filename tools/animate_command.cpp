#include "animate_command.h"

#include <fmt/core.h>
#include <sys/stat.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cluster/comm.h"
#include "cluster/frame_manifest.h"
#include "cluster/shard.h"
#include "gallery.h"
#include "io/animation.h"
#include "io/atomic_file.h"
#include "io/cf_time.h"
#include "io/image_hash.h"
#include "io/image_io.h"
#include "io/scene_volume.h"
#include "progress.h"
#include "scene/names.h"
#include "scene_commands.h"
#include "splat/frame.h"
#include "util/memory_limit.h"
#include "util/version.h"
#include "volume/derived.h"
#include "job_failure.h"

namespace refsplat::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// What decides the frames' bytes. The data file is named by its size and
// time of change rather than hashed: hashing gigabytes at every resume
// would cost more than it saves.
JobParameters job_parameters(const CommandLine& cl, const Scene& scene) {
  const auto& an = cl.animate;
  JobParameters p;
  p.items.emplace_back("refsplat", REFSPLAT_VERSION);
  if (!an.scene.example.empty()) {
    p.items.emplace_back("scene", "example " + an.scene.example);
  } else {
    const std::vector<uint8_t> bytes = read_file_bytes(an.scene.file);
    p.items.emplace_back("scene", an.scene.file);
    p.items.emplace_back("scene_hash", hex64(hash_bytes(bytes.data(), bytes.size())));
  }
  if (!scene.file.empty()) {
    struct stat st {};
    if (::stat(scene.file.c_str(), &st) == 0)
      p.items.emplace_back("data", fmt::format("{}, {} bytes, changed {}.{:09d}", scene.file, st.st_size,
                                               st.st_mtim.tv_sec, st.st_mtim.tv_nsec));
  }
  p.items.emplace_back("framebuffer", to_string(scene.framebuffer));
  p.items.emplace_back("alpha", an.flags.alpha ? "yes" : "no");
  p.items.emplace_back("time_series", an.time_series ? "yes" : "no");
  return p;
}

// The time series's frames: one per step, the colour range fixed over all.
int prepare_time_series(Scene& scene, const TimeSeries& ts) {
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
  int frames = int(ts.steps.size());
  // Time-evolving hairs draw each step with the next one: one frame fewer.
  if (scene.technique == Technique::HairSplats && scene.hairs.time_evolving && --frames < 1)
    throw std::runtime_error(scene.file + ": time-evolving hairs need two time steps, the file has one");
  return frames;
}

struct Done {
  FrameRecord record;
  bool kept = false;  // by --resume
};

// Records as text lines, to gather at rank 0: "frame kept image_hash file_hash".
Bytes encode(const std::map<int, Done>& done) {
  std::string t;
  for (const auto& [f, d] : done)
    t += fmt::format("{} {} {} {}\n", f, d.kept ? 1 : 0, hex64(d.record.image_hash), hex64(d.record.file_hash));
  return Bytes(t.begin(), t.end());
}

void decode(const Bytes& b, std::map<int, Done>& out) {
  std::istringstream in(std::string(b.begin(), b.end()));
  int f = 0, kept = 0;
  std::string ih, fh;
  while (in >> f >> kept >> ih >> fh)
    out[f] = Done{FrameRecord{f, "", std::stoull(ih, nullptr, 16), std::stoull(fh, nullptr, 16)}, kept != 0};
}

// This process's shard: --shard K/N, or its rank under mpirun.
Shard job_shard(const std::string& flag, const Comm& comm) {
  if (!flag.empty()) {
    if (comm.size() > 1)
      throw std::runtime_error("--shard is for one process per shard; under mpirun every rank is a shard already");
    return parse_shard(flag);
  }
  return Shard{comm.rank(), comm.size()};
}

// Rank 0 reports and exits 1; the others exit 0, so that mpirun does not
// kill rank 0 before it has said why (the job's status is rank 0's).

}  // namespace

int run_animate_command(CommandLine& cl) {
  auto& an = cl.animate;
  const std::unique_ptr<Comm> comm = job_comm();
  const bool lead = comm->rank() == 0;
  const auto t0 = std::chrono::steady_clock::now();
  // Reading the scene and its data and building the octree is where most
  // errors happen: the ranks agree on the outcome before any frame, so
  // that one rank's missing file stops them all with one message.
  Shard shard;
  Scene scene;
  std::optional<TimeSeries> ts;
  std::optional<SceneRenderer> sr;
  std::optional<FrameManifest> manifest;
  std::map<int, Done> done;  // this shard's frames, rendered or kept
  std::vector<int> todo;
  std::string error;
  try {
    shard = job_shard(an.shard, *comm);
    if (!an.gif.empty() && !shard.whole())
      throw std::runtime_error("--gif needs every frame in one process; a job in shards writes the frames only "
                               "(make the GIF from them afterwards, or run without shards)");
    if (!an.gif.empty() && an.resume)
      throw std::runtime_error("--gif and --resume together are not supported: the GIF needs every frame drawn in "
                               "this run");
    scene = load_scene(an.scene);
    if (an.flags.threads) scene.threads = an.flags.threads;
    if (an.drawlist_chunk_mb >= 0) scene.drawlist_chunk_bytes = size_t(an.drawlist_chunk_mb) << 20;
    scene.framebuffer = an.flags.color_format(scene.framebuffer);
    std::optional<Stage> preparing(std::in_place, "preparing the scene");
    if (an.time_series) {
      if (scene.file.empty()) throw std::runtime_error("--time-series needs a scene with a data file");
      ts.emplace(load_scene_time_series(scene));  // read once, drawn step by step
      if (lead)
        for (const std::string& w : ts->warnings) std::fprintf(stderr, "refsplat: warning: %s\n", w.c_str());
      an.frames = prepare_time_series(scene, *ts);
    } else {
      sr.emplace(scene, lead ? scene_volume_warned(scene) : load_scene_volume(scene));
    }
    preparing.reset();
    const std::vector<int> mine = shard_frames(an.frames, shard);
    const JobParameters params = job_parameters(cl, scene);
    remove_stale_temporaries(an.out, shard, mine);
    std::vector<FrameRecord> kept;
    if (an.resume) {
      const ResumeScan scan = scan_for_resume(an.out, params, mine);
      for (const auto& [f, r] : scan.verified) {
        kept.push_back(r);
        done[f] = Done{r, true};
      }
      if (scan.changed + scan.other_parameters > 0)
        std::fprintf(stderr, "refsplat: resume%s: %d recorded frame(s) missing or changed, %d recorded with other "
                     "parameters: drawn again\n", shard.whole() ? "" : (" (shard " + shard.tag() + ")").c_str(),
                     scan.changed, scan.other_parameters);
    }
    for (int f : mine)
      if (!done.count(f)) todo.push_back(f);
    manifest.emplace(an.out, shard, params, kept);
  } catch (const std::exception& e) {
    error = e.what();
  }
  error = comm->first_error(error);
  if (!error.empty()) return report_job_failure(error, lead);

  // Each frame is written as it is done and only its hash kept, so memory
  // does not grow with the frame count; the GIF alone needs every frame.
  const bool gif = !an.gif.empty();
  std::vector<std::optional<Framebuffer>> frames_for_gif(gif ? size_t(an.frames) : 0);
  std::vector<std::pair<uint64_t, uint64_t>> culled(todo.size());  // (culled, primitives) per frame drawn
  std::vector<FrameRecord> drawn(todo.size());
  try {
    if (gif)
      check_memory(double(an.frames) * scene.width * scene.height * (scene.framebuffer == ColorFormat::Float32 ? 20 : 8),
                   fmt::format("the GIF's {} frames of {}x{}", an.frames, scene.width, scene.height));
    std::optional<Progress> bar(std::in_place, "frames");
    std::atomic<int> count{0};
    tbb::task_arena arena(an.jobs);
    arena.execute([&] {
      tbb::parallel_for(size_t(0), todo.size(), [&](size_t i) {
        const int f = todo[i];
        FrameInfo fi;
        Framebuffer fb = [&] {
          if (!ts) return sr->render(f, an.flags.options(), &fi);
          Scene step = scene;
          step.time_step = f;
          return SceneRenderer(step, scene_volume_of_step(step, *ts, size_t(f))).render(0, an.flags.options(), &fi);
        }();
        culled[i] = {fi.culled, fi.primitives};
        const std::string path = frame_path(an.out, f);
        write_image(fb, path, an.flags.alpha);
        const std::vector<uint8_t> bytes = read_file_bytes(path);  // the hash of what is on disk
        drawn[i] = FrameRecord{f, path, hash_framebuffer(fb), hash_bytes(bytes.data(), bytes.size())};
        manifest->add(drawn[i]);
        if (gif) frames_for_gif[size_t(f)].emplace(std::move(fb));
        (*bar)(uint64_t(++count), uint64_t(todo.size()));
      });
    });
    bar.reset();  // clears its line before the list
    for (const FrameRecord& r : drawn) done[r.frame] = Done{r, false};
    for (const auto& [c, p] : culled)
      if (double(c) > 0.05 * double(p)) {
        warn_if_culled(c, p);  // once, for the first such frame
        break;
      }
    if (gif) {
      std::vector<Framebuffer> frames;
      frames.reserve(frames_for_gif.size());
      for (auto& k : frames_for_gif) frames.push_back(std::move(*k));
      write_gif(frames, an.fps, an.gif);
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  error = comm->first_error(error);
  if (!error.empty()) return report_job_failure(error, lead);

  // The list, in frame order: rank 0 prints every rank's frames.
  if (comm->size() > 1) {
    const std::vector<Bytes> all = comm->gather(encode(done));
    for (const Bytes& b : all) decode(b, done);
  }
  if (!lead) return 0;
  int kept = 0;
  for (const auto& [f, d] : done) {
    kept += d.kept;
    const std::string time = ts ? "time " + cf_time_string(ts->times[size_t(f)], ts->time_units, ts->calendar) + ", " : "";
    fmt::print("{}: {}hash {}{}\n", frame_path(an.out, f), time, hex64(d.record.image_hash), d.kept ? " (kept)" : "");
  }
  if (gif) fmt::print("{}: {} frames\n", an.gif, an.frames);
  const std::string where = comm->size() > 1 ? fmt::format(" on {} ranks", comm->size())
                            : shard.whole()  ? std::string()
                                             : fmt::format(" (shard {} of {})", shard.index, shard.count);
  fmt::print("{} frames{} in {:.2f} s{}\n", done.size(), where, seconds_since(t0),
             kept ? fmt::format(", {} kept from the earlier run", kept) : std::string());
  return 0;
}

int run_gallery_command(const CommandLine& cl) {
  const auto& g = cl.gallery;
  const std::unique_ptr<Comm> comm = job_comm();
  const bool lead = comm->rank() == 0;
  std::vector<std::string> files;
  std::string error;
  try {
    files = write_gallery(g.technique, g.dir, g.panel_size, g.threads, job_shard(g.shard, *comm));
  } catch (const std::exception& e) {
    error = e.what();
  }
  error = comm->first_error(error);
  if (!error.empty()) return report_job_failure(error, lead);
  // Rank 0 lists every rank's files.
  std::string mine;
  for (const std::string& f : files) mine += f + "\n";
  const std::vector<Bytes> all = comm->gather(Bytes(mine.begin(), mine.end()));
  if (lead)
    for (const Bytes& b : all) fmt::print("{}", std::string(b.begin(), b.end()));
  return 0;
}

}  // namespace refsplat::cli
