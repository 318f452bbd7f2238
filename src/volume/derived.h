// Derived fields: vector magnitude, one component, the gradient of a scalar
// and unit vectors. Missing points stay missing.
#pragma once

#include <string>

#include "volume/field.h"

namespace refsplat {

Field magnitude(const Field& vec, std::string name = "");
Field component(const Field& vec, int c, std::string name = "");
// Central differences inside, one-sided at the borders and next to missing
// neighbours, with the grid's (rectilinear) coordinates; exact for linear
// fields. An axis with one node contributes 0. Missing where the point is
// missing, or where both neighbours along an axis are.
Field gradient(const Grid& grid, const Field& scalar, std::string name = "");
// v / |v|; a zero vector gives (0, 0, 0), never NaN.
Field unit_vectors(const Field& vec, std::string name = "");

}  // namespace refsplat
