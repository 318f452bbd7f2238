#include "io/scene_volume.h"

#include <stdexcept>

#include "io/volume_file.h"
#include "scene/hair_params.h"
#include "scene/scene_volume_steps.h"
#include "volume/procedural.h"
#include "volume/vertical.h"

namespace refsplat {

namespace {

VolumeReadOptions read_options(const Scene& s) {
  VolumeReadOptions o;
  o.variables = s.file_variables;
  o.vector_components = s.file_vector;
  return o;
}

// The scene's time step, and the next one where it needs it.
VolumeReadOptions step_read_options(const Scene& s) {
  VolumeReadOptions o = read_options(s);
  o.time_begin = s.time_step;
  o.time_end = s.time_step + (scene_needs_next_step(s) ? 2 : 1);
  return o;
}

Volume scaled_step(const Scene& s, const TimeSeries& series, size_t step) {
  Volume v(series.grid);
  for (Field f : series.steps.at(step).fields()) {
    if (f.kind == FieldKind::Vector && s.vector_scale != glm::dvec3(1))
      for (size_t i = 0; i < f.data.size(); ++i) f.data[i] = float(double(f.data[i]) * s.vector_scale[int(i % 3)]);
    v.add(std::move(f));
  }
  return v;
}

// The fields of a step as the scene uses them, before they are drawn:
// scaled vectors, and the next step's beside them where the scene needs it.
Volume step_fields(const Scene& s, const TimeSeries& series, size_t step) {
  Volume v = scaled_step(s, series, step);
  if (scene_needs_next_step(s)) {
    if (step + 1 >= series.steps.size())
      throw std::runtime_error(
          s.file + ": hairs.time_evolving needs the time step after " + std::to_string(s.time_step) +
          " (the file has none: time-evolving hairs show a vector field and its next time step, thesis 7.4)");
    add_next_step(v, scaled_step(s, series, step + 1));
  }
  return v;
}

}  // namespace

Volume load_scene_volume(const Scene& s, std::vector<std::string>* warnings) {
  if (s.file.empty()) return procedural_scene_volume(s);
  const TimeSeries series = read_volume_file(s.file, step_read_options(s));
  if (warnings) warnings->insert(warnings->end(), series.warnings.begin(), series.warnings.end());
  return scene_volume_of_step(s, series, 0);
}

TimeSeries load_scene_time_series(const Scene& s) {
  if (s.file.empty()) throw std::runtime_error("a time series needs a scene with a data file");
  return read_volume_file(s.file, read_options(s));
}

Volume scene_volume_of_step(const Scene& s, const TimeSeries& series, size_t step) {
  return drawn_volume(step_fields(s, series, step), s.vertical, s.z_scale, s.z_positive_down.value_or(series.z_positive_down));
}

SceneVolumeWindows::SceneVolumeWindows(const Scene& s) : scene_(s) {
  if (s.file.empty()) {
    made_ = procedural_scene_volume(s);
    drawn_ = made_->shared_grid();
    const Field& h = made_->field("height");
    heights_ = {h.data.front(), h.data[drawn_->index(0, 0, drawn_->dim(2) - 1)]};
    return;
  }
  VolumeReadOptions o = read_options(s);
  o.grid_only = true;
  const TimeSeries series = read_volume_file(s.file, o);
  const Grid& data = *series.grid;
  heights_ = {float(data.coord(2, 0)), float(data.coord(2, data.dim(2) - 1))};  // as drawn_volume() keeps them
  const bool down = s.z_positive_down.value_or(series.z_positive_down);
  drawn_ = remaps_vertical(s.vertical, s.z_scale, down)
               ? std::make_shared<const Grid>(remap_vertical(data, s.vertical, s.z_scale, down))
               : series.grid;
}

Volume SceneVolumeWindows::window(std::array<int, 3> lo, std::array<int, 3> hi, std::vector<std::string>* warnings) const {
  if (made_) return window_of(*made_, lo, hi);
  VolumeReadOptions o = step_read_options(scene_);
  o.window = VolumeReadOptions::Window{lo, hi};
  const TimeSeries series = read_volume_file(scene_.file, o);
  if (warnings) warnings->insert(warnings->end(), series.warnings.begin(), series.warnings.end());
  return drawn_window(step_fields(scene_, series, 0), *drawn_);
}

}  // namespace refsplat
