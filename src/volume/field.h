// Fields on a grid: named scalar and 3-vector variables, a Volume holding
// several of them, and a time series of volumes sharing one grid.
//
// Missing data is NaN. Values equal to a fill value, and non-finite values
// (Inf), become NaN when a field is added; a point whose value (or any
// vector component) is NaN is never splatted.
#pragma once

#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "volume/grid.h"

namespace refsplat {

enum class FieldKind { Scalar, Vector };

struct Field {
  std::string name;
  FieldKind kind = FieldKind::Scalar;
  std::vector<float> data;  // point_count values, or 3 * point_count (x, y, z interleaved)
  size_t missing = 0;       // points with missing data
  std::string origin;       // where it came from, for refsplat info ("U, V, W" for a file's vector); may be empty
  std::string units;        // as the data file says ("K", "m s-1"); may be empty

  int components() const { return kind == FieldKind::Scalar ? 1 : 3; }
  float scalar(size_t p) const { return data[p]; }
  glm::vec3 vector(size_t p) const { return {data[3 * p], data[3 * p + 1], data[3 * p + 2]}; }
  bool is_missing(size_t p) const {
    if (kind == FieldKind::Scalar) return std::isnan(data[p]);
    return std::isnan(data[3 * p]) || std::isnan(data[3 * p + 1]) || std::isnan(data[3 * p + 2]);
  }
};

class Volume {
 public:
  explicit Volume(Grid grid);
  explicit Volume(std::shared_ptr<const Grid> grid);

  const Grid& grid() const { return *grid_; }
  std::shared_ptr<const Grid> shared_grid() const { return grid_; }

  // Throw std::invalid_argument when the length does not match the grid, the
  // name is empty or already used.
  const Field& add_scalar(std::string name, std::vector<float> data, std::optional<float> fill_value = {});
  const Field& add_vector(std::string name, std::vector<float> xyz, std::optional<float> fill_value = {});
  // Sets a field's description (Field::origin, Field::units); the data stay.
  void describe(const std::string& name, std::string origin, std::string units);
  const Field& add(Field f);

  bool has(const std::string& name) const;
  // Throws std::invalid_argument naming the available fields.
  const Field& field(const std::string& name) const;
  const std::deque<Field>& fields() const { return fields_; }

 private:
  std::shared_ptr<const Grid> grid_;
  std::deque<Field> fields_;  // a deque: references to fields stay valid as fields are added
};

// A sequence of time steps on one grid.
struct TimeSeries {
  std::shared_ptr<const Grid> grid;
  // The z coordinate grows downward (CF: positive = "down", or pressure
  // units): pressure levels, ocean depth. volume/vertical.h draws it upright.
  bool z_positive_down = false;
  // What the reader noticed but did not refuse (components in different
  // units, ...), one sentence each, for the caller to show.
  std::vector<std::string> warnings;
  // CF time: "hours since 1900-01-01 00:00:0.0" and the calendar; empty
  // when the file has none (times are then step numbers).
  std::string time_units, calendar;
  std::vector<double> times;
  std::vector<Volume> steps;
};

// The nodes [lo, hi) of v's grid and the fields' values there, on
// v.grid().window(lo, hi) (Grid::window): a window keeps ids and
// coordinates, so what is drawn from it is what the whole volume draws
// there. Each field's missing count is the window's.
Volume window_of(const Volume& v, std::array<int, 3> lo, std::array<int, 3> hi);

// The minimum and maximum of a scalar field over its non-missing points;
// nullopt when every point is missing.
std::optional<std::pair<float, float>> value_range(const Field& scalar);

// The largest |v| of a vector field's non-missing points (0 when none).
double largest_magnitude(const Field& vectors);

// What a scene takes from a whole field rather than point by point: a
// scalar's value range, a vector's largest magnitude. Both are a minimum or
// a maximum, so the summaries of parts merge into the whole's exactly:
// ranks holding windows of a volume agree on the whole's (docs/clusters.md).
struct FieldSummary {
  FieldKind kind = FieldKind::Scalar;
  std::optional<std::pair<float, float>> range;  // scalars; nullopt while all are missing
  double largest_magnitude = 0;                  // vectors
};
// Over the points [lo, hi) of the field's grid g.
FieldSummary summarize(const Field& f, const Grid& g, std::array<int, 3> lo, std::array<int, 3> hi);
// The summary of both parts' points. Throws std::invalid_argument for kinds that differ.
FieldSummary merged(const FieldSummary& a, const FieldSummary& b);
// Summaries by field name.
using FieldSummaries = std::map<std::string, FieldSummary>;
// The summary of the field named f.name; throws std::logic_error when there
// is none of its kind (the summaries are of another volume).
const FieldSummary& summary_of(const FieldSummaries& s, const Field& f);

}  // namespace refsplat
