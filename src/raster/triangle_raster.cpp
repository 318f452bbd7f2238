// The reference triangle raster loop: every fragment goes through the
// generic per-fragment code with the state read at run time.
#include "raster/fragment_p.h"
#include "raster/texture_sample_p.h"
#include "raster/tile_raster_p.h"

namespace refsplat::detail {

uint64_t raster_triangle_reference(const TriangleSetup& t, const PipelineState& st, const Texture* tex, Framebuffer& fb,
                                   const PixelRect& clip) {
  const PixelRect r = intersect(t.box, clip);
  const bool textured = st.texture_enable && tex != nullptr;
  const SamplerState smp{t.filter, st.wrap_s, st.wrap_t, st.border_color};
  uint64_t n = 0;
  for (int py = r.y0; py <= r.y1; ++py) {
    int los[2], his[2];
    const int spans = triangle_row_spans(t, py, r.x0, r.x1, los, his);
    if (spans == 0) continue;
    const float Y = (float(py) + 0.5f) - t.y0;
    for (int sp = 0; sp < spans; ++sp) {
      const int lo = los[sp], hi = his[sp];
      for (int px = lo; px <= hi; ++px) {
        const float X = (float(px) + 0.5f) - t.x0;
        const float z = clamp01(t.z.at(X, Y));
        const float w = (t.color_perspective || t.tex_perspective) ? 1.0f / t.q.at(X, Y) : 1.0f;
        float c[4];
        for (int k = 0; k < 4; ++k) c[k] = clamp01(t.color_perspective ? t.color[k].at(X, Y) * w : t.color[k].at(X, Y));
        if (textured) {
          const float s = t.tex_perspective ? t.s.at(X, Y) * w : t.s.at(X, Y);
          const float tt = t.tex_perspective ? t.t.at(X, Y) * w : t.t.at(X, Y);
          SamplerState fs = smp;
          if (t.filter_per_fragment) fs.filter = fragment_filter(t, st.min_filter, st.mag_filter, tex->width(), tex->height(), s, tt, w);
          texture_env(st.env_mode, tex->format(), st.env_color, sample(*tex, fs, s, tt), c);
        }
        fragment_ops(st, fb, px, py, c, z);
        ++n;
      }
    }
  }
  return n;
}

}  // namespace refsplat::detail
