// The refsplat command line as data: every subcommand's options, parsed from
// an argument vector, and the checks made before any work (a scene or an
// example, outputs that can be written). Separate from the commands
// themselves so the parser can be fuzzed on its own (tests/fuzz).
#pragma once

#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "raster/framebuffer.h"
#include "raster/renderer.h"

namespace CLI {
class App;
}

namespace refsplat::cli {

struct RasterFlags {
  int threads = 0;
  int tile = RasterOptions{}.tile_size;
  size_t batch = RasterOptions{}.batch_primitives;
  bool reference = false;
  std::string path;
  bool alpha = false;
  bool quiet = false;
  std::string format;

  RasterOptions options() const;
  ColorFormat color_format(ColorFormat def) const;
};

// A scene given as a file or as a built-in example (one of the two).
struct SceneSource {
  std::string file, example;
};

struct CommandLine {
  std::string command;  // the subcommand's name
  std::string memory_limit;

  struct {
    SceneSource scene;
    std::string out;
    int frame = 0;
    int bricks = 0;  // 0: not bricked
    bool whole_volume = false;  // bricks: every rank holds the whole volume
    int drawlist_chunk_mb = -1;  // -1: the scene's
    RasterFlags flags;
  } render;
  struct {
    SceneSource scene;
    std::string out;
    int frame = 0;
  } record;
  struct {
    SceneSource scene;
  } info;
  struct {
    SceneSource scene;
    std::string out = "image_%04d.png", gif;
    int frames = 16, jobs = 1;
    double fps = 10;
    bool time_series = false;
    std::string shard;  // "K/N"
    bool resume = false;
    int drawlist_chunk_mb = -1;  // -1: the scene's
    RasterFlags flags;
  } animate;
  struct {
    std::string a, b, heatmap, drawlist;
    double fail = 1e-6, warn = 1e-6, fail_percent = 0, warn_percent = 0;
  } diff;
  struct {
    std::string technique, dir, shard;
    int panel_size = 256, threads = 0;
  } gallery;
  struct {
    std::string out, record;
    int size = 512;
    RasterFlags flags;
  } demo;
  struct {
    std::string in, out;
    RasterFlags flags;
  } replay;
  struct {
    std::string action;  // export, run or check
    std::string dir, set = "all", images, out, context = "auto";
    bool gl = false;
    int threads = 0;
  } suite;
};

// The exit codes (docs/reliability.md): 0 done; 1 an error (bad input, a
// failed write); kUsageError a bad command line; 128 + the signal when
// interrupted (130 SIGINT, 143 SIGTERM). diff has its own 0-4.
constexpr int kUsageError = 64;

// The parser, bound to one CommandLine; it can parse many argument vectors
// (the fuzzer builds it once).
class CommandLineParser {
 public:
  explicit CommandLineParser(CommandLine& cl);
  ~CommandLineParser();
  CommandLineParser(const CommandLineParser&) = delete;
  CommandLineParser& operator=(const CommandLineParser&) = delete;

  // Resets the CommandLine to its defaults and parses argv into it. On
  // --help, --version or a usage error it prints what CLI11 prints (to out
  // and err) and returns the exit code to end with; nothing when the
  // command is to run. Sets the memory limit's environment variable for
  // --memory-limit.
  std::optional<int> parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

 private:
  CommandLine& cl_;
  std::unique_ptr<CLI::App> app_;
};

// The same, once.
std::optional<int> parse_command_line(int argc, const char* const* argv, CommandLine& cl, std::ostream& out,
                                      std::ostream& err);

// The checks every command makes before its work; throws std::runtime_error.
void check_command_line(const CommandLine& cl);

// Every output a command will write, checked before any work: a directory
// that does not exist or cannot be written to fails now, not after the last
// frame. Empty paths are skipped.
void check_outputs(std::initializer_list<std::string> paths);

// Whether info's argument is a volume file rather than a scene.
bool info_reads_volume_file(const CommandLine& cl);

}  // namespace refsplat::cli
