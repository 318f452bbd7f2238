// The manifest of a frame job, which makes it resumable: beside the frames,
// one file per shard, JSON lines: the job's parameters first, then a line
// for every frame finished (its file and hashes), appended and synced after
// the frame's file was renamed into place. A job killed at any moment
// (SIGKILL included) leaves at worst a torn last line, which the reader
// skips, and `--resume` renders only what is missing or not as recorded.
// Appending keeps a long job's manifest writes linear in its frames.
// Format: docs/clusters.md.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "cluster/shard.h"

namespace refsplat {

// What decides a job's bytes (the scene, its data, the output format), as
// named values; two runs with equal parameters make equal frames.
struct JobParameters {
  std::vector<std::pair<std::string, std::string>> items;
  uint64_t hash() const;
};

struct FrameRecord {
  int frame = 0;
  std::string file;         // as frame_path() names it
  uint64_t image_hash = 0;  // hash_framebuffer(), as the command prints it
  uint64_t file_hash = 0;   // FNV-1a of the file's bytes
};

// The manifest of a frame pattern: the pattern's conversion replaced by
// "manifest" and its extension by ".jsonl" (f_%04d.png: f_manifest.jsonl),
// with the shard before the extension (f_manifest.1-of-4.jsonl).
std::string manifest_path(const std::string& pattern, Shard shard);

class FrameManifest {
 public:
  // The shard's manifest, written afresh (atomically) with the parameters
  // and the frames already done (kept by --resume) now if there are any,
  // else with the first frame: a job that finishes no frame leaves none.
  FrameManifest(const std::string& pattern, Shard shard, const JobParameters& parameters,
                const std::vector<FrameRecord>& done = {});
  // Appends a finished frame and syncs. Thread-safe. Throws
  // std::runtime_error naming the file and the reason when it cannot.
  void add(const FrameRecord& record);
  const std::string& path() const { return path_; }

 private:
  void write_fresh(const std::vector<FrameRecord>& done);
  std::string path_, head_;
  bool written_ = false;
  std::mutex mutex_;
};

struct ResumeScan {
  std::map<int, FrameRecord> verified;  // on disk with the recorded bytes
  int changed = 0;                      // recorded, but the file is missing or other bytes
  int other_parameters = 0;             // recorded by a job with other parameters
};

// The given frames that an earlier run of the same job (split into any
// number of shards) finished: every manifest of the pattern is read, and a
// frame counts only if its file's bytes hash as recorded. Throws
// std::runtime_error for a manifest that is not one.
ResumeScan scan_for_resume(const std::string& pattern, const JobParameters& parameters, const std::vector<int>& frames);

// Removes what a killed writer left of the shard's frames and manifest
// (their hidden temporaries, which SIGKILL gives no chance to remove);
// returns how many.
int remove_stale_temporaries(const std::string& pattern, Shard shard, const std::vector<int>& frames);

}  // namespace refsplat
