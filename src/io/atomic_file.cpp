#include "io/atomic_file.h"

#include <fmt/core.h>

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace refsplat {

namespace {

// The temporary files being written, for the interrupt handler: a fixed
// table of atomic pointers, because a signal handler may neither lock nor
// allocate. A write that finds the table full is simply not registered.
constexpr int kInFlightSlots = 256;
std::atomic<const char*> g_in_flight[kInFlightSlots];

class InFlight {
 public:
  explicit InFlight(const std::string& path) {
    for (int i = 0; i < kInFlightSlots && slot_ < 0; ++i) {
      const char* empty = nullptr;
      if (g_in_flight[i].compare_exchange_strong(empty, path.c_str())) slot_ = i;
    }
  }
  ~InFlight() {
    if (slot_ >= 0) g_in_flight[slot_].store(nullptr);
  }
  InFlight(const InFlight&) = delete;
  InFlight& operator=(const InFlight&) = delete;

 private:
  int slot_ = -1;
};

std::atomic<bool> g_quiet{false};

extern "C" void remove_temporaries_and_exit(int sig) {
  for (auto& slot : g_in_flight)
    if (const char* p = slot.load()) ::unlink(p);  // async-signal-safe
  static const char msg[] = "refsplat: interrupted; unfinished output files removed\n";
  if (!g_quiet.load()) {
    [[maybe_unused]] const ssize_t n = ::write(2, msg, sizeof msg - 1);
  }
  ::_exit(128 + sig);
}

}  // namespace

void remove_temporaries_on_interrupt() {
  std::signal(SIGINT, remove_temporaries_and_exit);
  std::signal(SIGTERM, remove_temporaries_and_exit);
}

void end_quietly_on_interrupt() { g_quiet.store(true); }

std::string temporary_path_for(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path p(path);
  const std::string name =
      fmt::format(".{}.tmp{}-{}{}", p.stem().string(), getpid(), counter++, p.extension().string());
  return (p.parent_path() / name).string();
}

void write_atomically(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
    throw std::runtime_error(fmt::format("cannot write {}: directory {} does not exist", path, dir.string()));
  const std::string tmp = temporary_path_for(path);
  const InFlight registered(tmp);
  try {
    write(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("cannot write {}: {}", path, why));
  }
}

namespace {

// Writes the bytes to fd, syncs and closes it, checking every step: a full
// disk shows as a short write, ENOSPC or EDQUOT at any of them. Throws
// std::runtime_error naming `path`.
void write_sync_close(int fd, const std::string& path, std::span<const uint8_t> bytes) {
  auto fail = [&](int err) { throw std::runtime_error(fmt::format("cannot write {}: {}", path, std::strerror(err))); };
  if (fd < 0) fail(errno);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(err);
    }
    done += size_t(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {  // EINVAL: a file that cannot be synced (a pipe)
    const int err = errno;
    ::close(fd);
    fail(err);
  }
  if (::close(fd) != 0) fail(errno);
}

}  // namespace

void write_bytes_atomically(const std::string& path, std::span<const uint8_t> bytes) {
  write_atomically(path, [&](const std::string& tmp) {
    write_sync_close(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666), path, bytes);
  });
}

void append_bytes_synced(const std::string& path, std::span<const uint8_t> bytes) {
  write_sync_close(::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC), path, bytes);
}

std::vector<uint8_t> read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot open {}: {}", path, std::strerror(errno)));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw std::runtime_error(fmt::format("cannot read {}", path));
  in.seekg(0);
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) throw std::runtime_error(fmt::format("cannot read {}", path));
  return bytes;
}

}  // namespace refsplat
