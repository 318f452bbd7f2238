#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "conformance/primitives_covering.h"
#include "conformance/suite.h"
#include "io/drawlist_file.h"
#include "io/image_io.h"

namespace refsplat::conformance {

namespace fs = std::filesystem;

const char* to_string(Verdict v) { return v == Verdict::Pass ? "pass" : v == Verdict::Warn ? "warn" : "fail"; }

namespace {

// The candidate for a case: <id> with the first extension that exists.
std::string find_candidate(const std::string& dir, const std::string& id) {
  for (const char* ext : {".png", ".exr", ".tif", ".tiff", ".ppm"}) {
    const fs::path p = fs::path(dir) / (id + ext);
    if (fs::is_regular_file(p)) return p.string();
  }
  return "";
}

std::string percent(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g%%", p);
  return buf;
}

std::string steps(int n) { return std::to_string(n) + (n == 1 ? " step" : " steps"); }

// The per-pixel largest channel error, in 8-bit steps (float candidates:
// rounded to the nearest step), as a histogram: bin 256 is "more than 255".
std::array<uint64_t, 257> error_histogram(const ImageF& ref, const ImageF& img) {
  std::array<uint64_t, 257> hist{};
  const size_t n = size_t(ref.width) * size_t(ref.height);
  for (size_t p = 0; p < n; ++p) {
    double e = 0;
    for (int c = 0; c < 4; ++c) e = std::max(e, std::fabs(double(ref.rgba[p * 4 + c]) - double(img.rgba[p * 4 + c])));
    const double steps = e * 255.0;
    hist[steps >= 255.5 || steps != steps ? 256 : size_t(std::lround(steps))]++;
  }
  return hist;
}

CaseResult check_case(const std::string& suite_dir, const std::string& images_dir, const Manifest& m, const CaseEntry& e) {
  CaseResult r;
  r.entry = &e;
  r.candidate = find_candidate(images_dir, e.id);
  if (r.candidate.empty()) {
    r.problem = "no image " + e.id + ".png (or .exr, .tif, .tiff, .ppm) in " + images_dir;
    return r;
  }
  try {
    r.image = read_image(r.candidate);
  } catch (const std::exception& ex) {
    r.problem = std::string("cannot read the image: ") + ex.what();
    return r;
  }
  r.float_reference = fs::path(r.candidate).extension() == ".exr";
  r.reference = read_image((fs::path(suite_dir) / e.files.at(r.float_reference ? "exr" : "png")).string());
  if (r.image.width != e.width || r.image.height != e.height) {
    r.problem = "the image is " + std::to_string(r.image.width) + "x" + std::to_string(r.image.height) +
                ", the case is " + std::to_string(e.width) + "x" + std::to_string(e.height);
    return r;
  }
  // An image without alpha is compared in its colour channels only.
  if (r.image.file_channels == 1 || r.image.file_channels == 3)
    for (size_t p = 0; p < size_t(e.width) * size_t(e.height); ++p) r.image.rgba[p * 4 + 3] = r.reference.rgba[p * 4 + 3];
  const ToleranceClass& tol = m.tolerance(e);
  const double first_threshold = tol.limits.empty() ? 0.5 / 255 : (tol.limits[0].over_lsb + 0.5) / 255.0;
  r.stats = compare_images(r.reference, r.image, first_threshold);
  const std::array<uint64_t, 257> hist = error_histogram(r.reference, r.image);
  const double pixels = double(e.width) * double(e.height);
  auto share_over = [&](int lsb) {
    uint64_t n = 0;
    for (size_t k = size_t(std::max(lsb + 1, 0)); k < hist.size(); ++k) n += hist[k];
    return 100.0 * double(n) / pixels;
  };
  for (int k = 256; k >= 0; --k)
    if (hist[size_t(k)]) {
      r.max_lsb = k;
      break;
    }
  r.over1_percent = share_over(1);
  r.over3_percent = share_over(3);
  r.verdict = Verdict::Pass;
  for (const Limit& l : tol.limits) {
    const double s = share_over(l.over_lsb);
    if (s > l.fail_percent) {
      r.verdict = Verdict::Fail;
      r.limit_notes.push_back(percent(s) + " of pixels are off by more than " + steps(l.over_lsb) + "; at most " +
                              percent(l.fail_percent) + " may be");
    } else if (s > l.warn_percent) {
      if (r.verdict == Verdict::Pass) r.verdict = Verdict::Warn;
      r.limit_notes.push_back(percent(s) + " of pixels are off by more than " + steps(l.over_lsb) +
                              ", more than Mesa's " + percent(l.warn_percent));
    }
  }
  if (r.verdict == Verdict::Fail && r.stats.max_error > 0) {
    const DrawList dl = read_drawlist_file((fs::path(suite_dir) / e.files.at("drawlist")).string());
    r.worst_primitives = primitives_covering(dl, r.stats.max_x, dl.height() - 1 - r.stats.max_y, 10);
  }
  return r;
}

}  // namespace

SuiteResult check_suite(const std::string& suite_dir, const std::string& images_dir) {
  SuiteResult out;
  out.manifest = read_suite(suite_dir);
  if (!fs::is_directory(images_dir)) throw std::runtime_error("the image folder " + images_dir + " does not exist");
  out.cases.reserve(out.manifest.cases.size());
  for (const CaseEntry& e : out.manifest.cases) {
    try {
      out.cases.push_back(check_case(suite_dir, images_dir, out.manifest, e));
    } catch (const std::exception& ex) {
      throw std::runtime_error("case " + e.id + ": " + ex.what());  // the suite's own files
    }
    const Verdict v = out.cases.back().verdict;
    (v == Verdict::Pass ? out.passed : v == Verdict::Warn ? out.warned : out.failed)++;
  }
  return out;
}

}  // namespace refsplat::conformance
