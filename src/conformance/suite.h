// Exporting a conformance suite and checking a renderer's images against it
// (docs/conformance.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "conformance/manifest.h"
#include "io/image_compare.h"

namespace refsplat::conformance {

// Writes every case of `set` ("core", "techniques", "all") into dir (made
// if absent): <id>.rsdl, <id>.json for technique cases, <id>.png (8-bit
// framebuffer, RGBA) and <id>.exr (float), then manifest.json. The bytes do
// not depend on the machine or the thread count (0 = all cores). progress,
// if set, is called after each case with (done, total). A failed export
// (a full disk) removes the suite's files it reached, and the folder if it
// made it, and throws: no half suite is left behind.
Manifest export_suite(const std::string& dir, const std::string& set, int threads = 0,
                      const std::function<void(size_t, size_t)>& progress = {});

// Reads dir/manifest.json and checks that every case's files are there and
// unchanged (their hashes). Throws std::runtime_error naming the case and
// the file on the first that is not.
Manifest read_suite(const std::string& dir);

enum class Verdict { Pass, Warn, Fail };
const char* to_string(Verdict v);  // "pass", "warn", "fail"

struct CaseResult {
  const CaseEntry* entry = nullptr;
  Verdict verdict = Verdict::Fail;
  std::string problem;  // why it failed without a comparison (no image, wrong size, unreadable); else ""
  std::string candidate;  // the candidate image's path ("" if none)
  bool float_reference = false;  // compared with the EXR (a float candidate) rather than the PNG
  CompareResult stats;           // refsplat diff's statistics (threshold: the first limit's)
  int max_lsb = 0;
  double over1_percent = 0, over3_percent = 0;
  std::vector<std::string> limit_notes;       // each limit the candidate exceeded, in words
  std::vector<std::string> worst_primitives;  // failures: primitives whose bounds hold the worst pixel
  ImageF reference, image;                    // for the report
};

struct SuiteResult {
  SuiteResult() = default;
  SuiteResult(SuiteResult&&) = default;
  SuiteResult& operator=(SuiteResult&&) = default;
  SuiteResult(const SuiteResult&) = delete;  // the cases point into the manifest
  Manifest manifest;
  std::vector<CaseResult> cases;  // in the manifest's order
  size_t passed = 0, warned = 0, failed = 0;
  int exit_code() const { return failed ? 2 : warned ? 1 : 0; }
};

// Checks the images in images_dir, named <id>.png (or .exr, .tif, .tiff,
// .ppm), against the suite in suite_dir. A missing, unreadable or wrongly
// sized image fails its case; a damaged suite throws (read_suite).
SuiteResult check_suite(const std::string& suite_dir, const std::string& images_dir);

}  // namespace refsplat::conformance
