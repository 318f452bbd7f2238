// Derived fields: vector magnitude, one component, the gradient of a scalar
// and unit vectors. Missing points stay missing.
#pragma once

#include <string>
#include <vector>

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

// Fields any volume can derive, by name, made on demand: for a vector V,
// V_magnitude and its components V_x, V_y, V_z; for a scalar S, S_gradient
// (a vector) and S_gradient_magnitude.
std::vector<std::string> derivable_names(const Field& f);

// The field `name` of v; when v lacks it but one of its fields derives it
// (above), the derived field is made and added to v first. Throws
// std::invalid_argument naming the fields and the derivable names otherwise.
const Field& field_or_derived(Volume& v, const std::string& name);

}  // namespace refsplat
