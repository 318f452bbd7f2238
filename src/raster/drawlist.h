// The DrawList: a recorded stream of fixed-function state changes and
// primitives in window coordinates, in submission order. It is the seam of
// refsplat: generators fill it, the rasterizer (or a GL replayer) consumes it.
//
// Commands refer to tables owned by the DrawList (states, textures, clears,
// vertices), so the stream itself stays small and can be written to a file
// as it is (see docs/drawlist-format.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "raster/state.h"
#include "raster/texture.h"
#include "util/bulk_allocator.h"

namespace refsplat {

// A triangle / quad vertex: window x, y (pixels, origin bottom-left), depth z
// in [0, 1], q = 1/w for perspective-correct interpolation, RGBA colour and
// texture coordinates s, t.
struct Vertex {
  float x, y, z, q;
  float r, g, b, a;
  float s, t;
  bool operator==(const Vertex&) const = default;
};

// A line / point vertex: window x, y, depth z, RGBA colour.
struct LineVertex {
  float x, y, z;
  float r, g, b, a;
  bool operator==(const LineVertex&) const = default;
};

// The DrawList's tables (util/bulk_allocator.h: huge pages, parallel fill).
using VertexTable = std::vector<Vertex, BulkAllocator<Vertex>>;
using LineVertexTable = std::vector<LineVertex, BulkAllocator<LineVertex>>;

enum class Op : uint8_t {
  Clear,          // index: into clears()
  SetState,       // index: into states()
  UploadTexture,  // index: texture id (into textures())
  Triangles,      // index: first vertex, count: vertex count (multiple of 3)
  Quads,          // index: first vertex, count: vertex count (multiple of 4)
  Lines,          // index: first line vertex, count: multiple of 2
  Points,         // index: first line vertex, count
};
const char* to_string(Op op);

struct Command {
  Op op;
  uint32_t index;
  uint32_t count;
  bool operator==(const Command&) const = default;
};

struct ClearValues {
  Rgba color{0, 0, 0, 0};
  float depth = 1.0f;
  bool clear_color = true;
  bool clear_depth = true;
  bool operator==(const ClearValues&) const = default;
};

class DrawList {
 public:
  // The initial state (states()[0]) is a default PipelineState, in force
  // before the first SetState command.
  DrawList(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  void clear(const ClearValues& c);
  // Records a state change; does nothing when s equals the current state.
  // Throws std::invalid_argument for a texture id that was not uploaded yet
  // or a factor GL does not allow (SRC_ALPHA_SATURATE as a destination).
  void set_state(const PipelineState& s);
  const PipelineState& state() const { return states_[current_state_]; }
  // Textures are immutable and may be shared: a texture that outlives the
  // DrawList (a technique's table, drawn in every frame) is uploaded by
  // pointer, with no copy of its texels, and its derived tables (the tap
  // tables of the fast paths) are built once for all the frames.
  uint32_t upload_texture(std::shared_ptr<const Texture> t);
  uint32_t upload_texture(Texture t);

  // Bulk appends. Consecutive primitives of one kind share one command.
  void triangles(std::span<const Vertex> v);
  void quads(std::span<const Vertex> v);
  void lines(std::span<const LineVertex> v);
  void points(std::span<const LineVertex> v);
  void quad(const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d);
  // Room for this many more vertices, states and commands, so that large
  // appends (a state a splat, in some techniques) do not reallocate (and
  // copy) the tables repeatedly.
  void reserve_more(size_t vertices, size_t line_vertices, size_t states = 0, size_t commands = 0);
  void line(const LineVertex& a, const LineVertex& b);
  // Appends `count` (even) line vertices as lines and returns them for the
  // caller to fill, in parallel if it likes, before the DrawList is used:
  // until then their contents are undefined.
  std::span<LineVertex> append_lines(size_t count);
  // The same for triangles (count a multiple of 3) and quads (of 4).
  std::span<Vertex> append_triangles(size_t count);
  std::span<Vertex> append_quads(size_t count);

  const std::vector<Command>& commands() const { return commands_; }
  const std::vector<PipelineState, BulkAllocator<PipelineState>>& states() const { return states_; }
  const std::vector<std::shared_ptr<const Texture>>& textures() const { return textures_; }
  const Texture& texture(uint32_t id) const { return *textures_[id]; }
  const std::vector<ClearValues>& clears() const { return clears_; }
  const VertexTable& vertices() const { return vertices_; }
  const LineVertexTable& line_vertices() const { return line_vertices_; }

  // Bytes the DrawList holds (its tables as allocated; shared textures
  // count in full).
  size_t memory_bytes() const;
  // The bytes of its own tables alone (commands, states, clears, vertices):
  // what grows with the primitives.
  size_t table_bytes() const;

  // Primitives as GL and the rasterizer count them (RasterStats::primitives):
  // triangles, with a quad as its two triangles, lines and points.
  uint64_t primitive_count() const;

  bool operator==(const DrawList& o) const;

  // For readers: append raw table entries and commands, validated as they
  // come. Throws std::invalid_argument on anything inconsistent.
  void append_command(const Command& c);
  uint32_t add_state_entry(const PipelineState& s);
  uint32_t add_clear_entry(const ClearValues& c);
  uint32_t add_texture_entry(std::shared_ptr<const Texture> t);
  VertexTable& mutable_vertices() { return vertices_; }
  // For renderers that draw one DrawList twice with other blending (the
  // layers of src/cluster/bricks.h): the states, to change in place.
  std::vector<PipelineState, BulkAllocator<PipelineState>>& mutable_states() { return states_; }
  LineVertexTable& mutable_line_vertices() { return line_vertices_; }

 private:
  void append_primitives(Op op, uint32_t first, uint32_t count);
  void validate_state(const PipelineState& s) const;

  int width_, height_;
  std::vector<Command> commands_;
  std::vector<PipelineState, BulkAllocator<PipelineState>> states_;  // one per splat in some techniques
  std::vector<std::shared_ptr<const Texture>> textures_;
  std::vector<ClearValues> clears_;
  VertexTable vertices_;
  LineVertexTable line_vertices_;
  uint32_t current_state_ = 0;
  uint32_t uploaded_textures_ = 0;  // textures whose UploadTexture command was seen
};

}  // namespace refsplat
