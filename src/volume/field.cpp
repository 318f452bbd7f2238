#include "volume/field.h"

#include <algorithm>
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

Volume window_of(const Volume& v, std::array<int, 3> lo, std::array<int, 3> hi) {
  const Grid& g = v.grid();
  Volume out(g.window(lo, hi));
  const Grid& w = out.grid();
  for (const Field& f : v.fields()) {
    Field c{f.name, f.kind, {}, 0, f.origin, f.units};
    const size_t comps = size_t(f.components()), row = size_t(w.dim(0)) * comps;
    c.data.resize(w.point_count() * comps);
    for (int k = 0; k < w.dim(2); ++k)
      for (int j = 0; j < w.dim(1); ++j) {
        const float* from = f.data.data() + g.index(lo[0], lo[1] + j, lo[2] + k) * comps;
        std::copy(from, from + row, c.data.data() + w.index(0, j, k) * comps);
      }
    if (f.missing != 0)
      for (size_t p = 0; p < w.point_count(); ++p) c.missing += c.is_missing(p);
    out.add(std::move(c));
  }
  return out;
}

double largest_magnitude(const Field& v) {
  if (v.kind != FieldKind::Vector) throw std::invalid_argument("'" + v.name + "' is not a vector field");
  double m = 0;
  for (size_t p = 0; p < v.data.size() / 3; ++p) {
    const glm::vec3 u = v.vector(p);
    const double l = std::sqrt(double(u.x) * u.x + double(u.y) * u.y + double(u.z) * u.z);
    if (l == l) m = std::max(m, l);
  }
  return m;
}

namespace {

std::optional<std::pair<float, float>> merged_range(std::optional<std::pair<float, float>> a,
                                                    const std::optional<std::pair<float, float>>& b) {
  if (!a) return b;
  if (!b) return a;
  // As value_range() compares, so that the parts give the whole's values.
  a->first = b->first < a->first ? b->first : a->first;
  a->second = b->second > a->second ? b->second : a->second;
  return a;
}

}  // namespace

FieldSummary summarize(const Field& f, const Grid& g, std::array<int, 3> lo, std::array<int, 3> hi) {
  FieldSummary s;
  s.kind = f.kind;
  const size_t row = size_t(hi[0] - lo[0]);
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j) {
      const size_t p0 = g.index(lo[0], j, k);
      Field part{f.name, f.kind, {}, 0, {}, {}};
      const size_t c = size_t(f.components());
      part.data.assign(f.data.begin() + ptrdiff_t(p0 * c), f.data.begin() + ptrdiff_t((p0 + row) * c));
      if (f.kind == FieldKind::Scalar)
        s.range = merged_range(s.range, value_range(part));
      else
        s.largest_magnitude = std::max(s.largest_magnitude, largest_magnitude(part));
    }
  return s;
}

const FieldSummary& summary_of(const FieldSummaries& s, const Field& f) {
  const auto it = s.find(f.name);
  if (it == s.end() || it->second.kind != f.kind) throw std::logic_error("no summary of the whole volume's '" + f.name + "'");
  return it->second;
}

FieldSummary merged(const FieldSummary& a, const FieldSummary& b) {
  if (a.kind != b.kind) throw std::invalid_argument("field summaries of a scalar and a vector do not merge");
  FieldSummary m = a;
  m.range = merged_range(a.range, b.range);
  m.largest_magnitude = std::max(a.largest_magnitude, b.largest_magnitude);
  return m;
}

}  // namespace refsplat
