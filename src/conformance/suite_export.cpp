#include <filesystem>
#include <stdexcept>

#include "conformance/suite.h"
#include "conformance/suite_cases.h"
#include "io/atomic_file.h"
#include "io/drawlist_file.h"
#include "io/image_hash.h"
#include "io/image_io.h"
#include "raster/renderer.h"
#include "util/version.h"

namespace refsplat::conformance {

namespace fs = std::filesystem;

namespace {

std::string file_hash(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  return hex64(hash_bytes(bytes.data(), bytes.size()));
}

Framebuffer render_reference(const DrawList& dl, ColorFormat format, int threads) {
  Framebuffer fb(dl.width(), dl.height(), format);
  RasterOptions opt;
  opt.threads = threads;
  rasterize(dl, fb, opt);
  return fb;
}

Manifest export_cases(const std::string& dir, const std::string& set, const std::vector<SuiteCase>& cases, int threads,
                      const std::function<void(size_t, size_t)>& progress, std::vector<std::string>& written) {
  Manifest m;
  m.version = kSuiteVersion;
  m.refsplat_version = REFSPLAT_VERSION;
  m.set = set;
  std::vector<std::string> used_classes;
  for (size_t i = 0; i < cases.size(); ++i) {
    const SuiteCase& c = cases[i];
    const DrawList dl = case_drawlist(c, threads);
    CaseEntry e{c.id, c.set, c.feature, c.tolerance, gl_state_used(dl), dl.width(), dl.height(), dl.primitive_count(),
                {}, {}, "", ""};
    const auto put = [&](const std::string& role, const std::string& name) {
      e.files[role] = name;
      e.file_hashes[name] = file_hash((fs::path(dir) / name).string());
    };
    const std::string base = (fs::path(dir) / c.id).string();
    written.push_back(base + ".rsdl");  // before the write: a failed write removes its own temporary only
    write_drawlist_file(dl, base + ".rsdl");
    put("drawlist", c.id + ".rsdl");
    if (!c.scene_json.empty()) {
      written.push_back(base + ".json");
      write_bytes_atomically(base + ".json", {reinterpret_cast<const uint8_t*>(c.scene_json.data()), c.scene_json.size()});
      put("scene", c.id + ".json");
    }
    const Framebuffer u8 = render_reference(dl, ColorFormat::Unorm8, threads);
    written.push_back(base + ".png");
    write_image(u8, base + ".png", true);
    put("png", c.id + ".png");
    const Framebuffer f32 = render_reference(dl, ColorFormat::Float32, threads);
    written.push_back(base + ".exr");
    write_image(f32, base + ".exr", true);
    put("exr", c.id + ".exr");
    e.unorm8_hash = hex64(hash_framebuffer(u8));
    e.float_hash = hex64(hash_framebuffer(f32));
    bool known = false;
    for (const std::string& u : used_classes) known = known || u == c.tolerance;
    if (!known) used_classes.push_back(c.tolerance);
    m.cases.push_back(std::move(e));
    if (progress) progress(i + 1, cases.size());
  }
  for (const ToleranceClass& t : tolerance_classes())
    for (const std::string& u : used_classes)
      if (u == t.name) m.classes.push_back(t);
  const std::string text = manifest_json(m);
  written.push_back((fs::path(dir) / "manifest.json").string());
  write_bytes_atomically((fs::path(dir) / "manifest.json").string(),
                         {reinterpret_cast<const uint8_t*>(text.data()), text.size()});
  return m;
}

}  // namespace

Manifest export_suite(const std::string& dir, const std::string& set, int threads,
                      const std::function<void(size_t, size_t)>& progress) {
  const std::vector<SuiteCase> cases = suite_cases(set);  // checks the set's name first
  std::error_code ec;
  const bool existed = fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw std::runtime_error("cannot make the suite folder " + dir + ": " + ec.message());
  // A failed export (a full disk, a bad case) takes back what it wrote:
  // half a suite is not left looking like one.
  std::vector<std::string> written;
  try {
    return export_cases(dir, set, cases, threads, progress, written);
  } catch (...) {
    for (const std::string& f : written) fs::remove(f, ec);
    if (!existed) fs::remove(dir, ec);
    throw;
  }
}

Manifest read_suite(const std::string& dir) {
  const std::string path = (fs::path(dir) / "manifest.json").string();
  if (!fs::is_regular_file(path))
    throw std::runtime_error(dir + " is not a suite: it has no manifest.json (refsplat suite export writes one)");
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  Manifest m = parse_manifest(std::string(bytes.begin(), bytes.end()));
  for (const CaseEntry& c : m.cases)
    for (const auto& [name, hash] : c.file_hashes) {
      const std::string p = (fs::path(dir) / name).string();
      if (!fs::is_regular_file(p)) throw std::runtime_error("case " + c.id + ": " + name + " is missing from " + dir);
      if (file_hash(p) != hash)
        throw std::runtime_error("case " + c.id + ": " + name +
                                 " does not match the manifest's hash (damaged or replaced; export the suite again)");
    }
  return m;
}

}  // namespace refsplat::conformance
