#include "cluster/frame_manifest.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <system_error>

#include "io/animation.h"
#include "io/atomic_file.h"
#include "io/image_hash.h"

namespace refsplat {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr int kManifestVersion = 1;

// The file name of the pattern with its integer conversion (%d, %04d)
// replaced: the part before it and the part after.
std::pair<std::string, std::string> around_conversion(const std::string& name) {
  for (size_t i = 0; i + 1 < name.size(); ++i) {
    if (name[i] != '%') continue;
    if (name[i + 1] == '%') {
      ++i;
      continue;
    }
    const size_t end = name.find_first_of("diu", i + 1);
    if (end != std::string::npos) return {name.substr(0, i), name.substr(end + 1)};
  }
  throw std::invalid_argument("frame pattern '" + name + "' has no integer conversion such as %04d");
}

// The manifest's file name without shard and extension: "f_manifest".
std::string manifest_stem(const std::string& pattern) {
  const fs::path p(pattern);
  const std::string before = around_conversion(p.filename().string()).first;
  return before + "manifest";
}

uint64_t parse_hex64(const std::string& s) {
  size_t used = 0;
  const uint64_t v = std::stoull(s, &used, 16);
  if (used != s.size() || s.size() != 16) throw std::invalid_argument("not 16 hex digits");
  return v;
}

}  // namespace

uint64_t JobParameters::hash() const {
  std::string text;
  for (const auto& [k, v] : items) text += k + "=" + v + "\n";
  return hash_bytes(reinterpret_cast<const uint8_t*>(text.data()), text.size());
}

std::string manifest_path(const std::string& pattern, Shard shard) {
  const fs::path p(pattern);
  const std::string name = shard.whole() ? fmt::format("{}.jsonl", manifest_stem(pattern))
                                         : fmt::format("{}.{}.jsonl", manifest_stem(pattern), shard.tag());
  return (p.parent_path() / name).string();
}

namespace {

std::string frame_line(const FrameRecord& r) {
  return Json{{"frame", r.frame},
              {"file", fs::path(r.file).filename().string()},
              {"image_hash", hex64(r.image_hash)},
              {"file_hash", hex64(r.file_hash)}}
             .dump() +
         "\n";
}

}  // namespace

FrameManifest::FrameManifest(const std::string& pattern, Shard shard, const JobParameters& parameters,
                             const std::vector<FrameRecord>& done)
    : path_(manifest_path(pattern, shard)) {
  Json params = Json::object();
  for (const auto& [k, v] : parameters.items) params[k] = v;
  const Json head{{"refsplat_frames", kManifestVersion},
                  {"pattern", fs::path(pattern).filename().string()},
                  {"shard", {shard.index, shard.count}},
                  {"parameters", params},
                  {"parameters_hash", hex64(parameters.hash())}};
  head_ = head.dump() + "\n";
  if (!done.empty()) write_fresh(done);
}

void FrameManifest::write_fresh(const std::vector<FrameRecord>& done) {
  std::string text = head_;
  for (const FrameRecord& r : done) text += frame_line(r);
  write_bytes_atomically(path_, {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
  written_ = true;
}

void FrameManifest::add(const FrameRecord& record) {
  const std::string line = frame_line(record);
  const std::lock_guard lock(mutex_);
  if (!written_) {
    write_fresh({record});
    return;
  }
  append_bytes_synced(path_, {reinterpret_cast<const uint8_t*>(line.data()), line.size()});
}

ResumeScan scan_for_resume(const std::string& pattern, const JobParameters& parameters, const std::vector<int>& frames) {
  const fs::path dir = fs::path(pattern).parent_path().empty() ? fs::path(".") : fs::path(pattern).parent_path();
  const std::string stem = manifest_stem(pattern);
  const std::string want = hex64(parameters.hash());
  const std::set<int> mine(frames.begin(), frames.end());
  ResumeScan scan;
  std::error_code ec;
  std::vector<fs::path> manifests;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(stem, 0) == 0 && e.path().extension() == ".jsonl" &&
        (name == stem + ".jsonl" || name.find("-of-") != std::string::npos))
      manifests.push_back(e.path());
  }
  std::sort(manifests.begin(), manifests.end());  // the same scan whatever order the directory lists
  for (const fs::path& m : manifests) {
    const std::vector<uint8_t> bytes = read_file_bytes(m.string());
    const std::string text(bytes.begin(), bytes.end());
    const size_t eol = text.find('\n');
    bool same = false;
    try {
      const Json head = Json::parse(text.substr(0, eol));
      if (head.at("refsplat_frames").get<int>() != kManifestVersion)
        throw std::runtime_error("version " + head.at("refsplat_frames").dump() + ", this refsplat reads version " +
                                 std::to_string(kManifestVersion));
      same = head.at("parameters_hash").get<std::string>() == want;
    } catch (const std::exception& e) {
      throw std::runtime_error(m.string() + ": not a refsplat frame manifest (" + e.what() +
                               "); remove it to render every frame again");
    }
    // Frame lines: one that does not parse (torn by a kill) is skipped; its
    // frame, if its file is there, is simply rendered again.
    for (size_t at = eol == std::string::npos ? text.size() : eol + 1; at < text.size();) {
      const size_t next = std::min(text.find('\n', at), text.size());
      const std::string line = text.substr(at, next - at);
      at = next + 1;
      FrameRecord r;
      std::string file;
      try {
        const Json f = Json::parse(line);
        r.frame = f.at("frame").get<int>();
        file = f.at("file").get<std::string>();
        r.image_hash = parse_hex64(f.at("image_hash").get<std::string>());
        r.file_hash = parse_hex64(f.at("file_hash").get<std::string>());
      } catch (const std::exception&) {
        continue;
      }
      if (!mine.count(r.frame)) continue;
      if (!same) {
        ++scan.other_parameters;
        continue;
      }
      r.file = frame_path(pattern, r.frame);
      std::error_code fe;
      bool ok = fs::path(r.file).filename().string() == file && fs::is_regular_file(r.file, fe);
      if (ok) {
        const std::vector<uint8_t> b = read_file_bytes(r.file);
        ok = hash_bytes(b.data(), b.size()) == r.file_hash;
      }
      if (ok)
        scan.verified[r.frame] = r;
      else
        ++scan.changed;
    }
  }
  return scan;
}

int remove_stale_temporaries(const std::string& pattern, Shard shard, const std::vector<int>& frames) {
  const fs::path dir = fs::path(pattern).parent_path().empty() ? fs::path(".") : fs::path(pattern).parent_path();
  // temporary_path_for() names them ".<stem>.tmp<pid>-<n><extension>". Only
  // this shard's: the other shards of the job may be writing theirs now.
  auto prefix = [](const std::string& file) { return fmt::format(".{}.tmp", fs::path(file).stem().string()); };
  std::set<std::string> prefixes{prefix(manifest_path(pattern, shard))};
  for (int f : frames) prefixes.insert(prefix(frame_path(pattern, f)));
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const size_t t = name.rfind(".tmp");
    if (name[0] == '.' && t != std::string::npos && prefixes.count(name.substr(0, t + 4))) stale.push_back(e.path());
  }
  int removed = 0;
  for (const fs::path& p : stale)
    if (fs::remove(p, ec)) ++removed;
  return removed;
}

}  // namespace refsplat
