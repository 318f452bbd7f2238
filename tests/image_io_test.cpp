// Image output: PNG/EXR written through OpenImageIO read back as written,
// and a failed write leaves no file behind.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "demo/demo_drawlist.h"
#include "io/atomic_file.h"
#include "io/image_io.h"
#include "test_util.h"

using namespace refsplat;
namespace fs = std::filesystem;

namespace {

TEST(ImageIo, PngAndExrRoundTrip) {
  const DrawList dl = make_demo_drawlist(64, 48);
  const Framebuffer fb = test::render(dl);
  const fs::path dir = fs::temp_directory_path() / "refsplat_image_io";
  fs::create_directories(dir);
  const std::string png = (dir / "a.png").string(), exr = (dir / "a.exr").string();
  write_image(fb, png, true);
  write_image(fb, exr, true);
  const ImageF p = read_image(png), e = read_image(exr);
  ASSERT_EQ(p.width, 64);
  ASSERT_EQ(p.height, 48);
  const std::vector<uint8_t> rgba8 = to_rgba8_top_down(fb);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x)
      for (int k = 0; k < 4; ++k) {
        const size_t i = (size_t(y) * 64 + x) * 4 + k;
        EXPECT_EQ(std::lround(p.rgba[i] * 255), rgba8[i]);
        EXPECT_EQ(e.rgba[i], fb.color(x, 47 - y)[k]);  // top-down file, bottom-up buffer
      }
  // Without alpha the file is RGB and reads back with alpha 1.
  const std::string rgb = (dir / "rgb.png").string();
  write_image(fb, rgb);
  const ImageF r = read_image(rgb);
  EXPECT_EQ(r.rgba[3], 1.0f);
  EXPECT_EQ(std::lround(r.rgba[0] * 255), rgba8[0]);
  fs::remove(rgb);
  // No temporary files are left behind.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);
  fs::remove_all(dir);
}

// OpenImageIO stamps an EXR with the time of the write (its capDate
// attribute) unless told a date: refsplat gives an empty one, so the same
// frame written a second later is the same bytes.
TEST(ImageIo, AnExrCarriesNoDateSoTheSameFrameIsTheSameBytes) {
  const fs::path path = fs::temp_directory_path() / "refsplat_no_date.exr";
  Framebuffer fb(8, 8, ColorFormat::Float32);
  write_image(fb, path.string(), true);
  const std::vector<uint8_t> bytes = read_file_bytes(path.string());
  const std::string text(bytes.begin(), bytes.end());
  const std::string attr("capDate\0string\0", 15);
  const size_t at = text.find(attr);
  ASSERT_NE(at, std::string::npos) << "no capDate attribute at all";
  ASSERT_LE(at + attr.size() + 4, bytes.size());
  uint32_t size = 0;
  std::memcpy(&size, bytes.data() + at + attr.size(), 4);
  EXPECT_EQ(size, 0u) << "capDate holds " << text.substr(at + attr.size() + 4, size);
}

TEST(ImageIo, FailedWritesLeaveNothing) {
  const Framebuffer fb(8, 8);
  EXPECT_THROW(write_image(fb, "/nonexistent-dir/x.png"), std::runtime_error);
  const fs::path dir = fs::temp_directory_path() / "refsplat_image_io_bad";
  fs::create_directories(dir);
  EXPECT_THROW(write_image(fb, (dir / "x.bmpx").string()), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

// A good 8x6 image written as `ext`, its bytes edited by `damage`, read
// back: the read must fail within a second with `words` in the message,
// and the good file must still read. Returns nothing; failures are EXPECTs.
void expect_damaged_read_refused(const std::string& ext, const std::function<void(std::string&)>& damage,
                                 const std::string& words) {
  const fs::path dir = fs::temp_directory_path() / ("refsplat_image_io_damaged" + ext);
  fs::create_directories(dir);
  const std::string good = (dir / ("good" + ext)).string(), bad = (dir / ("bad" + ext)).string();
  write_image(Framebuffer(8, 6), good);
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  damage(bytes);
  std::ofstream(bad, std::ios::binary) << bytes;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    read_image(bad);
    ADD_FAILURE() << "the damaged " << ext << " was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_NO_THROW(read_image(good));
  fs::remove_all(dir);
}

// Found by the image fuzzer: a text chunk whose length field says 1.7 GB.
// libpng only warns about a chunk over its limit and then allocates it, so
// `diff` used 1.8 GB and 19 s on a 355-byte file. The rule: a chunk over
// 8 MiB is an error, before anything is allocated for it.
TEST(ImageIo, APngChunkClaimingGigabytesIsRefusedWithoutAllocatingIt) {
  expect_damaged_read_refused(".png", [](std::string& bytes) {
    // After the signature (8) and IHDR (25): tEXt, 0x67640000 bytes long.
    bytes.insert(33, std::string("\x67\x64\x00\x00tEXtComment", 15) + std::string(16, 'x'));
  }, "chunk data is too large");
}

// Found by the image fuzzer: a damaged PNG named .ppm went to OpenImageIO,
// which reads a PNG by its content under any name and leaked on it. A file
// with a PNG's signature is read by the checked reader, whatever its name:
// the same pixels as under .png, and this reader's message when damaged.
TEST(ImageIo, APngUnderAnotherNameIsReadAsAPng) {
  const fs::path dir = fs::temp_directory_path() / ("refsplat_image_io_named_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string png = (dir / "a.png").string(), ppm = (dir / "a.ppm").string();
  const Framebuffer fb = test::render(make_demo_drawlist(16, 12));
  write_image(fb, png, true);
  fs::copy_file(png, ppm);
  const ImageF a = read_image(png), b = read_image(ppm);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.rgba, b.rgba);
  // Damaged: a text chunk claiming 1.7 GB, refused by libpng's limits here.
  std::ifstream in(png, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.insert(33, std::string("\x67\x64\x00\x00tEXtComment", 15) + std::string(16, 'x'));
  const std::string bad = (dir / "bad.ppm").string();
  std::ofstream(bad, std::ios::binary) << bytes;
  try {
    read_image(bad);
    ADD_FAILURE() << "the damaged PNG named .ppm was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("chunk data is too large"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// Found by the image fuzzer: an EXR whose string attribute claims 2 GB.
// OpenEXR allocates attributes at their claimed size. The rule: every
// attribute of the header must fit in the file, checked before OpenEXR
// reads it.
TEST(ImageIo, AnExrAttributeLargerThanTheFileIsRefusedBeforeOpenExrReadsIt) {
  expect_damaged_read_refused(".exr", [](std::string& bytes) {
    // The first attribute: name and type after the 8-byte preamble, then its size.
    size_t at = 8;
    for (int terminators = 0; terminators < 2; ++at)
      if (bytes[at] == '\0') ++terminators;
    bytes.replace(at, 4, std::string("\xff\xff\xff\x7f", 4));
  }, "claims 2147483647 bytes");
}

// Ctrl-C in the middle of a write: the temporary file goes, the target never
// appears, the status says interrupted. Run in a child, which the handler exits.
TEST(ImageIo, InterruptedWriteLeavesNothing) {
  const fs::path dir = fs::temp_directory_path() / "refsplat_interrupt";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string target = (dir / "x.png").string();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    remove_temporaries_on_interrupt();
    write_atomically(target, [](const std::string& tmp) {
      std::FILE* f = std::fopen(tmp.c_str(), "wb");
      std::fputs("half an image", f);
      std::fclose(f);
      std::raise(SIGINT);  // as if the user pressed Ctrl-C now
    });
    _exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_TRUE(fs::is_empty(dir)) << "left " << fs::directory_iterator(dir)->path();
  fs::remove_all(dir);
}

}  // namespace

#include "io/image_compare.h"

namespace {

TEST(ImageCompare, IdenticalPassAndAOnePixelChangeIsFoundWhereItIs) {
  const Framebuffer fb = test::render(make_demo_drawlist(64, 48));
  const fs::path dir = fs::temp_directory_path() / "refsplat_compare";
  fs::create_directories(dir);
  const std::string a = (dir / "a.png").string();
  write_image(fb, a);
  const ImageF ia = read_image(a);
  ImageF ib = ia;
  const CompareResult same = compare_images(ia, ib, 1e-6);
  EXPECT_EQ(same.pixels_over, 0u);
  EXPECT_EQ(same.max_error, 0.0);
  // One pixel at (x 17, y 9) from the top, green channel.
  ib.rgba[(size_t(9) * 64 + 17) * 4 + 1] += 0.25f;
  const CompareResult one = compare_images(ia, ib, 1e-6);
  EXPECT_EQ(one.pixels_over, 1u);
  EXPECT_EQ(one.max_x, 17);
  EXPECT_EQ(one.max_y, 9);
  EXPECT_EQ(one.max_channel, 1);
  EXPECT_NEAR(one.max_error, 0.25, 1e-6);
  ImageF small = ia;
  small.width = 10;
  EXPECT_TRUE(compare_images(ia, small, 0).size_mismatch);
  write_heat_map(ia, ib, 0.25, (dir / "heat.png").string());
  EXPECT_TRUE(fs::exists(dir / "heat.png"));
  fs::remove_all(dir);
}

}  // namespace
