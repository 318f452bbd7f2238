#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace refsplat::cli {

namespace {
bool g_quiet = false;
constexpr auto kDelay = std::chrono::seconds(1);
constexpr auto kRefresh = std::chrono::milliseconds(100);
}  // namespace

void set_quiet(bool quiet) { g_quiet = quiet; }
bool progress_wanted() { return !g_quiet && isatty(2); }

Progress::Progress(std::string label)
    : label_(std::move(label)), on_(progress_wanted()), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (shown_) std::fprintf(stderr, "\r\033[K");
}

void Progress::operator()(uint64_t done, uint64_t total) {
  if (!on_ || total == 0) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < kDelay || (shown_ && done < total && now - last_ < kRefresh)) return;
  last_ = now;
  shown_ = true;
  const int width = 30, filled = int(width * double(done) / double(total));
  std::fprintf(stderr, "\r%s [%s%s] %3d%%", label_.c_str(), std::string(size_t(filled), '#').c_str(),
               std::string(size_t(width - filled), ' ').c_str(), int(100.0 * double(done) / double(total)));
  std::fflush(stderr);
}

Stage::Stage(std::string label) : label_(std::move(label)) {
  if (!progress_wanted()) return;
  ticker_ = std::thread([this] {
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    if (wake_.wait_for(lock, kDelay, [this] { return done_; })) return;
    while (!done_) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "\r%s %.1f s", label_.c_str(), s);
      std::fflush(stderr);
      shown_ = true;
      wake_.wait_for(lock, kRefresh * 2, [this] { return done_; });
    }
  });
}

Stage::~Stage() {
  if (!ticker_.joinable()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  wake_.notify_one();
  ticker_.join();
  if (shown_) std::fprintf(stderr, "\r\033[K");
}

}  // namespace refsplat::cli
