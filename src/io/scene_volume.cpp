#include "io/scene_volume.h"

#include <stdexcept>

#include "io/volume_file.h"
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

}  // namespace

Volume load_scene_volume(const Scene& s, std::vector<std::string>* warnings) {
  if (s.file.empty())
    return drawn_volume(procedural_volume(s.procedural, s.size, s.time), s.vertical, s.z_scale,
                        s.z_positive_down.value_or(false));
  VolumeReadOptions o = read_options(s);
  o.time_begin = s.time_step;
  o.time_end = s.time_step + 1;
  const TimeSeries series = read_volume_file(s.file, o);
  if (warnings) warnings->insert(warnings->end(), series.warnings.begin(), series.warnings.end());
  return scene_volume_of_step(s, series, 0);
}

TimeSeries load_scene_time_series(const Scene& s) {
  if (s.file.empty()) throw std::runtime_error("a time series needs a scene with a data file");
  return read_volume_file(s.file, read_options(s));
}

Volume scene_volume_of_step(const Scene& s, const TimeSeries& series, size_t step) {
  Volume v(series.grid);
  for (Field f : series.steps.at(step).fields()) {
    if (f.kind == FieldKind::Vector && s.vector_scale != glm::dvec3(1))
      for (size_t i = 0; i < f.data.size(); ++i) f.data[i] = float(double(f.data[i]) * s.vector_scale[int(i % 3)]);
    v.add(std::move(f));
  }
  return drawn_volume(std::move(v), s.vertical, s.z_scale, s.z_positive_down.value_or(series.z_positive_down));
}

}  // namespace refsplat
