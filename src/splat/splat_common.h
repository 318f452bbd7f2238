// What every splat generator shares: the translucent pipeline state, the
// orientation of a splat facing the viewer, and the chunk size the
// generators build their primitives in.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "raster/state.h"
#include "volume/camera.h"
#include "volume/splat_points.h"

namespace refsplat {

// What every splat and bundle is drawn with: depth test LESS without depth
// writes ("test but do not set", thesis 5.2) and over blending.
PipelineState translucent_state();

// The splat's orientation: unit vectors spanning its plane, u towards the
// image's right, v towards its top. Orthographic splats are parallel to the
// image plane; perspective ones face the eye along the ray through `centre`.
void splat_basis(const Camera& camera, const glm::dvec3& centre, glm::dvec3& u, glm::dvec3& v);

// Points [begin, end) and their splat_basis(), into out[0, end - begin):
// the generator takes both from here (a SplatPoint's grid indices cost
// divisions, so it is made once). The basis is a chain of two square roots
// and six divisions; in a loop of its own the chains of many points
// overlap, where inside a generator's long loop body they did not
// (generation on one thread: texture splats 28.2-29.0 -> 22.6-22.9 ms a
// frame, noise splats 40.7-41.1 -> 36.2-36.7 ms; VandS, whose loop goes on
// with another such chain, icon_orientation(), did not move).
struct SplatBasis {
  SplatPoint point;
  glm::dvec3 u, v;
};
void splat_bases(const Camera& camera, const SplatPoints& points, size_t begin, size_t end,
                 std::vector<SplatBasis>& out);
// Points per parallel task of the generators that take their bases so.
constexpr size_t kBasisBlock = 256;

// Generators build their primitives in parallel, one part per chunk of this
// many splat points (src/splat/chunk_parts_p.h). The DrawList is the same
// for any chunk size; this one keeps a part of the largest generator (line
// bundles, 25 lines a point) near 10 MB.
constexpr size_t kSplatChunk = 4096;

}  // namespace refsplat
