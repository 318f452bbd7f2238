// Exact coverage of a pixel square by a smooth (anti-aliased) line: the area
// of the intersection of the unit pixel square with the line's rectangle
// (width w, centred on the segment, ends perpendicular through the endpoints),
// as GL 1.5 section 3.4.2 defines it.
#pragma once

namespace refsplat {

struct SmoothLineGeometry {
  float x0, y0;  // start point, window coordinates
  float ux, uy;  // unit direction
  float len;     // segment length (> 0)
  float hw;      // half the width
  // A line longer than kPreciseLineLength finds each pixel's distances to
  // its sides and ends in double: in float their error grows with the
  // distance from the start (6e-8 of it), past 1e-5 beyond about 150 pixels.
  bool precise = false;
  double ux_d = 0, uy_d = 0, len_d = 0;
};

constexpr double kPreciseLineLength = 64.0;

// Returns false (and leaves g untouched) for a segment too short to have a
// direction (length below 1e-6 pixels); such a line covers no area.
bool make_smooth_line_geometry(float x0, float y0, float x1, float y1, float width, SmoothLineGeometry& g);

// Coverage of pixel (px, py), the square [px, px+1] x [py, py+1], in [0, 1].
// Interior pixels use the closed form of a slab's area; pixels touched by an
// end of the rectangle are clipped as polygons. Both run in float in
// coordinates local to the pixel; the pixel's offsets from the line's sides
// and ends are found in float for lines up to kPreciseLineLength and in
// double beyond, so the error stays below 1e-5 for any line in a 16,384^2
// image (docs/raster.md).
float smooth_line_coverage(const SmoothLineGeometry& g, int px, int py);

// The colour / depth parameter of the pixel centre, clamped to [0, 1].
float smooth_line_parameter(const SmoothLineGeometry& g, int px, int py);

}  // namespace refsplat
