// Per-tile raster entry points (private header). Each draws the part of one
// set-up primitive that falls inside `clip` and returns the number of
// fragments that reached the per-fragment operations.
#pragma once

#include "raster/framebuffer.h"
#include "raster/setup_p.h"

namespace refsplat::detail {

uint64_t raster_triangle_reference(const TriangleSetup& t, const PipelineState& st, const Texture* tex,
                                   Framebuffer& fb, const PixelRect& clip);
uint64_t raster_line(const LineSetup& l, const PipelineState& st, Framebuffer& fb, const PixelRect& clip);
uint64_t raster_point(const PointSetup& p, const PipelineState& st, Framebuffer& fb, const PixelRect& clip);

struct TapTable;

// A line raster routine specialised for one class of states
// (fast_paths_p.h chooses them).
using LineRasterFn = uint64_t (*)(const LineSetup&, const PipelineState&, Framebuffer&, const PixelRect&);
// Lines lines[0..count), drawn in that order: the same bits as drawing them
// one by one. A kernel given several short lines at once can fill its lanes
// with the pixels of more than one. The lines' states may differ, but the
// kernel was chosen for each of them (StateKernels::lines), so they share
// the class it is specialised for, which is all it reads of a state; the
// state passed is the first line's.
using LineBatchFn = uint64_t (*)(const LineSetup* const* lines, int count, const PipelineState&, Framebuffer&,
                                 const PixelRect&);

// A triangle raster routine specialised for one class of states. taps is the
// bilinear tap table of the bound texture under the state's wrap modes and
// border colour, or nullptr when none was built.
using TriangleRasterFn = uint64_t (*)(const TriangleSetup&, const PipelineState&, const Texture*, const TapTable*,
                                      Framebuffer&, const PixelRect&);

// The two triangles of a quad, drawn together with each pixel's own
// triangle's planes: the same pixels and bits as drawing a, then b.
using QuadRasterFn = uint64_t (*)(const TriangleSetup& a, const TriangleSetup& b, const PipelineState&, const Texture*,
                                  const TapTable*, Framebuffer&, const PixelRect&);

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return {a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0, a.x1 < b.x1 ? a.x1 : b.x1, a.y1 < b.y1 ? a.y1 : b.y1};
}
inline PixelRect bounding(const PixelRect& a, const PixelRect& b) {
  return {a.x0 < b.x0 ? a.x0 : b.x0, a.y0 < b.y0 ? a.y0 : b.y0, a.x1 > b.x1 ? a.x1 : b.x1, a.y1 > b.y1 ? a.y1 : b.y1};
}

}  // namespace refsplat::detail
