// What GL state a DrawList's primitives use, for the manifest: a GPU team
// reads from it which of their pipeline's paths a case exercises.
#include <set>
#include <string>

#include "conformance/suite_cases.h"
#include "raster/texture.h"

namespace refsplat::conformance {
namespace {

std::string num(float v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

std::vector<std::string> gl_state_used(const DrawList& dl) {
  std::set<std::string> used;
  uint32_t state = 0;
  for (const Command& c : dl.commands()) {
    if (c.op == Op::SetState) state = c.index;
    const bool draws = c.op == Op::Triangles || c.op == Op::Quads || c.op == Op::Lines || c.op == Op::Points;
    if (!draws || c.count == 0) continue;
    const PipelineState& st = dl.states()[state];
    const char* prim = c.op == Op::Triangles ? "triangles" : c.op == Op::Quads ? "quads" : c.op == Op::Lines ? "lines" : "points";
    used.insert(prim);
    if (st.blend_enable) used.insert(std::string("blend ") + to_string(st.blend_src) + " " + to_string(st.blend_dst));
    if (st.depth_test)
      used.insert(std::string("depth ") + to_string(st.depth_func) + (st.depth_write ? " write" : " no write"));
    if (st.alpha_test) used.insert(std::string("alpha test ") + to_string(st.alpha_func) + " " + num(st.alpha_ref));
    const bool textured = (c.op == Op::Triangles || c.op == Op::Quads) && st.texture_enable && st.texture != kNoTexture;
    if (textured)
      used.insert(std::string("texture ") + to_string(dl.texture(st.texture).format()) + " " + to_string(st.min_filter) +
                  "/" + to_string(st.mag_filter) + " " + to_string(st.wrap_s) + "/" + to_string(st.wrap_t) + " " +
                  to_string(st.env_mode));
    if (c.op == Op::Lines) used.insert(std::string("lines ") + (st.line_smooth ? "smooth" : "aliased") + " width " + num(st.line_width));
    if (c.op == Op::Points) used.insert("points size " + num(st.point_size));
    if (st.shade_model == ShadeModel::Flat) used.insert("flat shading");
  }
  return {used.begin(), used.end()};
}

}  // namespace refsplat::conformance
