// libFuzzer target for the command line: the input is an argument vector
// (arguments separated by newlines, at most 24), parsed and checked as
// refsplat's main does before any work. Any vector must end in a parse, a
// usage error or a clean std::exception, never a crash. The commands
// themselves are not run (they render; the other targets and the bad-input
// catalogue cover what they read).
#include <cstddef>
#include <cstdint>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args{"refsplat"};
  std::string cur;
  for (size_t i = 0; i < size && args.size() < 25; ++i) {
    if (data[i] == '\n') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += char(data[i]);
    }
  }
  if (args.size() < 25) args.push_back(cur);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  // One parser for every input (as CLI11 allows: it is cleared before each
  // parse); building it is most of a short input's time.
  static refsplat::cli::CommandLine cl;
  static refsplat::cli::CommandLineParser parser(cl);
  std::ostringstream out, err;
  try {
    if (!parser.parse(int(argv.size()), argv.data(), out, err)) refsplat::cli::check_command_line(cl);
  } catch (const std::exception&) {
  }
  return 0;
}
