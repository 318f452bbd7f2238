// Trilinear interpolation of a field at any point of a grid's box (regular
// or rectilinear). Hair Splats' contour test (thesis 7.3) needs the scalar
// and its gradient at a hair's jittered start, which lies between nodes.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "volume/field.h"
#include "volume/grid.h"

namespace refsplat {

// The value at p; a point outside the nodes' box is moved to its nearest
// point in it (the boundary values extend outward). nullopt when one of the
// eight surrounding nodes with a non-zero weight is missing.
std::optional<double> sample_scalar(const Grid& grid, const Field& scalar, const glm::dvec3& p);
std::optional<glm::dvec3> sample_vector(const Grid& grid, const Field& vectors, const glm::dvec3& p);

}  // namespace refsplat
