// Writing files so that a failure never leaves a partial file behind: write
// a temporary file beside the target, then rename it over the target.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace refsplat {

// A temporary path in the target's directory that keeps the target's
// extension (image writers choose the format by extension).
std::string temporary_path_for(const std::string& path);

// Calls write(tmp) and renames tmp to path; removes tmp and rethrows if
// write throws. Throws std::runtime_error when the rename fails.
void write_atomically(const std::string& path, const std::function<void(const std::string& tmp)>& write);

// Writes, syncs and closes the bytes, checking each step; on any failure
// (a full disk: "No space left on device") the temporary file is removed
// and std::runtime_error names the file and the reason.
void write_bytes_atomically(const std::string& path, std::span<const uint8_t> bytes);

// Appends the bytes to an existing file and syncs it, each step checked;
// std::runtime_error names the file and the reason. Not atomic: a reader of
// an append-only log must skip a torn last record.
void append_bytes_synced(const std::string& path, std::span<const uint8_t> bytes);

// For programs: on SIGINT or SIGTERM, remove the temporary files of the
// writes in flight, say so on stderr and exit with 128 + the signal, so an
// interrupted run leaves no partial file (finished files stay). Call once.
void remove_temporaries_on_interrupt();
// From now on an interrupt says nothing (temporaries are still removed): a
// rank of a job that has agreed to stop, and whose launcher may kill it
// while it exits, has nothing to report.
void end_quietly_on_interrupt();
std::vector<uint8_t> read_file_bytes(const std::string& path);

}  // namespace refsplat
