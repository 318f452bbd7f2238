// The conformance kit (src/conformance, docs/conformance.md): the suite is
// the same bytes on every export, a renderer that draws the references
// passes, one that draws a case wrongly fails exactly that case, the
// tolerance limits sit where the manifest says, and a damaged suite is
// refused naming the case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <unistd.h>

#include "conformance/manifest.h"
#include "conformance/report.h"
#include "conformance/suite.h"
#include "conformance/suite_cases.h"
#include "io/atomic_file.h"
#include "io/image_hash.h"
#include "io/image_io.h"

using namespace refsplat;
using namespace refsplat::conformance;
namespace fs = std::filesystem;

namespace {

// This process's own folder (ctest runs the tests as parallel processes),
// removed when the process ends.
const fs::path& process_dir() {
  static const struct Root {
    fs::path path = fs::path(testing::TempDir()) / ("refsplat_conformance_" + std::to_string(::getpid()));
    ~Root() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  } root;
  return root.path;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = process_dir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The core set, exported once for the tests that only read it.
const fs::path& core_suite() {
  static const fs::path dir = [] {
    const fs::path d = temp_dir("core");
    export_suite(d.string(), "core", 0);
    return d;
  }();
  return dir;
}

// A folder holding the suite's own 8-bit references as candidates.
fs::path references_as_candidates(const std::string& name) {
  const fs::path d = temp_dir(name);
  for (const auto& f : fs::directory_iterator(core_suite()))
    if (f.path().extension() == ".png") fs::copy_file(f.path(), d / f.path().filename());
  return d;
}

const CaseResult& result_of(const SuiteResult& r, const std::string& id) {
  for (const CaseResult& c : r.cases)
    if (c.entry->id == id) return c;
  throw std::runtime_error("no case " + id);
}

std::string read_text(const fs::path& p) {
  const std::vector<uint8_t> b = read_file_bytes(p.string());
  return std::string(b.begin(), b.end());
}

void write_text(const fs::path& p, const std::string& s) {
  std::ofstream(p, std::ios::binary) << s;
}

}  // namespace

TEST(ConformanceSuite, CaseIdsAreUniqueFileNamesAndEveryToleranceClassIsUsed) {
  std::set<std::string> ids, classes;
  for (const SuiteCase& c : suite_cases("all")) {
    EXPECT_TRUE(ids.insert(c.id).second) << c.id;
    EXPECT_EQ(c.id.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-"), std::string::npos) << c.id;
    EXPECT_NO_THROW(tolerance_class(c.tolerance)) << c.id;
    EXPECT_NE(c.drawlist != nullptr, !c.scene_json.empty()) << c.id << ": a DrawList or a scene, one of the two";
    classes.insert(c.tolerance);
  }
  for (const ToleranceClass& t : tolerance_classes()) {
    EXPECT_TRUE(classes.count(t.name)) << t.name << " is used by no case";
    EXPECT_EQ(t.measured.size(), 2u) << t.name << ": llvmpipe and softpipe";
    for (const Limit& l : t.limits) EXPECT_LE(l.warn_percent, l.fail_percent) << t.name;
  }
  EXPECT_EQ(suite_cases("core").size() + suite_cases("techniques").size(), ids.size());
  EXPECT_THROW(suite_cases("most"), std::invalid_argument);
}

// The whole suite, exported on one thread and on two: the same bytes, file
// for file. The golden hash over every case's DrawList and image hashes
// holds the promise that a case never changes under its id: when it moves,
// the change must give the changed cases new ids (suite_cases.h).
TEST(ConformanceSuite, ExportIsTheSameBytesForAnyThreadCountAndCasesKeepTheirImages) {
  const fs::path a = temp_dir("export1"), b = temp_dir("export2");
  const Manifest ma = export_suite(a.string(), "all", 1);
  export_suite(b.string(), "all", 2);
  size_t files = 0;
  for (const auto& f : fs::directory_iterator(a)) {
    ASSERT_TRUE(fs::exists(b / f.path().filename())) << f.path().filename();
    const std::vector<uint8_t> x = read_file_bytes(f.path().string()), y = read_file_bytes((b / f.path().filename()).string());
    EXPECT_EQ(hash_bytes(x.data(), x.size()), hash_bytes(y.data(), y.size())) << f.path().filename() << " differs";
    ++files;
  }
  EXPECT_EQ(files, 1 + 3 * ma.cases.size() + suite_cases("techniques").size());  // manifest, rsdl + png + exr, scenes
  std::string all;
  for (const CaseEntry& c : ma.cases) all += c.id + c.unorm8_hash + c.float_hash + c.file_hashes.at(c.id + ".rsdl");
  EXPECT_EQ(hex64(hash_bytes(reinterpret_cast<const uint8_t*>(all.data()), all.size())), "19f54447c158982f");
}

TEST(ConformanceSuite, TheReferencesPassAgainstThemselvesAsPngAndAsExr) {
  const fs::path png = references_as_candidates("self");
  const SuiteResult r = check_suite(core_suite().string(), png.string());
  EXPECT_EQ(r.passed, r.cases.size());
  EXPECT_EQ(r.exit_code(), 0);
  for (const CaseResult& c : r.cases) EXPECT_EQ(c.max_lsb, 0) << c.entry->id;

  const fs::path exr = temp_dir("self_exr");
  for (const auto& f : fs::directory_iterator(core_suite()))
    if (f.path().extension() == ".exr") fs::copy_file(f.path(), exr / f.path().filename());
  const SuiteResult rf = check_suite(core_suite().string(), exr.string());
  EXPECT_EQ(rf.passed, rf.cases.size());
  EXPECT_TRUE(result_of(rf, "blend-src-one").float_reference);
}

// A wrong blend: the image another source factor draws, given as this one's.
TEST(ConformanceSuite, AWrongBlendFailsExactlyThatCaseAndTheReportsNameItFirst) {
  const fs::path d = references_as_candidates("wrong_blend");
  fs::copy_file(core_suite() / "blend-src-src-color.png", d / "blend-src-dst-color.png", fs::copy_options::overwrite_existing);
  const SuiteResult r = check_suite(core_suite().string(), d.string());
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.passed, r.cases.size() - 1);
  EXPECT_EQ(r.exit_code(), 2);
  const CaseResult& c = result_of(r, "blend-src-dst-color");
  EXPECT_EQ(c.verdict, Verdict::Fail);
  EXPECT_FALSE(c.worst_primitives.empty());
  EXPECT_EQ(r.cases[report_order(r)[0]].entry->id, "blend-src-dst-color");

  write_report_html(r, "test", (d / "report.html").string());
  write_junit_xml(r, "test", (d / "junit.xml").string());
  const std::string html = read_text(d / "report.html"), junit = read_text(d / "junit.xml");
  const size_t first_case = html.find("<section class=\"case ");
  EXPECT_EQ(html.substr(first_case, 60).find("fail\" id=\"blend-src-dst-color\""), 21u) << html.substr(first_case, 80);
  EXPECT_NE(junit.find("failures=\"1\""), std::string::npos);
  const size_t failure = junit.find("<failure");
  ASSERT_NE(failure, std::string::npos);
  EXPECT_NE(junit.rfind("name=\"blend-src-dst-color\"", failure), std::string::npos);
  EXPECT_EQ(junit.find("<failure", failure + 1), std::string::npos);
}

// texture-rgba-modulate-linear's class allows no pixel off by more than 3
// steps, and up to 8 % off by more than 1 (a warning above 4.4 %): 2 steps
// on 704 of its 16,384 pixels (4.3 %) pass, on 1,000 (6.1 %) warn, on
// 1,500 (9.2 %) fail, and 4 steps on one pixel fails.
TEST(ConformanceSuite, ToleranceLimitsPassWarnAndFailWhereTheManifestSays) {
  const std::string id = "texture-rgba-modulate-linear";
  const ImageF ref = read_image((core_suite() / (id + ".png")).string());
  ASSERT_EQ(ref.width * ref.height, 16384);
  const auto verdict_with = [&](int pixels, int steps) {
    const fs::path d = references_as_candidates("limits");
    std::vector<uint8_t> rgba(ref.rgba.size());
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(std::lround(ref.rgba[i] * 255));
    for (int p = 0; p < pixels; ++p) {
      uint8_t& r = rgba[size_t(p) * 4];
      r = uint8_t(r >= 128 ? r - steps : r + steps);
    }
    write_rgba8_image(rgba, ref.width, ref.height, (d / (id + ".png")).string(), true);
    const SuiteResult r = check_suite(core_suite().string(), d.string());
    EXPECT_EQ(r.passed + 1 >= r.cases.size(), true);
    return result_of(r, id).verdict;
  };
  EXPECT_EQ(verdict_with(704, 2), Verdict::Pass);
  EXPECT_EQ(verdict_with(730, 2), Verdict::Warn);  // 4.46 %
  EXPECT_EQ(verdict_with(1000, 2), Verdict::Warn);
  EXPECT_EQ(verdict_with(1500, 2), Verdict::Fail);
  EXPECT_EQ(verdict_with(1, 4), Verdict::Fail);
  EXPECT_EQ(verdict_with(1, 3), Verdict::Pass);
}

TEST(ConformanceSuite, AnImageWithoutAlphaIsComparedInItsColourChannels) {
  const fs::path d = references_as_candidates("rgb");
  const ImageF ref = read_image((core_suite() / "blend-src-dst-alpha.png").string());
  std::vector<uint8_t> rgba(ref.rgba.size());
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(std::lround(ref.rgba[i] * 255));
  write_rgba8_image(rgba, ref.width, ref.height, (d / "blend-src-dst-alpha.png").string(), false);
  ASSERT_EQ(read_image((d / "blend-src-dst-alpha.png").string()).file_channels, 3);
  EXPECT_EQ(result_of(check_suite(core_suite().string(), d.string()), "blend-src-dst-alpha").verdict, Verdict::Pass);
}

TEST(ConformanceSuite, MissingUnreadableAndWronglySizedImagesFailTheirCaseSaying) {
  const fs::path d = references_as_candidates("bad_images");
  fs::remove(d / "depth-less.png");
  write_text(d / "depth-equal.png", "not a PNG");
  write_rgba8_image(std::vector<uint8_t>(10 * 10 * 4, 255), 10, 10, (d / "depth-greater.png").string());
  const SuiteResult r = check_suite(core_suite().string(), d.string());
  EXPECT_EQ(r.failed, 3u);
  EXPECT_NE(result_of(r, "depth-less").problem.find("no image depth-less.png"), std::string::npos);
  EXPECT_NE(result_of(r, "depth-equal").problem.find("cannot read"), std::string::npos);
  EXPECT_NE(result_of(r, "depth-greater").problem.find("is 10x10, the case is 64x32"), std::string::npos);
}

TEST(ConformanceSuite, ADamagedSuiteIsRefusedNamingTheCaseAndTheFile) {
  const fs::path d = temp_dir("damaged");
  for (const auto& f : fs::directory_iterator(core_suite())) fs::copy_file(f.path(), d / f.path().filename());
  const auto error = [&] {
    try {
      read_suite(d.string());
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(), "no error");
  // One byte changed in a DrawList.
  std::vector<uint8_t> rsdl = read_file_bytes((d / "alpha-test.rsdl").string());
  rsdl[rsdl.size() / 2] ^= 1;
  write_bytes_atomically((d / "alpha-test.rsdl").string(), rsdl);
  EXPECT_NE(error().find("case alpha-test: alpha-test.rsdl does not match the manifest's hash"), std::string::npos) << error();
  fs::remove(d / "alpha-test.rsdl");
  EXPECT_NE(error().find("case alpha-test: alpha-test.rsdl is missing"), std::string::npos) << error();
  // Another version's manifest, and one that is not JSON.
  std::string manifest = read_text(d / "manifest.json");
  const size_t v = manifest.find("\"refsplat_suite\": 1");
  ASSERT_NE(v, std::string::npos);
  write_text(d / "manifest.json", std::string(manifest).replace(v, 19, "\"refsplat_suite\": 2"));
  EXPECT_NE(error().find("suite version 2; this refsplat reads version 1"), std::string::npos) << error();
  write_text(d / "manifest.json", manifest.substr(0, manifest.size() / 2));
  EXPECT_NE(error().find("manifest.json is not JSON"), std::string::npos) << error();
  fs::remove(d / "manifest.json");
  EXPECT_NE(error().find("has no manifest.json"), std::string::npos) << error();
}

TEST(ConformanceSuite, TheManifestReadsBackAsWritten) {
  const Manifest m = read_suite(core_suite().string());
  const Manifest again = parse_manifest(manifest_json(m));
  EXPECT_EQ(manifest_json(again), manifest_json(m));
  EXPECT_EQ(m.cases.size(), suite_cases("core").size());
  const ToleranceClass& t = m.tolerance(m.cases[0]);
  EXPECT_FALSE(t.reason.empty());
  EXPECT_FALSE(t.source.empty());
}

TEST(ConformanceSuite, TheGlStateListNamesWhatThePrimitivesUse) {
  DrawList dl(8, 8);
  PipelineState unused;
  unused.blend_enable = true;  // set, then replaced before anything is drawn
  dl.set_state(unused);
  PipelineState st;
  st.depth_test = true;
  st.depth_write = false;
  st.line_smooth = true;
  st.line_width = 2.5f;
  dl.set_state(st);
  dl.line({1, 1, 0, 1, 1, 1, 1}, {6, 6, 0, 1, 1, 1, 1});
  EXPECT_EQ(gl_state_used(dl), (std::vector<std::string>{"depth LESS no write", "lines", "lines smooth width 2.5"}));
}
