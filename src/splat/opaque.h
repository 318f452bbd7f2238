// Opaque geometry drawn before the splats, with depth writes on, so that
// splats are hidden behind it and blend in front of it (thesis 5.2): planes
// and lit isosurfaces (volume/isosurface.h makes their meshes).
#pragma once

#include <vector>

#include "raster/drawlist.h"
#include "scene/scene.h"
#include "volume/camera.h"
#include "volume/isosurface.h"

namespace refsplat {

// Headlight shading: ambient 0.25 + diffuse 0.75 |n . l|, l towards the eye.
glm::vec3 headlight(const Camera& cam, const glm::vec3& position, const glm::vec3& normal, const glm::vec3& color);

// The opaque state: depth test LESS with depth writes, no blending.
PipelineState opaque_state();

void emit_plane(DrawList& dl, const Camera& cam, const PlaneParams& plane);
void emit_mesh(DrawList& dl, const Camera& cam, const TriangleMesh& mesh, const glm::vec3& color);

}  // namespace refsplat
