#include "splat/splat_common.h"

#include <glm/geometric.hpp>

namespace refsplat {

PipelineState translucent_state() {
  PipelineState st;
  st.depth_test = true;
  st.depth_func = CompareFunc::Less;
  st.depth_write = false;  // "test but do not set" (thesis 5.2)
  st.blend_enable = true;
  st.blend_src = BlendFactor::SrcAlpha;
  st.blend_dst = BlendFactor::OneMinusSrcAlpha;
  return st;
}

void splat_basis(const Camera& cam, const glm::dvec3& centre, glm::dvec3& u, glm::dvec3& v) {
  if (cam.projection() == Projection::Orthographic) {
    u = cam.right();
    v = cam.true_up();
    return;
  }
  glm::dvec3 n = centre - cam.eye();
  const double len = glm::length(n);
  n = len > 0 ? n / len : cam.direction();
  glm::dvec3 r = cam.right() - n * glm::dot(n, cam.right());
  const double rl = glm::length(r);
  u = rl > 1e-9 ? r / rl : cam.right();
  v = glm::cross(u, n);
}

void splat_bases(const Camera& cam, const SplatPoints& points, size_t begin, size_t end, std::vector<SplatBasis>& out) {
  out.resize(end - begin);
  for (size_t n = begin; n < end; ++n) {
    SplatBasis& b = out[n - begin];
    b.point = points[n];
    splat_basis(cam, b.point.position, b.u, b.v);
  }
}

}  // namespace refsplat
