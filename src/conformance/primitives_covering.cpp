#include "conformance/primitives_covering.h"

#include <algorithm>

namespace refsplat::conformance {

std::vector<std::string> primitives_covering(const DrawList& dl, int x, int y, size_t most) {
  std::vector<std::string> out;
  uint32_t state = 0;
  uint64_t n = 0;
  for (size_t ci = 0; ci < dl.commands().size() && out.size() < most; ++ci) {
    const Command& c = dl.commands()[ci];
    if (c.op == Op::SetState) state = c.index;
    const PipelineState& st = dl.states()[state];
    auto check = [&](float x0, float y0, float x1, float y1, const char* kind, uint64_t index) {
      if (x + 1 > x0 && x < x1 && y + 1 > y0 && y < y1 && out.size() < most)
        out.push_back(std::string(kind) + " #" + std::to_string(index) + " (command " + std::to_string(ci) + ", state " +
                      std::to_string(state) + ")");
    };
    if (c.op == Op::Triangles || c.op == Op::Quads) {
      const uint32_t per = c.op == Op::Triangles ? 3 : 4;
      for (uint32_t i = 0; i < c.count; i += per, ++n) {
        float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
        for (uint32_t k = 0; k < per; ++k) {
          const Vertex& v = dl.vertices()[c.index + i + k];
          x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
        }
        check(x0, y0, x1, y1, per == 3 ? "triangle" : "quad", n);
      }
    } else if (c.op == Op::Lines || c.op == Op::Points) {
      const uint32_t per = c.op == Op::Lines ? 2 : 1;
      const float r = 0.5f * (c.op == Op::Lines ? st.line_width : st.point_size) + 1.0f;
      for (uint32_t i = 0; i < c.count; i += per, ++n) {
        const LineVertex& a = dl.line_vertices()[c.index + i];
        const LineVertex& b = dl.line_vertices()[c.index + i + per - 1];
        check(std::min(a.x, b.x) - r, std::min(a.y, b.y) - r, std::max(a.x, b.x) + r, std::max(a.y, b.y) + r,
              per == 2 ? "line" : "point", n);
      }
    }
  }
  return out;
}

}  // namespace refsplat::conformance
