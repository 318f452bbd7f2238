// The volume a scene's data section names, loaded: the chosen time step of
// its data file, or its procedural field; then drawn as the scene says
// (volume/vertical.h: the vertical axis, z scale and the "height" field).
// The frame driver is given this volume; it reads no files itself.
#pragma once

#include <array>
#include <memory>
#include <string>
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
// their hyperslabs, docs/clusters.md): its grids first, then windows of it.
struct SceneGrids {
  std::shared_ptr<const Grid> data;   // the data's grid (the file's, or the procedural field's)
  std::shared_ptr<const Grid> drawn;  // as load_scene_volume() draws it (volume/vertical.h)
};
// The grids alone: NetCDF reads no values; the other formats are decoded
// whole, a procedural field is made whole.
SceneGrids load_scene_grids(const Scene& scene);
// The nodes [lo, hi) of load_scene_volume(scene), equal to its window_of()
// bit for bit: NetCDF reads only the window's values (subarrays); the other
// formats are decoded whole and cut; a procedural field is made whole and cut.
Volume load_scene_window(const Scene& scene, const SceneGrids& grids, std::array<int, 3> lo, std::array<int, 3> hi);

}  // namespace refsplat
