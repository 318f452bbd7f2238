// Specialised triangle raster routines.
//
// A routine is chosen once per pipeline state (never per pixel) for the
// state classes splatting uses: a texture format and env mode, one of four
// blend setups and a depth mode, no alpha test. It calls the very same inline
// arithmetic as the reference path (fragment_p.h, texture_sample_p.h) with
// the state folded into constants, and hoists what is constant along a row
// or a column:
//  - constant colours (per-splat colour) are evaluated once per triangle;
//  - for screen-aligned textures (s independent of y, t independent of x,
//    no perspective: every splat square of an orthographic view) the LINEAR
//    taps of each column and each row are computed once.
// Both are exact: a plane with dy == 0 evaluates to the same value in every
// row (adding a zero product changes at most the sign of a zero, which no
// later operation can see), so the results equal the reference bit for bit;
// tests/raster_paths_test.cpp checks it on random streams.
#include <array>
#include <utility>

#include "raster/fast_paths_p.h"
#include "raster/fragment_classes_p.h"
#include "raster/texture_sample_p.h"
#include "raster/texture_taps_p.h"
#include "raster/tile_raster_p.h"

namespace refsplat::detail {

namespace {

// The LINEAR taps along one axis for one coordinate value.
struct AxisTaps {
  int raw;       // unwrapped index, for the tap table
  int i0, i1;    // wrapped indices
  float w0, w1;  // 1 - alpha, alpha
};

inline AxisTaps axis_taps(float s, TexWrap wrap, int n) {
  AxisTaps a;
  float alpha;
  linear_axis_raw(s, wrap, n, a.raw, alpha);
  a.i0 = wrap_index(a.raw, wrap, n);
  a.i1 = wrap_index(a.raw + 1, wrap, n);
  a.w1 = alpha;
  a.w0 = 1.0f - alpha;
  return a;
}

template <TexKind TK, BlendKind BK, DepthKind DK>
uint64_t raster_fast(const TriangleSetup& t, const PipelineState& st, const Texture* tex, const TapTable* taps,
                     Framebuffer& fb, const PixelRect& clip) {
  constexpr bool kTextured = TK != TexKind::None;
  // A filter per fragment is the reference's work.
  if (kTextured && t.filter_per_fragment) return raster_triangle_reference(t, st, tex, fb, clip);
  const PixelRect r = intersect(t.box, clip);
  if (r.empty()) return 0;
  const bool perspective = t.color_perspective || t.tex_perspective;
  const bool constant_color = !t.color_perspective && t.color[0].dx == 0 && t.color[0].dy == 0 && t.color[1].dx == 0 &&
                              t.color[1].dy == 0 && t.color[2].dx == 0 && t.color[2].dy == 0 && t.color[3].dx == 0 &&
                              t.color[3].dy == 0;
  float cconst[4];
  for (int k = 0; k < 4; ++k) cconst[k] = clamp01(t.color[k].c);
  const bool linear = kTextured && t.filter == TexFilter::Linear;
  const bool aligned = linear && !t.tex_perspective && t.s.dy == 0 && t.t.dx == 0;
  const SamplerState smp{t.filter, st.wrap_s, st.wrap_t, st.border_color};
  const int width = fb.width();

  // Column taps of an aligned texture, for the columns of this tile.
  std::array<AxisTaps, kMaxTileSize> col;  // a clip rectangle is at most one tile wide
  if (aligned) {
    for (int px = r.x0; px <= r.x1; ++px) {
      const float X = (float(px) + 0.5f) - t.x0;
      col[px - r.x0] = axis_taps(t.s.at(X, 0.0f), st.wrap_s, tex->width());
    }
  }

  uint64_t n = 0;
  for (int py = r.y0; py <= r.y1; ++py) {
    int los[2], his[2];
    const int spans = triangle_row_spans(t, py, r.x0, r.x1, los, his);
    if (spans == 0) continue;
    const float Y = (float(py) + 0.5f) - t.y0;
    AxisTaps row{};
    if (aligned) row = axis_taps(t.t.at(0.0f, Y), st.wrap_t, tex->height());
    for (int sp = 0; sp < spans; ++sp) {
      const int lo = los[sp], hi = his[sp];
      for (int px = lo; px <= hi; ++px) {
        const float X = (float(px) + 0.5f) - t.x0;
        const size_t pixel = size_t(py) * width + px;
        const float z = clamp01(t.z.at(X, Y));
        // The depth test does not depend on the colour: test first, skip the
        // texture work of hidden fragments (the result is the same).
        if (!depth_pass<DK>(fb, pixel, z)) {
          ++n;
          continue;
        }
        float c[4];
        if (constant_color) {
          for (int k = 0; k < 4; ++k) c[k] = cconst[k];
        } else {
          const float w = perspective ? 1.0f / t.q.at(X, Y) : 1.0f;
          for (int k = 0; k < 4; ++k)
            c[k] = clamp01(t.color_perspective ? t.color[k].at(X, Y) * w : t.color[k].at(X, Y));
        }
        if constexpr (kTextured) {
          TexelValue tv;
          if (aligned) {
            const AxisTaps& a = col[px - r.x0];
            const float w00 = a.w0 * row.w0, w10 = a.w1 * row.w0, w01 = a.w0 * row.w1, w11 = a.w1 * row.w1;
            constexpr int nc = channel_count(format_of(TK));
            if (taps != nullptr) {
              const float* e = taps->entry(a.raw, row.raw);
              for (int ch = 0; ch < nc; ++ch)
                tv.v[ch] = w00 * e[ch] + w10 * e[2 * nc + ch] + w01 * e[nc + ch] + w11 * e[3 * nc + ch];
            } else {
              const LinearTaps k{a.i0, a.i1, row.i0, row.i1, w00, w10, w01, w11};
              for (int ch = 0; ch < nc; ++ch) tv.v[ch] = linear_channel(*tex, smp.border, k, ch);
            }
          } else {
            const float w = t.tex_perspective ? 1.0f / t.q.at(X, Y) : 1.0f;
            const float s = t.tex_perspective ? t.s.at(X, Y) * w : t.s.at(X, Y);
            const float tt = t.tex_perspective ? t.t.at(X, Y) * w : t.t.at(X, Y);
            tv = sample(*tex, smp, s, tt);
          }
          texture_env(env_of(TK), format_of(TK), st.env_color, tv, c);
        }
        blend_store<BK>(fb, pixel, c);
        ++n;
      }
    }
  }
  return n;
}

template <size_t... I>
constexpr TriangleKernels make_table(std::index_sequence<I...>) {
  // The scalar kernels read the framebuffer format at run time: both
  // formats of a class share one entry.
  return {&raster_fast<triangle_key_tex(I), triangle_key_blend(I), triangle_key_depth(I)>...};
}

}  // namespace

constinit const TriangleKernels kScalarTriangleKernels = make_table(std::make_index_sequence<kTriangleKeys>{});

}  // namespace refsplat::detail
