// The .rsdl file: exact round trips, and clear errors for bad files.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/drawlist_file.h"
#include "io/image_hash.h"
#include "test_util.h"

using namespace refsplat;

namespace {

std::string what_of(const std::vector<uint8_t>& bytes) {
  try {
    decode_drawlist(bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// The checksum recomputed after a test edits the bytes.
std::vector<uint8_t> resealed(std::vector<uint8_t> b) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i + 8 < b.size(); ++i) {
    h ^= b[i];
    h *= 0x100000001b3ull;
  }
  for (int i = 0; i < 8; ++i) b[b.size() - 8 + i] = uint8_t(h >> (8 * i));
  return b;
}

TEST(DrawListFile, RoundTripIsExactAndRendersTheSameBytes) {
  const DrawList dl = test::random_drawlist(31, 160, 120, 2000);
  const std::vector<uint8_t> bytes = encode_drawlist(dl);
  const DrawList back = decode_drawlist(bytes.data(), bytes.size());
  EXPECT_TRUE(back == dl);
  EXPECT_EQ(encode_drawlist(back), bytes);
  EXPECT_TRUE(test::same_pixels(test::render(dl), test::render(back)));

  const std::string path = (std::filesystem::temp_directory_path() / "refsplat_roundtrip.rsdl").string();
  write_drawlist_file(dl, path);
  EXPECT_TRUE(read_drawlist_file(path) == dl);
  std::filesystem::remove(path);
}

TEST(DrawListFile, EveryTruncationIsRejected) {
  DrawList dl(16, 16);
  dl.upload_texture(Texture::from_u8(TexFormat::LuminanceAlpha, 3, 3, std::vector<uint8_t>(18, 7)));
  dl.line({1, 1, 0, 1, 1, 1, 1}, {5, 5, 0, 1, 1, 1, 1});
  const std::vector<uint8_t> bytes = encode_drawlist(dl);
  for (size_t n = 0; n < bytes.size(); ++n) {
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + n);
    EXPECT_FALSE(what_of(cut).empty()) << "truncated to " << n << " bytes was accepted";
  }
}

TEST(DrawListFile, CorruptionAndBadHeadersHaveClearMessages) {
  DrawList dl(16, 16);
  dl.line({1, 1, 0, 1, 1, 1, 1}, {5, 5, 0, 1, 1, 1, 1});
  std::vector<uint8_t> bytes = encode_drawlist(dl);

  std::vector<uint8_t> flipped = bytes;
  flipped.at(100) ^= 0x40;
  EXPECT_NE(what_of(flipped).find("checksum"), std::string::npos);

  std::vector<uint8_t> magic = bytes;
  magic.at(0) = uint8_t(0x58);
  EXPECT_NE(what_of(magic).find("magic"), std::string::npos);

  // A version from the future, with a valid checksum.
  std::vector<uint8_t> version = bytes;
  version.at(8) = 99;
  EXPECT_NE(what_of(resealed(version)).find("unsupported version 99"), std::string::npos);

  // An absurd vertex count is refused before anything is allocated.
  std::vector<uint8_t> absurd = bytes;
  for (int i = 0; i < 8; ++i) absurd.at(56 + i) = 0xff;
  EXPECT_NE(what_of(resealed(absurd)).find("absurd line vertex count"), std::string::npos);

  // A command that points outside the vertex table.
  std::vector<uint8_t> range = bytes;
  const size_t cmd = range.size() - 8 - 12;  // the last command
  range.at(cmd + 4) = 200;
  EXPECT_NE(what_of(resealed(range)).find("vertex range out of bounds"), std::string::npos);

  EXPECT_THROW(read_drawlist_file("/nonexistent/refsplat.rsdl"), std::runtime_error);
}

TEST(DrawListFile, WhatTheReaderRefusesAndAccepts) {
  DrawList dl(16, 16);
  dl.upload_texture(Texture::from_u8(TexFormat::LuminanceAlpha, 3, 3, std::vector<uint8_t>(18, 7)));
  dl.line({1, 1, 0, 1, 1, 1, 1}, {5, 5, 0, 1, 1, 1, 1});
  const std::vector<uint8_t> bytes = encode_drawlist(dl);
  const size_t texels = 72 + dl.states().size() * 64 + 12;  // the 3 x 3 LA texture's 18 bytes, then 2 of padding

  // Rows padded to 4 bytes each (GL's UNPACK_ALIGNMENT) instead of the block.
  std::vector<uint8_t> rows(bytes.begin(), bytes.begin() + std::ptrdiff_t(texels));
  for (int r = 0; r < 3; ++r) {
    rows.insert(rows.end(), bytes.begin() + std::ptrdiff_t(texels + 6 * r), bytes.begin() + std::ptrdiff_t(texels + 6 * r + 6));
    rows.insert(rows.end(), {0, 0});
  }
  rows.insert(rows.end(), bytes.begin() + std::ptrdiff_t(texels + 20), bytes.end());
  EXPECT_NE(what_of(resealed(rows)).find("padded row by row"), std::string::npos) << what_of(resealed(rows));

  // Reserved bytes and padding must be zero.
  std::vector<uint8_t> pad = bytes;
  pad.at(texels + 18) = 1;
  EXPECT_NE(what_of(resealed(pad)).find("texel padding must be 0"), std::string::npos) << what_of(resealed(pad));
  std::vector<uint8_t> cmd = bytes;
  cmd.at(cmd.size() - 8 - 12 + 2) = 5;
  EXPECT_NE(what_of(resealed(cmd)).find("a command's reserved bytes must be 0"), std::string::npos);

  // A NaN colour has no clamped value.
  std::vector<uint8_t> nan = bytes;
  const size_t line_vertices = texels + 20 + dl.clears().size() * 24 + dl.vertices().size() * 40;
  for (int i = 0; i < 4; ++i) nan.at(line_vertices + 12 + size_t(i)) = uint8_t(i < 2 ? 0 : i == 2 ? 0xc0 : 0x7f);
  EXPECT_NE(what_of(resealed(nan)).find("line vertex 0: a NaN colour"), std::string::npos) << what_of(resealed(nan));

  // Texturing enabled with no texture bound draws untextured, as GL does
  // with an incomplete texture; colours out of range are clamped per vertex.
  DrawList a(8, 8), b(8, 8);
  PipelineState on;
  on.texture_enable = true;
  a.set_state(on);
  const Vertex v[4] = {{0, 0, 0.5f, 1, 2, 0.5f, -1, 1, 0, 0}, {8, 0, 0.5f, 1, 2, 0.5f, -1, 1, 1, 0},
                       {8, 8, 0.5f, 1, 2, 0.5f, -1, 1, 1, 1}, {0, 8, 0.5f, 1, 2, 0.5f, -1, 1, 0, 1}};
  a.quad(v[0], v[1], v[2], v[3]);
  b.quads(std::span<const Vertex>(v, 4));
  const std::vector<uint8_t> ab = encode_drawlist(a);
  const DrawList back = decode_drawlist(ab.data(), ab.size());
  EXPECT_TRUE(test::same_pixels(test::render(back), test::render(b)));
  EXPECT_EQ(test::render(back).color(3, 3), (Rgba{1, 0.5f, 0, 1}));
}

TEST(DrawListFile, TexturesBoundBeforeUploadAreRejected) {
  DrawList dl(4, 4);
  PipelineState st;
  st.texture_enable = true;
  st.texture = 0;
  EXPECT_THROW(dl.set_state(st), std::invalid_argument);
}

}  // namespace

namespace {

// The bulk appends the generators fill in parallel build the same DrawList
// as the plain appends, commands merged the same way.
TEST(DrawList, BulkAppendsEqualPlainAppends) {
  test::Rng rng{5};
  std::vector<Vertex> quads(8), tris(6);
  std::vector<LineVertex> lines(6);
  for (auto& v : quads) v = {rng.range(0, 64), rng.range(0, 64), rng.range(0, 1), 1, 1, 0.5f, 0.2f, 0.7f, rng.range(0, 1), 0};
  for (auto& v : tris) v = {rng.range(0, 64), rng.range(0, 64), 0.5f, 1, 0, 1, 0, 1, 0, 0};
  for (auto& v : lines) v = {rng.range(0, 64), rng.range(0, 64), 0.5f, 1, 1, 1, 0.5f};
  DrawList a(64, 64), b(64, 64);
  a.quads(std::span<const Vertex>(quads).first(4));
  a.quads(std::span<const Vertex>(quads).subspan(4));
  a.triangles(tris);
  a.lines(lines);
  a.lines(lines);
  auto fill = [](auto span, const auto& from) { std::copy(from.begin(), from.end(), span.begin()); };
  fill(b.append_quads(4), std::span<const Vertex>(quads).first(4));
  fill(b.append_quads(4), std::span<const Vertex>(quads).subspan(4));
  fill(b.append_triangles(6), tris);
  fill(b.append_lines(6), lines);
  fill(b.append_lines(6), lines);
  EXPECT_TRUE(a == b);
  EXPECT_EQ(b.commands().size(), 3u);  // one command per kind, as the plain appends make
  EXPECT_THROW(b.append_lines(3), std::invalid_argument);
  EXPECT_THROW(b.append_quads(6), std::invalid_argument);
  EXPECT_THROW(b.append_triangles(4), std::invalid_argument);
  EXPECT_TRUE(b.append_lines(0).empty());
}

}  // namespace
