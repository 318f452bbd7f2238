#include "splat/opaque.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace refsplat {

namespace {

Vertex lit_vertex(const Camera& cam, const glm::dvec3& p, const glm::vec3& c) {
  const WindowPoint w = cam.to_window(p);
  return Vertex{float(w.x), float(w.y), float(w.z), float(w.q), c.r, c.g, c.b, 1.0f, 0, 0};
}

}  // namespace

PipelineState opaque_state() {
  PipelineState st;
  st.depth_test = true;
  st.depth_func = CompareFunc::Less;
  st.depth_write = true;
  return st;
}

glm::vec3 headlight(const Camera& cam, const glm::vec3& p, const glm::vec3& n, const glm::vec3& color) {
  glm::dvec3 l = cam.projection() == Projection::Orthographic ? -cam.direction() : cam.eye() - glm::dvec3(p);
  const double len = glm::length(l);
  l = len > 0 ? l / len : -cam.direction();
  const float diffuse = float(std::fabs(glm::dot(glm::dvec3(n), l)));
  return glm::clamp(color * (0.25f + 0.75f * diffuse), 0.0f, 1.0f);
}

void emit_plane(DrawList& dl, const Camera& cam, const PlaneParams& plane) {
  glm::dvec3 n = plane.normal;
  const double len = glm::length(n);
  if (!(len > 0)) throw std::invalid_argument("a plane needs a non-zero normal");
  n /= len;
  // Two axes in the plane.
  const glm::dvec3 helper = std::fabs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 a = glm::normalize(glm::cross(n, helper)), b = glm::cross(n, a);
  const double h = 0.5 * plane.size;
  const glm::vec3 c = headlight(cam, glm::vec3(plane.center), glm::vec3(n), plane.color);
  dl.set_state(opaque_state());
  dl.quad(lit_vertex(cam, plane.center - h * a - h * b, c), lit_vertex(cam, plane.center + h * a - h * b, c),
          lit_vertex(cam, plane.center + h * a + h * b, c), lit_vertex(cam, plane.center - h * a + h * b, c));
}

void emit_mesh(DrawList& dl, const Camera& cam, const TriangleMesh& mesh, const glm::vec3& color) {
  dl.set_state(opaque_state());
  std::vector<Vertex> v;
  v.reserve(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    v.push_back(lit_vertex(cam, glm::dvec3(mesh.positions[i]), headlight(cam, mesh.positions[i], mesh.normals[i], color)));
  dl.triangles(v);
}

}  // namespace refsplat
