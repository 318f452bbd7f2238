// Progress on a terminal for work that takes more than a second: a bar for
// counted work, elapsed seconds for a stage that counts nothing. Nothing is
// shown when stderr is not a terminal or the command has --quiet, and
// nothing for work that ends within the first second.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace refsplat::cli {

// --quiet: no progress at all.
void set_quiet(bool quiet);
bool progress_wanted();

class Progress {
 public:
  explicit Progress(std::string label);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // Thread-safe.
  void operator()(uint64_t done, uint64_t total);

 private:
  std::string label_;
  bool on_, shown_ = false;
  std::chrono::steady_clock::time_point start_, last_{};
  std::mutex mutex_;
};

// "label 2.5 s" refreshed while the stage lasts, from its first second on.
class Stage {
 public:
  explicit Stage(std::string label);
  ~Stage();
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;

 private:
  std::string label_;
  bool shown_ = false, done_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread ticker_;
};

}  // namespace refsplat::cli
