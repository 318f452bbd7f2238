// The vertical (z) axis of a grid as a scene wants to see it. Atmospheric
// data comes on pressure levels (1000 hPa down to 10 in Debian's nc4uvt.nc)
// whose numbers dwarf degrees of longitude and latitude: drawn as they are,
// the volume is a tall needle. A scene may draw the levels evenly spaced
// (their index), or as -ln(z) (log-pressure, proportional to height in an
// isothermal atmosphere), and scale the result.
#pragma once

#include <string>

#include "volume/field.h"
#include "volume/grid.h"

namespace refsplat {

// Each mode draws up as up (CF 4.3): for an axis whose values grow downward
// (pressure, depth: `positive_down`), larger values are drawn lower.
enum class VerticalAxis {
  Coordinate,  // z as it is; -z for a downward axis
  Index,       // the levels evenly spaced, one unit apart, the topmost highest
  Log,         // -ln(z), log-pressure: needs every coordinate > 0; upright for pressure
};

// "coordinate", "index", "log"; throws std::invalid_argument otherwise.
VerticalAxis parse_vertical_axis(const std::string& s);

// The grid with its z coordinates mapped by `axis` and then multiplied by
// `scale` (> 0); x and y are kept. Regular where the result is. Throws
// std::invalid_argument for Log on a coordinate <= 0 or a scale <= 0.
Grid remap_vertical(const Grid& g, VerticalAxis axis, double scale, bool positive_down = false);

// The volume as drawn: the data's z coordinate kept as the scalar field
// "height" (the altitude of thesis figure 6-6), then the z axis remapped by
// `axis` and `scale` (no copy of the grid when they change nothing).
Volume drawn_volume(Volume data, VerticalAxis axis, double scale, bool positive_down = false);
// Whether drawn_volume() remaps the grid (otherwise it keeps it as it is).
inline bool remaps_vertical(VerticalAxis axis, double scale, bool positive_down) {
  return axis != VerticalAxis::Coordinate || scale != 1 || positive_down;
}

// drawn_volume() of a window (Grid::window) of the data's volume, with
// `drawn` the whole data grid's remap_vertical(): the window's fields on the
// same window of `drawn` (remapping the window alone would round its
// coordinates differently), and their "height".
Volume drawn_window(Volume data_window, const Grid& drawn);

}  // namespace refsplat
