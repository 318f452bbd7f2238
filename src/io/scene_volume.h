// The volume a scene's data section names, loaded: the chosen time step of
// its data file, or its procedural field; then drawn as the scene says
// (volume/vertical.h: the vertical axis, z scale and the "height" field).
// The frame driver is given this volume; it reads no files itself.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.h"
#include "volume/field.h"

namespace refsplat {

// Throws std::runtime_error (file errors, naming the file) or
// std::invalid_argument (a bad procedural name or size).
// The reader's warnings (components in different units, ...) are appended
// to `warnings` when given.
Volume load_scene_volume(const Scene& scene, std::vector<std::string>* warnings = nullptr);

// The whole time series of the scene's data file, read once (for a
// time-series animation; its warnings are in the series); each step goes
// through scene_volume_of_step(), which also applies data.vector_scale.
TimeSeries load_scene_time_series(const Scene& scene);
Volume scene_volume_of_step(const Scene& scene, const TimeSeries& series, size_t step);

// A scene's volume for ranks that each hold windows of it (bricks read from
// their hyperslabs, docs/clusters.md): its grid and its first and last
// levels' heights first, without its values, then windows of it.
class SceneVolumeWindows {
 public:
  // Reads the data file's grid alone; a procedural field is made whole
  // here, once, and windows are cut from it. Throws as load_scene_volume().
  explicit SceneVolumeWindows(const Scene& scene);
  // The grid as load_scene_volume() draws it (volume/vertical.h).
  const std::shared_ptr<const Grid>& drawn_grid() const { return drawn_; }
  // Its "height" at the first and last level (the data's own z there).
  std::pair<float, float> heights() const { return heights_; }
  // The nodes [lo, hi) of load_scene_volume(scene), equal to its window_of()
  // bit for bit. Only the window's values are read (NetCDF subarrays,
  // binary rows; text and gzip data are scanned: io/volume_file.h). The
  // reader's warnings are appended to `warnings` when given.
  Volume window(std::array<int, 3> lo, std::array<int, 3> hi, std::vector<std::string>* warnings = nullptr) const;

 private:
  Scene scene_;
  std::shared_ptr<const Grid> drawn_;
  std::pair<float, float> heights_;
  std::optional<Volume> made_;  // a procedural field, whole
};

}  // namespace refsplat
