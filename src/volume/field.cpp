#include "volume/field.h"

#include <stdexcept>

namespace refsplat {

Volume::Volume(Grid grid) : grid_(std::make_shared<const Grid>(std::move(grid))) {}
Volume::Volume(std::shared_ptr<const Grid> grid) : grid_(std::move(grid)) {
  if (!grid_) throw std::invalid_argument("volume needs a grid");
}

static void normalise_missing(Field& f, std::optional<float> fill) {
  f.missing = 0;
  const int nc = f.components();
  const size_t n = f.data.size() / size_t(nc);
  for (size_t p = 0; p < n; ++p) {
    bool miss = false;
    for (int c = 0; c < nc; ++c) {
      float& v = f.data[p * size_t(nc) + size_t(c)];
      if (!std::isfinite(v) || (fill && v == *fill)) v = std::nanf("");
      miss = miss || std::isnan(v);
    }
    if (miss) {
      for (int c = 0; c < nc; ++c) f.data[p * size_t(nc) + size_t(c)] = std::nanf("");
      ++f.missing;
    }
  }
}

const Field& Volume::add(Field f) {
  if (f.name.empty()) throw std::invalid_argument("a field needs a name");
  if (has(f.name)) throw std::invalid_argument("field '" + f.name + "' already exists");
  const size_t want = grid_->point_count() * size_t(f.components());
  if (f.data.size() != want)
    throw std::invalid_argument("field '" + f.name + "' has " + std::to_string(f.data.size()) + " values, the grid needs " +
                                std::to_string(want));
  fields_.push_back(std::move(f));
  return fields_.back();
}

const Field& Volume::add_scalar(std::string name, std::vector<float> data, std::optional<float> fill_value) {
  Field f{std::move(name), FieldKind::Scalar, std::move(data), 0, {}, {}};
  if (f.data.size() == grid_->point_count()) normalise_missing(f, fill_value);
  return add(std::move(f));
}

const Field& Volume::add_vector(std::string name, std::vector<float> xyz, std::optional<float> fill_value) {
  Field f{std::move(name), FieldKind::Vector, std::move(xyz), 0, {}, {}};
  if (f.data.size() == 3 * grid_->point_count()) normalise_missing(f, fill_value);
  return add(std::move(f));
}

void Volume::describe(const std::string& name, std::string origin, std::string units) {
  for (Field& f : fields_)
    if (f.name == name) {
      f.origin = std::move(origin);
      f.units = std::move(units);
      return;
    }
  field(name);  // throws, naming the fields
}

bool Volume::has(const std::string& name) const {
  for (const Field& f : fields_)
    if (f.name == name) return true;
  return false;
}

const Field& Volume::field(const std::string& name) const {
  for (const Field& f : fields_)
    if (f.name == name) return f;
  std::string names;
  for (const Field& f : fields_) names += (names.empty() ? "" : ", ") + f.name;
  throw std::invalid_argument("no field '" + name + "' (the volume has: " + (names.empty() ? "none" : names) + ")");
}

std::optional<std::pair<float, float>> value_range(const Field& f) {
  if (f.kind != FieldKind::Scalar) throw std::invalid_argument("value_range needs a scalar field, '" + f.name + "' is a vector");
  float lo = 0, hi = 0;
  bool any = false;
  for (float v : f.data) {
    if (std::isnan(v)) continue;
    if (!any) {
      lo = hi = v;
      any = true;
    } else {
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
  }
  if (!any) return std::nullopt;
  return std::make_pair(lo, hi);
}

}  // namespace refsplat
