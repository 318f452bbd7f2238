#include "volume/derived.h"

#include <cmath>
#include <stdexcept>

namespace refsplat {

namespace {

void need(const Field& f, FieldKind k, const char* what) {
  if (f.kind != k)
    throw std::invalid_argument(std::string(what) + " needs a " + (k == FieldKind::Scalar ? "scalar" : "vector") +
                                " field, '" + f.name + "' is not one");
}

}  // namespace

Field magnitude(const Field& v, std::string name) {
  need(v, FieldKind::Vector, "magnitude");
  Field out{name.empty() ? v.name + "_magnitude" : std::move(name), FieldKind::Scalar, {}, v.missing,
            "magnitude of " + v.name, v.units};
  const size_t n = v.data.size() / 3;
  out.data.resize(n);
  for (size_t p = 0; p < n; ++p) {
    const double x = v.data[3 * p], y = v.data[3 * p + 1], z = v.data[3 * p + 2];
    out.data[p] = float(std::sqrt(x * x + y * y + z * z));  // NaN stays NaN
  }
  return out;
}

Field component(const Field& v, int c, std::string name) {
  need(v, FieldKind::Vector, "component");
  if (c < 0 || c > 2) throw std::invalid_argument("component index must be 0, 1 or 2");
  Field out{name.empty() ? v.name + "_" + "xyz"[c] : std::move(name), FieldKind::Scalar, {}, v.missing,
            std::string("component ") + "xyz"[c] + " of " + v.name, v.units};
  const size_t n = v.data.size() / 3;
  out.data.resize(n);
  for (size_t p = 0; p < n; ++p) out.data[p] = v.data[3 * p + size_t(c)];
  return out;
}

Field gradient(const Grid& g, const Field& f, std::string name) {
  need(f, FieldKind::Scalar, "gradient");
  if (f.data.size() != g.point_count()) throw std::invalid_argument("gradient: field and grid sizes differ");
  Field out{name.empty() ? f.name + "_gradient" : std::move(name), FieldKind::Vector, {}, 0, "gradient of " + f.name, {}};
  out.data.assign(3 * f.data.size(), 0.0f);
  const auto& d = g.dims();
  const size_t stride[3] = {1, size_t(d[0]), size_t(d[0]) * size_t(d[1])};
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const size_t p = g.index(i, j, k);
        float* o = &out.data[3 * p];
        if (std::isnan(f.data[p])) {
          o[0] = o[1] = o[2] = std::nanf("");
          ++out.missing;
          continue;
        }
        const int idx[3] = {i, j, k};
        bool known = true;
        for (int a = 0; a < 3; ++a) {
          const int n = idx[a], m = d[a];
          // Neighbours; a periodic axis wraps (a global longitude's seam).
          const bool wraps = g.period(a) > 0;
          const size_t lo = n > 0 ? p - stride[a] : p + size_t(m - 1) * stride[a];
          const size_t hi = n < m - 1 ? p + stride[a] : p - size_t(m - 1) * stride[a];
          const bool has_lo = (n > 0 || wraps) && !std::isnan(f.data[lo]);
          const bool has_hi = (n < m - 1 || wraps) && !std::isnan(f.data[hi]);
          const double v = f.data[p];
          double grad = 0;
          if (has_lo && has_hi)
            grad = (double(f.data[hi]) - double(f.data[lo])) / (g.coord_after(a, n) - g.coord_before(a, n));
          else if (has_hi)
            grad = (double(f.data[hi]) - v) / (g.coord_after(a, n) - g.coord(a, n));
          else if (has_lo)
            grad = (v - double(f.data[lo])) / (g.coord(a, n) - g.coord_before(a, n));
          else if (m > 1)
            known = false;  // both neighbours missing: the derivative is unknown
          o[a] = float(grad);
        }
        if (!known) {
          o[0] = o[1] = o[2] = std::nanf("");
          ++out.missing;
        }
      }
  return out;
}

Field unit_vectors(const Field& v, std::string name) {
  need(v, FieldKind::Vector, "unit_vectors");
  Field out{name.empty() ? v.name + "_unit" : std::move(name), FieldKind::Vector, v.data, v.missing,
            "unit vectors of " + v.name, "1"};
  const size_t n = v.data.size() / 3;
  for (size_t p = 0; p < n; ++p) {
    float* o = &out.data[3 * p];
    const double len = std::sqrt(double(o[0]) * o[0] + double(o[1]) * o[1] + double(o[2]) * o[2]);
    if (std::isnan(len)) continue;
    if (len == 0) {
      o[0] = o[1] = o[2] = 0.0f;
      continue;
    }
    for (int c = 0; c < 3; ++c) o[c] = float(o[c] / len);
  }
  return out;
}

std::vector<std::string> derivable_names(const Field& f) {
  if (f.kind == FieldKind::Vector) return {f.name + "_magnitude", f.name + "_x", f.name + "_y", f.name + "_z"};
  return {f.name + "_gradient", f.name + "_gradient_magnitude"};
}

const Field& field_or_derived(Volume& v, const std::string& name) {
  if (v.has(name)) return v.field(name);
  auto from = [&](const std::string& suffix) -> const Field* {
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return nullptr;
    const std::string base = name.substr(0, name.size() - suffix.size());
    return v.has(base) ? &v.field(base) : nullptr;
  };
  // Longest suffix first: S_gradient_magnitude is not (S_gradient)_magnitude
  // unless S_gradient exists already.
  if (const Field* s = from("_gradient_magnitude"); s && s->kind == FieldKind::Scalar)
    return v.add(magnitude(gradient(v.grid(), *s), name));
  if (const Field* s = from("_gradient"); s && s->kind == FieldKind::Scalar) return v.add(gradient(v.grid(), *s, name));
  if (const Field* f = from("_magnitude"); f && f->kind == FieldKind::Vector) return v.add(magnitude(*f, name));
  for (int c = 0; c < 3; ++c)
    if (const Field* f = from(std::string("_") + "xyz"[c]); f && f->kind == FieldKind::Vector)
      return v.add(component(*f, c, name));
  std::string names, derived;
  for (const Field& f : v.fields()) {
    names += (names.empty() ? "" : ", ") + f.name;
    for (const std::string& d : derivable_names(f)) derived += (derived.empty() ? "" : ", ") + d;
  }
  throw std::invalid_argument("no field '" + name + "' (the volume has: " + (names.empty() ? "none" : names) +
                              "); it derives: " + (derived.empty() ? "none" : derived));
}

}  // namespace refsplat
