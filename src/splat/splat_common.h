// What every splat generator shares: the translucent pipeline state, the
// orientation of a splat facing the viewer, and the chunk size the
// generators build their primitives in.
#pragma once

#include <cstddef>

#include <glm/vec3.hpp>

#include "raster/state.h"
#include "volume/camera.h"

namespace refsplat {

// What every splat and bundle is drawn with: depth test LESS without depth
// writes ("test but do not set", thesis 5.2) and over blending.
PipelineState translucent_state();

// The splat's orientation: unit vectors spanning its plane, u towards the
// image's right, v towards its top. Orthographic splats are parallel to the
// image plane; perspective ones face the eye along the ray through `centre`.
void splat_basis(const Camera& camera, const glm::dvec3& centre, glm::dvec3& u, glm::dvec3& v);

// Generators build their primitives in parallel, one part per chunk of this
// many splat points (src/splat/chunk_parts_p.h). The DrawList is the same
// for any chunk size; this one keeps a part of the largest generator (line
// bundles, 25 lines a point) near 10 MB.
constexpr size_t kSplatChunk = 4096;

}  // namespace refsplat
