// Encoding and decoding of the .rsdl DrawList file; the layout is documented
// in docs/drawlist-format.md and the two must change together.
#include "io/drawlist_file.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "io/atomic_file.h"

namespace refsplat {

namespace {

constexpr char kMagic[8] = {'R', 'S', 'D', 'L', '\r', '\n', 0x1a, '\n'};
constexpr size_t kHeaderBytes = 72;
constexpr size_t kStateBytes = 64;
constexpr size_t kClearBytes = 24;
constexpr size_t kVertexBytes = 40;
constexpr size_t kLineVertexBytes = 28;
constexpr size_t kCommandBytes = 12;
constexpr size_t kTextureHeaderBytes = 12;

uint64_t fnv1a64(const uint8_t* p, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

class Writer {
 public:
  void u8(uint8_t v) { out.push_back(v); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void f32(float v) {
    uint32_t b;
    std::memcpy(&b, &v, 4);
    u32(b);
  }
  void bytes(const void* p, size_t n) {
    const uint8_t* b = static_cast<const uint8_t*>(p);
    out.insert(out.end(), b, b + n);
  }
  std::vector<uint8_t> out;

 private:
  void put(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(uint8_t(v >> (8 * i)));
  }
};

class Reader {
 public:
  Reader(const uint8_t* p, size_t n) : p_(p), n_(n) {}
  size_t offset() const { return at_; }
  size_t remaining() const { return n_ - at_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error("DrawList file: " + why + " (at byte " + std::to_string(at_) + ")");
  }
  void need(size_t k) const {
    if (k > remaining()) fail("truncated: " + std::to_string(k) + " bytes needed, " + std::to_string(remaining()) + " left");
  }
  uint8_t u8() {
    need(1);
    return p_[at_++];
  }
  uint16_t u16() { return uint16_t(get(2)); }
  uint32_t u32() { return uint32_t(get(4)); }
  uint64_t u64() { return get(8); }
  float f32() {
    const uint32_t b = u32();
    float v;
    std::memcpy(&v, &b, 4);
    return v;
  }
  const uint8_t* take(size_t k) {
    need(k);
    const uint8_t* r = p_ + at_;
    at_ += k;
    return r;
  }
  // A count of records of `record` bytes each that must fit in what is left.
  uint64_t count(const char* what, size_t record) {
    const uint64_t c = u64();
    if (record > 0 && c > remaining() / record) fail(std::string("absurd ") + what + " count " + std::to_string(c));
    return c;
  }
  template <class E>
  E enum_value(uint8_t limit, const char* what) {
    const uint8_t v = u8();
    if (v >= limit) fail(std::string("bad ") + what + " " + std::to_string(v));
    return E(v);
  }
  // Reserved bytes and padding: k bytes that must be zero.
  void zeros(size_t k, const char* what) {
    const uint8_t* p = take(k);
    for (size_t i = 0; i < k; ++i)
      if (p[i] != 0) {
        at_ -= k - i;
        fail(std::string(what) + " must be 0, found " + std::to_string(p[i]));
      }
  }
  bool flag(const char* what) {
    const uint8_t v = u8();
    if (v > 1) fail(std::string("bad ") + what + " flag " + std::to_string(v));
    return v == 1;
  }

 private:
  uint64_t get(int k) {
    need(size_t(k));
    uint64_t v = 0;
    for (int i = 0; i < k; ++i) v |= uint64_t(p_[at_ + i]) << (8 * i);
    at_ += size_t(k);
    return v;
  }
  const uint8_t* p_;
  size_t n_;
  size_t at_ = 0;
};

void write_state(Writer& w, const PipelineState& s) {
  w.u8(s.blend_enable);
  w.u8(uint8_t(s.blend_src));
  w.u8(uint8_t(s.blend_dst));
  w.u8(s.depth_test);
  w.u8(uint8_t(s.depth_func));
  w.u8(s.depth_write);
  w.u8(s.alpha_test);
  w.u8(uint8_t(s.alpha_func));
  w.f32(s.alpha_ref);
  w.u8(s.texture_enable);
  w.u8(uint8_t(s.env_mode));
  w.u8(uint8_t(s.min_filter));
  w.u8(uint8_t(s.mag_filter));
  w.u8(uint8_t(s.wrap_s));
  w.u8(uint8_t(s.wrap_t));
  w.u8(s.line_smooth);
  w.u8(uint8_t(s.shade_model));
  w.u32(s.texture);
  for (float v : s.env_color) w.f32(v);
  for (float v : s.border_color) w.f32(v);
  w.f32(s.line_width);
  w.f32(s.point_size);
}

PipelineState read_state(Reader& r) {
  PipelineState s;
  s.blend_enable = r.flag("blend enable");
  s.blend_src = r.enum_value<BlendFactor>(kBlendFactorCount, "blend factor");
  s.blend_dst = r.enum_value<BlendFactor>(kBlendFactorCount, "blend factor");
  s.depth_test = r.flag("depth test");
  s.depth_func = r.enum_value<CompareFunc>(kCompareFuncCount, "depth func");
  s.depth_write = r.flag("depth write");
  s.alpha_test = r.flag("alpha test");
  s.alpha_func = r.enum_value<CompareFunc>(kCompareFuncCount, "alpha func");
  s.alpha_ref = r.f32();
  s.texture_enable = r.flag("texture enable");
  s.env_mode = r.enum_value<TexEnvMode>(4, "texture env mode");
  s.min_filter = r.enum_value<TexFilter>(2, "min filter");
  s.mag_filter = r.enum_value<TexFilter>(2, "mag filter");
  s.wrap_s = r.enum_value<TexWrap>(3, "wrap mode");
  s.wrap_t = r.enum_value<TexWrap>(3, "wrap mode");
  s.line_smooth = r.flag("line smooth");
  s.shade_model = r.enum_value<ShadeModel>(2, "shade model");
  s.texture = r.u32();
  // (Texturing enabled with no texture bound is accepted: as in GL, where an
  // incomplete texture disables texturing, it draws untextured.)
  for (float& v : s.env_color) v = r.f32();
  for (float& v : s.border_color) v = r.f32();
  s.line_width = r.f32();
  s.point_size = r.f32();
  return s;
}

// The texture table's records, walked without reading their texels: true
// when they fill exactly `bytes`, each 8-bit block padded as a whole (or,
// with row_padding, each row: GL's UNPACK_ALIGNMENT 4, which this format
// does not use), with headers that make sense.
bool texture_table_fits(Reader r, uint64_t count, uint64_t bytes, bool row_padding) {
  const size_t begin = r.offset();
  try {
    for (uint64_t i = 0; i < count; ++i) {
      const uint8_t format = r.u8(), type = r.u8();
      r.u16();
      const uint32_t w = r.u32(), h = r.u32();
      if (format > 2 || type > 1 || w < 1 || h < 1 || w > uint32_t(kMaxTextureSize) || h > uint32_t(kMaxTextureSize)) return false;
      const uint64_t ch = format == 0 ? 1 : format == 1 ? 2 : 4;
      const uint64_t row = uint64_t(w) * ch * (type == 1 ? 4 : 1);
      const uint64_t block = type == 1 ? row * h : row_padding ? (row + 3) / 4 * 4 * h : (row * h + 3) / 4 * 4;
      if (block > r.remaining()) return false;
      r.take(size_t(block));
    }
  } catch (const std::runtime_error&) {
    return false;
  }
  return r.offset() - begin == bytes;
}

}  // namespace

std::vector<uint8_t> encode_drawlist(const DrawList& dl) {
  Writer w;
  w.bytes(kMagic, 8);
  w.u32(kDrawListFileVersion);
  w.u32(uint32_t(dl.width()));
  w.u32(uint32_t(dl.height()));
  w.u32(0);  // flags
  w.u64(dl.states().size());
  w.u64(dl.textures().size());
  w.u64(dl.clears().size());
  w.u64(dl.vertices().size());
  w.u64(dl.line_vertices().size());
  w.u64(dl.commands().size());
  for (const PipelineState& s : dl.states()) write_state(w, s);
  for (const auto& tp : dl.textures()) {
    const Texture& t = *tp;
    w.u8(uint8_t(t.format()));
    w.u8(uint8_t(t.type()));
    w.u16(0);
    w.u32(uint32_t(t.width()));
    w.u32(uint32_t(t.height()));
    if (t.type() == TexelType::U8) {
      w.bytes(t.u8_texels().data(), t.u8_texels().size());
      for (size_t pad = t.u8_texels().size(); pad % 4; ++pad) w.u8(0);
    } else {
      for (float v : t.f32_texels()) w.f32(v);
    }
  }
  for (const ClearValues& c : dl.clears()) {
    for (float v : c.color) w.f32(v);
    w.f32(c.depth);
    w.u8(c.clear_color);
    w.u8(c.clear_depth);
    w.u16(0);
  }
  for (const Vertex& v : dl.vertices())
    for (float f : {v.x, v.y, v.z, v.q, v.r, v.g, v.b, v.a, v.s, v.t}) w.f32(f);
  for (const LineVertex& v : dl.line_vertices())
    for (float f : {v.x, v.y, v.z, v.r, v.g, v.b, v.a}) w.f32(f);
  for (const Command& c : dl.commands()) {
    w.u8(uint8_t(c.op));
    w.u8(0);
    w.u16(0);
    w.u32(c.index);
    w.u32(c.count);
  }
  w.u64(fnv1a64(w.out.data(), w.out.size()));
  return std::move(w.out);
}

DrawList decode_drawlist(const uint8_t* data, size_t size) {
  Reader r(data, size);
  if (size < kHeaderBytes + 8 || std::memcmp(data, kMagic, 8) != 0) r.fail("not a refsplat DrawList file (bad magic)");
  // The checksum covers everything before it; check it first so that any
  // corruption is reported as such rather than as a confusing field error.
  uint64_t stored = 0;
  for (int i = 0; i < 8; ++i) stored |= uint64_t(data[size - 8 + i]) << (8 * i);
  if (stored != fnv1a64(data, size - 8)) r.fail("checksum mismatch: the file is corrupted or truncated");
  Reader body(data, size - 8);
  body.take(8);
  const uint32_t version = body.u32();
  if (version != kDrawListFileVersion)
    body.fail("unsupported version " + std::to_string(version) + " (this build reads version " +
              std::to_string(kDrawListFileVersion) + ")");
  const uint32_t width = body.u32(), height = body.u32();
  if (width < 1 || height < 1 || width > 16384 || height > 16384) body.fail("bad image size");
  if (body.u32() != 0) body.fail("unknown flags");
  const uint64_t n_states = body.count("state", kStateBytes);
  const uint64_t n_textures = body.count("texture", kTextureHeaderBytes);
  const uint64_t n_clears = body.count("clear", kClearBytes);
  const uint64_t n_vertices = body.count("vertex", kVertexBytes);
  const uint64_t n_line_vertices = body.count("line vertex", kLineVertexBytes);
  const uint64_t n_commands = body.count("command", kCommandBytes);
  if (n_states < 1) body.fail("the state table must hold the initial state");
  // Every table but the textures has a fixed record size: what the counts
  // leave is the texture table's.
  const uint64_t fixed = n_states * kStateBytes + n_clears * kClearBytes + n_vertices * kVertexBytes +
                         n_line_vertices * kLineVertexBytes + n_commands * kCommandBytes;
  if (fixed > body.remaining())
    body.fail("the counts need " + std::to_string(fixed) + " bytes of tables, the file has " + std::to_string(body.remaining()));
  const uint64_t texture_bytes = body.remaining() - fixed;
  {
    Reader at_textures = body;
    at_textures.take(size_t(n_states * kStateBytes));
    if (!texture_table_fits(at_textures, n_textures, texture_bytes, false)) {
      if (n_textures > 0 && texture_table_fits(at_textures, n_textures, texture_bytes, true))
        at_textures.fail("texture table: the 8-bit texels are padded row by row (as GL's UNPACK_ALIGNMENT 4); this "
                         "format pads each texture's whole block of texels to a multiple of 4 bytes, never a row "
                         "(docs/drawlist-format.md)");
      at_textures.fail("texture table: the " + std::to_string(n_textures) + " texture records do not fill the " +
                       std::to_string(texture_bytes) + " bytes the other tables' counts leave for them");
    }
  }

  DrawList dl{int(width), int(height)};
  try {
    if (!(read_state(body) == PipelineState{})) body.fail("state 0 is not the default state");
    for (uint64_t i = 1; i < n_states; ++i) dl.add_state_entry(read_state(body));
    for (uint64_t i = 0; i < n_textures; ++i) {
      const TexFormat format = body.enum_value<TexFormat>(3, "texture format");
      const TexelType type = body.enum_value<TexelType>(2, "texel type");
      body.zeros(2, "a texture record's reserved bytes");
      const uint32_t w = body.u32(), h = body.u32();
      if (w < 1 || h < 1 || w > uint32_t(kMaxTextureSize) || h > uint32_t(kMaxTextureSize))
        body.fail("bad texture size");
      const size_t values = size_t(w) * h * channel_count(format);
      if (type == TexelType::U8) {
        const uint8_t* p = body.take(values);
        body.zeros((4 - values % 4) % 4, "texel padding");
        dl.add_texture_entry(std::make_shared<const Texture>(Texture::from_u8(format, int(w), int(h), std::vector<uint8_t>(p, p + values))));
      } else {
        body.need(values * 4);
        std::vector<float> texels(values);
        for (float& v : texels) v = body.f32();
        dl.add_texture_entry(std::make_shared<const Texture>(Texture::from_f32(format, int(w), int(h), std::move(texels))));
      }
    }
    for (uint64_t i = 0; i < n_clears; ++i) {
      ClearValues c;
      for (float& v : c.color) v = body.f32();
      c.depth = body.f32();
      for (float v : {c.color[0], c.color[1], c.color[2], c.color[3], c.depth})
        if (std::isnan(v)) body.fail("clear " + std::to_string(i) + ": a NaN colour or depth");
      c.clear_color = body.flag("clear colour");
      c.clear_depth = body.flag("clear depth");
      body.zeros(2, "a clear record's reserved bytes");
      dl.add_clear_entry(c);
    }
    body.need(n_vertices * kVertexBytes);
    auto& verts = dl.mutable_vertices();
    verts.resize(n_vertices);
    for (size_t i = 0; i < verts.size(); ++i) {
      Vertex& v = verts[i];
      for (float* f : {&v.x, &v.y, &v.z, &v.q, &v.r, &v.g, &v.b, &v.a, &v.s, &v.t}) *f = body.f32();
      if (std::isnan(v.r) || std::isnan(v.g) || std::isnan(v.b) || std::isnan(v.a))
        body.fail("vertex " + std::to_string(i) + ": a NaN colour (colours are clamped to [0, 1]; NaN has no value)");
    }
    body.need(n_line_vertices * kLineVertexBytes);
    auto& lverts = dl.mutable_line_vertices();
    lverts.resize(n_line_vertices);
    for (size_t i = 0; i < lverts.size(); ++i) {
      LineVertex& v = lverts[i];
      for (float* f : {&v.x, &v.y, &v.z, &v.r, &v.g, &v.b, &v.a}) *f = body.f32();
      if (std::isnan(v.r) || std::isnan(v.g) || std::isnan(v.b) || std::isnan(v.a))
        body.fail("line vertex " + std::to_string(i) + ": a NaN colour (colours are clamped to [0, 1]; NaN has no value)");
    }
    for (uint64_t i = 0; i < n_commands; ++i) {
      Command c;
      c.op = body.enum_value<Op>(7, "opcode");
      body.zeros(3, "a command's reserved bytes");
      c.index = body.u32();
      c.count = body.u32();
      dl.append_command(c);
    }
  } catch (const std::invalid_argument& e) {
    body.fail(e.what());
  }
  if (body.remaining() != 0) body.fail("trailing bytes after the command stream");
  return dl;
}

void write_drawlist_file(const DrawList& dl, const std::string& path) { write_bytes_atomically(path, encode_drawlist(dl)); }

DrawList read_drawlist_file(const std::string& path) {
  const std::vector<uint8_t> bytes = read_file_bytes(path);
  try {
    return decode_drawlist(bytes.data(), bytes.size());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace refsplat
