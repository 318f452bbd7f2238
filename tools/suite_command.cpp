#include "suite_command.h"

#include <fcntl.h>
#include <fmt/core.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "conformance/report.h"
#include "conformance/suite.h"
#include "progress.h"

extern char** environ;

namespace refsplat::cli {

namespace fs = std::filesystem;
using namespace refsplat::conformance;

namespace {

// refsplat-gl beside this program (the build folder, or an installed bin/).
std::string find_gl_replayer() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path beside = self.parent_path() / "refsplat-gl";
  if (!ec && fs::is_regular_file(beside)) return beside.string();
  throw std::runtime_error("refsplat-gl is not beside refsplat: it is built where EGL and the GL headers are "
                           "(CMake option REFSPLAT_GL; Debian: libegl-dev libgl-dev)");
}

// Runs argv with stdout and stderr appended to log; returns its exit status.
int run_logged(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for " + argv[0] + ": " + std::strerror(errno));
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// "x.png: 64x48, 11 primitives, 0.002 s on llvmpipe ... (egl), hash ..." -> the renderer.
std::string renderer_from(const std::string& line) {
  const size_t a = line.find(" s on "), b = line.rfind(", hash ");
  return a != std::string::npos && b != std::string::npos && b > a ? line.substr(a + 6, b - a - 6) : "";
}

int report(const SuiteResult& r, const std::string& renderer, const std::string& out_dir) {
  const std::string html = (fs::path(out_dir) / "report.html").string(), junit = (fs::path(out_dir) / "junit.xml").string();
  write_report_html(r, renderer, html);
  write_junit_xml(r, renderer, junit);
  write_results_json(r, renderer, (fs::path(out_dir) / "results.json").string());
  for (size_t i : report_order(r)) {
    const CaseResult& c = r.cases[i];
    if (c.verdict == Verdict::Pass) continue;
    std::string why = c.problem;
    for (const std::string& n : c.limit_notes) why += (why.empty() ? "" : "; ") + n;
    fmt::print("{} {}: {}\n", c.verdict == Verdict::Fail ? "FAIL" : "WARN", c.entry->id, why);
  }
  fmt::print("{} cases: {} passed, {} warned, {} failed ({})\n{}\n{}\n", r.cases.size(), r.passed, r.warned, r.failed,
             renderer, html, junit);
  return r.exit_code();
}

}  // namespace

int run_suite_command(const CommandLine& cl) {
  const auto& su = cl.suite;
  if (su.action == "export") {
    std::optional<Progress> bar(std::in_place, "cases");
    const Manifest m = export_suite(su.dir, su.set, su.threads, [&](size_t d, size_t t) { (*bar)(d, t); });
    bar.reset();
    fmt::print("{}: {} cases (set {}, suite version {})\n", su.dir, m.cases.size(), m.set, m.version);
    return 0;
  }
  if (su.action == "check") {
    const SuiteResult r = check_suite(su.dir, su.images);
    return report(r, "images from " + su.images, su.out.empty() ? su.images : su.out);
  }
  // run --gl: every case through refsplat-gl, then the check.
  const Manifest m = read_suite(su.dir);
  const std::string gl = find_gl_replayer();
  const std::string out = su.out.empty() ? (fs::path(su.dir) / ("gl-" + su.context)).string() : su.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw std::runtime_error("cannot make " + out + ": " + ec.message());
  const std::string log = (fs::path(out) / "refsplat-gl.log").string();
  fs::remove(log, ec);
  std::string renderer;
  std::optional<Progress> bar(std::in_place, "replays");
  for (size_t i = 0; i < m.cases.size(); ++i) {
    const CaseEntry& c = m.cases[i];
    const std::string image = (fs::path(out) / (c.id + ".png")).string();
    fs::remove(image, ec);  // a stale read-back must not stand in for a failed replay
    const int code = run_logged({gl, (fs::path(su.dir) / c.files.at("drawlist")).string(), "-o", image, "--alpha",
                                 "--context", su.context},
                                log);
    const std::vector<std::string> lines = read_lines(log);
    if (code != 0) {
      const std::string last = lines.empty() ? "no output" : lines.back();
      if (i == 0) throw std::runtime_error("refsplat-gl cannot replay here (case " + c.id + "): " + last);
      std::fprintf(stderr, "refsplat: case %s: refsplat-gl failed (exit %d): %s\n", c.id.c_str(), code, last.c_str());
    } else if (renderer.empty() && !lines.empty()) {
      renderer = "refsplat-gl: " + renderer_from(lines.back());
    }
    (*bar)(i + 1, m.cases.size());
  }
  bar.reset();
  const SuiteResult r = check_suite(su.dir, out);
  return report(r, renderer.empty() ? "refsplat-gl" : renderer, out);
}

}  // namespace refsplat::cli
