#include "raster/drawlist.h"

#include "util/memory_limit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace refsplat {

const char* to_string(Op op) {
  switch (op) {
    case Op::Clear:
      return "Clear";
    case Op::SetState:
      return "SetState";
    case Op::UploadTexture:
      return "UploadTexture";
    case Op::Triangles:
      return "Triangles";
    case Op::Quads:
      return "Quads";
    case Op::Lines:
      return "Lines";
    case Op::Points:
      return "Points";
  }
  return "?";
}

DrawList::DrawList(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("DrawList size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 1..16384");
  states_.push_back(PipelineState{});
}

void DrawList::clear(const ClearValues& c) { append_command({Op::Clear, add_clear_entry(c), 0}); }

void DrawList::validate_state(const PipelineState& s) const {
  if (s.blend_dst == BlendFactor::SrcAlphaSaturate)
    throw std::invalid_argument("SRC_ALPHA_SATURATE is only a source blend factor");
  if (s.texture != kNoTexture && s.texture >= uploaded_textures_)
    throw std::invalid_argument("state binds texture " + std::to_string(s.texture) + " before it was uploaded");
  auto finite = [](float v) { return std::isfinite(v); };
  for (int k = 0; k < 4; ++k)
    if (!finite(s.env_color[k]) || !finite(s.border_color[k]))
      throw std::invalid_argument("env and border colours must be finite");
  if (!(s.line_width > 0.0f && s.line_width <= 64.0f)) throw std::invalid_argument("line width must be in (0, 64]");
  if (!(s.point_size > 0.0f && s.point_size <= 64.0f)) throw std::invalid_argument("point size must be in (0, 64]");
  if (!finite(s.alpha_ref)) throw std::invalid_argument("alpha reference must be finite");
}

void DrawList::set_state(const PipelineState& s) {
  if (s == states_[current_state_]) return;
  validate_state(s);
  // Reuse the previous entry when toggling back and forth between two states.
  uint32_t index;
  if (states_.size() >= 2 && states_[states_.size() - 2] == s && current_state_ == states_.size() - 1)
    index = uint32_t(states_.size() - 2);
  else
    index = add_state_entry(s);
  // append_command() would validate the state a second time.
  commands_.push_back({Op::SetState, index, 0});
  current_state_ = index;
}

uint32_t DrawList::add_state_entry(const PipelineState& s) {
  if (states_.size() >= 0xfffffff0u) throw std::length_error("too many states");
  states_.push_back(s);
  return uint32_t(states_.size() - 1);
}

uint32_t DrawList::add_clear_entry(const ClearValues& c) {
  clears_.push_back(c);
  return uint32_t(clears_.size() - 1);
}

uint32_t DrawList::add_texture_entry(std::shared_ptr<const Texture> t) {
  if (t == nullptr) throw std::invalid_argument("a texture entry needs a texture");
  if (textures_.size() >= 0xfffffff0u) throw std::length_error("too many textures");
  textures_.push_back(std::move(t));
  return uint32_t(textures_.size() - 1);
}

uint32_t DrawList::upload_texture(std::shared_ptr<const Texture> t) {
  const uint32_t id = add_texture_entry(std::move(t));
  append_command({Op::UploadTexture, id, 0});
  return id;
}

uint32_t DrawList::upload_texture(Texture t) { return upload_texture(std::make_shared<const Texture>(std::move(t))); }

void DrawList::append_command(const Command& c) {
  auto fail = [&](const std::string& why) {
    throw std::invalid_argument(std::string(to_string(c.op)) + " command " + std::to_string(commands_.size()) + ": " +
                                why);
  };
  switch (c.op) {
    case Op::Clear:
      if (c.index >= clears_.size()) fail("clear index out of range");
      commands_.push_back(c);
      return;
    case Op::SetState:
      if (c.index >= states_.size()) fail("state index out of range");
      validate_state(states_[c.index]);
      current_state_ = c.index;
      commands_.push_back(c);
      return;
    case Op::UploadTexture:
      if (c.index != uploaded_textures_ || c.index >= textures_.size()) fail("textures must be uploaded in id order");
      ++uploaded_textures_;
      commands_.push_back(c);
      return;
    case Op::Triangles:
    case Op::Quads:
      if (c.count % (c.op == Op::Triangles ? 3 : 4) != 0) fail("vertex count is not a whole number of primitives");
      if (uint64_t(c.index) + c.count > vertices_.size()) fail("vertex range out of bounds");
      break;
    case Op::Lines:
      if (c.count % 2 != 0) fail("vertex count is odd");
      [[fallthrough]];
    case Op::Points:
      if (uint64_t(c.index) + c.count > line_vertices_.size()) fail("vertex range out of bounds");
      break;
    default:
      fail("unknown opcode");
  }
  append_primitives(c.op, c.index, c.count);
}

// Extends the last command when it is the same kind and its vertices are
// contiguous with the new ones.
void DrawList::append_primitives(Op op, uint32_t first, uint32_t count) {
  if (count == 0) return;
  if (!commands_.empty()) {
    Command& last = commands_.back();
    if (last.op == op && uint64_t(last.index) + last.count == first && uint64_t(last.count) + count < 0xffffff00u) {
      last.count += count;
      return;
    }
  }
  commands_.push_back({op, first, count});
}

static uint32_t checked_size(size_t n) {
  if (n >= 0xffffff00u) throw std::length_error("DrawList vertex table is full (2^32 vertices)");
  return uint32_t(n);
}

void DrawList::triangles(std::span<const Vertex> v) {
  if (v.size() % 3) throw std::invalid_argument("triangles: vertex count must be a multiple of 3");
  const uint32_t first = checked_size(vertices_.size());
  vertices_.insert(vertices_.end(), v.begin(), v.end());
  append_primitives(Op::Triangles, first, uint32_t(v.size()));
}

void DrawList::quads(std::span<const Vertex> v) {
  if (v.size() % 4) throw std::invalid_argument("quads: vertex count must be a multiple of 4");
  const uint32_t first = checked_size(vertices_.size());
  vertices_.insert(vertices_.end(), v.begin(), v.end());
  append_primitives(Op::Quads, first, uint32_t(v.size()));
}

void DrawList::quad(const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d) {
  const Vertex v[4] = {a, b, c, d};
  quads(v);
}

void DrawList::reserve_more(size_t vertices, size_t line_vertices, size_t states, size_t commands) {
  // The generators reserve a frame's primitives here: the place to refuse a
  // DrawList over the memory limit before it is built.
  check_memory(double(vertices_.size() + vertices) * sizeof(Vertex) +
                   double(line_vertices_.size() + line_vertices) * sizeof(LineVertex) +
                   double(states_.size() + states) * sizeof(PipelineState) +
                   double(commands_.size() + commands) * sizeof(Command),
               "the frame's DrawList (" + std::to_string(vertices_.size() + vertices) + " vertices, " +
                   std::to_string(line_vertices_.size() + line_vertices) + " line vertices, " +
                   std::to_string(states_.size() + states) + " states)");
  vertices_.reserve(vertices_.size() + vertices);
  line_vertices_.reserve(line_vertices_.size() + line_vertices);
  states_.reserve(states_.size() + states);
  commands_.reserve(commands_.size() + commands);
}

void DrawList::lines(std::span<const LineVertex> v) {
  if (v.size() % 2) throw std::invalid_argument("lines: vertex count must be even");
  const uint32_t first = checked_size(line_vertices_.size());
  line_vertices_.insert(line_vertices_.end(), v.begin(), v.end());
  append_primitives(Op::Lines, first, uint32_t(v.size()));
}

// Grows a vertex table by `count` uninitialised entries; returns the first.
template <class Table>
static uint32_t grow(Table& table, size_t count) {
  const uint32_t first = checked_size(table.size());
  checked_size(table.size() + count);
  table.resize(table.size() + count);
  return first;
}

std::span<Vertex> DrawList::append_triangles(size_t count) {
  if (count % 3) throw std::invalid_argument("triangles: vertex count must be a multiple of 3");
  const uint32_t first = grow(vertices_, count);
  append_primitives(Op::Triangles, first, uint32_t(count));
  return {vertices_.data() + first, count};
}

std::span<Vertex> DrawList::append_quads(size_t count) {
  if (count % 4) throw std::invalid_argument("quads: vertex count must be a multiple of 4");
  const uint32_t first = grow(vertices_, count);
  append_primitives(Op::Quads, first, uint32_t(count));
  return {vertices_.data() + first, count};
}

std::span<LineVertex> DrawList::append_lines(size_t count) {
  if (count % 2) throw std::invalid_argument("lines: vertex count must be even");
  const uint32_t first = grow(line_vertices_, count);
  append_primitives(Op::Lines, first, uint32_t(count));
  return {line_vertices_.data() + first, count};
}

void DrawList::line(const LineVertex& a, const LineVertex& b) {
  const LineVertex v[2] = {a, b};
  lines(v);
}

void DrawList::points(std::span<const LineVertex> v) {
  const uint32_t first = checked_size(line_vertices_.size());
  line_vertices_.insert(line_vertices_.end(), v.begin(), v.end());
  append_primitives(Op::Points, first, uint32_t(v.size()));
}

uint64_t DrawList::primitive_count() const {
  uint64_t n = 0;
  for (const Command& c : commands_) {
    switch (c.op) {
      case Op::Triangles:
        n += c.count / 3;
        break;
      case Op::Quads:
        n += c.count / 2;  // two triangles each
        break;
      case Op::Lines:
        n += c.count / 2;
        break;
      case Op::Points:
        n += c.count;
        break;
      default:
        break;
    }
  }
  return n;
}

size_t DrawList::table_bytes() const {
  return commands_.capacity() * sizeof(Command) + states_.capacity() * sizeof(PipelineState) +
         clears_.capacity() * sizeof(ClearValues) + vertices_.capacity() * sizeof(Vertex) +
         line_vertices_.capacity() * sizeof(LineVertex);
}

size_t DrawList::memory_bytes() const {
  size_t n = table_bytes();
  for (const auto& t : textures_)
    n += t->u8_texels().size() + (t->f32_texels().size() + size_t(t->width()) * t->height() * t->channels()) * sizeof(float);
  return n;
}

bool DrawList::operator==(const DrawList& o) const {
  const bool same_textures =
      std::equal(textures_.begin(), textures_.end(), o.textures_.begin(), o.textures_.end(),
                 [](const auto& a, const auto& b) { return a == b || *a == *b; });
  return width_ == o.width_ && height_ == o.height_ && commands_ == o.commands_ && states_ == o.states_ &&
         same_textures && clears_ == o.clears_ && vertices_ == o.vertices_ &&
         line_vertices_ == o.line_vertices_;
}

}  // namespace refsplat
