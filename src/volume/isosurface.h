// Isosurfaces as world-space triangle meshes, for the opaque geometry drawn
// before the splats (thesis 5.2).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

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

}  // namespace refsplat
