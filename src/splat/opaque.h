// Opaque geometry drawn before the splats, with depth writes on, so that
// splats are hidden behind it and blend in front of it (thesis 5.2): planes
// and lit isosurfaces.
#pragma once

#include <vector>

#include "raster/drawlist.h"
#include "splat/scene.h"
#include "volume/field.h"

namespace refsplat {

// An isosurface as world-space triangles with per-vertex normals, by
// marching tetrahedra (six per cell, all split along the same diagonal, so
// the surface is watertight). Cells with a missing corner are skipped.
struct TriangleMesh {
  std::vector<glm::vec3> positions;  // three per triangle
  std::vector<glm::vec3> normals;    // unit, pointing towards lower values
};
TriangleMesh isosurface(const Grid& grid, const Field& scalar, float value);

// Headlight shading: ambient 0.25 + diffuse 0.75 |n . l|, l towards the eye.
glm::vec3 headlight(const Camera& cam, const glm::vec3& position, const glm::vec3& normal, const glm::vec3& color);

// The opaque state: depth test LESS with depth writes, no blending.
PipelineState opaque_state();

void emit_plane(DrawList& dl, const Camera& cam, const PlaneSpec& plane);
void emit_mesh(DrawList& dl, const Camera& cam, const TriangleMesh& mesh, const glm::vec3& color);

}  // namespace refsplat
