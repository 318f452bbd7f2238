// The wide tier's triangle set-up: eight triangles at a time, a lane each
// (AVX-512 F, DQ, VL; no FMA).
//
// A texture splat's set-up is a chain of about a dozen double divisions
// (its z, q, s and t planes and its level of detail), and one triangle's
// chain hardly overlapped the next one's: set-up was a ninth of a
// two-thread texture-splat frame. In lanes, eight chains share each
// division.
//
// Every lane performs setup_triangle_body()'s operations on its triangle
// in the same order (setup_body_p.h): the same integer snapping and edge
// functions, the same double products, quotients and roundings to float,
// compares and selects exact. So the set-ups are the scalar copy's bit for
// bit (SetupCopies.TrianglesInLanesAreTheScalarSetUps). Each lane has its
// own state's texture size and filters (a noise-splat DrawList changes
// state at every splat); the lanes share the first lane's shading and
// texturing. The scalar copy takes a lane whose state differs there, and a
// lane with colour planes (corners of different colours under smooth
// shading): splats have one colour.
// As in the other wide files, every header is included before the target
// region opens, and what is inside has internal linkage but the entry.
#include <cstdint>
#include <limits>

#include "raster/setup_functions_p.h"
#include "raster/setup_p.h"
#include "raster/simd_target_p.h"
#include "raster/texture.h"

#if defined(__x86_64__)

#include "raster/avx512_p.h"

REFSPLAT_TARGET_PUSH(REFSPLAT_AVX512_TARGET)

#include "raster/setup_lanes_avx512_p.h"

namespace refsplat::detail {

namespace {

using L = __m512i;  // eight int64

D cvt(F v) { return _mm512_cvtps_pd(v); }
F narrow(D v) { return _mm512_cvtpd_ps(v); }  // as float(double), to nearest
D add(D a, D b) { return _mm512_add_pd(a, b); }
D sub(D a, D b) { return _mm512_sub_pd(a, b); }
D mul(D a, D b) { return _mm512_mul_pd(a, b); }
D div(D a, D b) { return _mm512_div_pd(a, b); }
D sel(M m, D a, D b) { return _mm512_mask_blend_pd(m, b, a); }  // m ? a : b
L sel(M m, L a, L b) { return _mm512_mask_blend_epi64(m, b, a); }
L isub(L a, L b) { return _mm512_sub_epi64(a, b); }
L imul(L a, L b) { return _mm512_mullo_epi64(a, b); }

// snap(): nearbyint(double(v) * kSubpixelOne) as int64 (rounding as the
// current mode, which nearbyint() follows; the value is then integral).
L snap(F v) {
  const D scaled = mul(cvt(v), _mm512_set1_pd(double(kSubpixelOne)));
  return _mm512_cvtpd_epi64(_mm512_roundscale_pd(scaled, _MM_FROUND_CUR_DIRECTION | _MM_FROUND_NO_EXC));
}

// The lanes' planes (make_plane()): relative to corner 0, over the
// lanes' determinants.
struct Planes {
  D ex1, ey1, ex2, ey2, det;
  void make(D a0, D a1, D a2, F& c, F& dx, F& dy) const {
    c = narrow(a0);
    const D d1 = sub(a1, a0), d2 = sub(a2, a0);
    dx = narrow(div(sub(mul(d1, ey2), mul(d2, ey1)), det));
    dy = narrow(div(sub(mul(d2, ex1), mul(d1, ex2)), det));
  }
};

struct Slopes {
  F dx, dy;
};

// centre_range()'s ends: floor_div() by kSubpixelOne, a power of two, is an
// arithmetic shift.
L floor_shift(L v) { return _mm512_srai_epi64(v, kSubpixelBits); }

// The lanes' values, stored lane by lane into their set-ups.
struct LaneValues {
  alignas(64) int64_t ea[3][8], eb[3][8], ec[3][8];
  alignas(32) int box[4][8];
  alignas(32) float x0[8], y0[8];
  alignas(32) float plane[8][3][8];  // z, q, r, g, b, a, s, t: c, dx, dy
};

}  // namespace

unsigned setup_triangles_wide(const TriangleInput* tri, int n, int fb_width, int fb_height, TriangleSetup* const* out) {
  // Lane 0's shading and texturing are the lanes'; a lane whose state
  // differs there goes to the scalar copy.
  const PipelineState& st0 = *tri[0].st;
  const bool flat = st0.shade_model == ShadeModel::Flat;
  const bool textured = st0.texture_enable && tri[0].tex != nullptr;
  // The corners' values by corner and lane; lanes past n repeat lane 0.
  alignas(32) float vx[3][8], vy[3][8], vz[3][8], vq[3][8], vs[3][8], vt[3][8], vc[3][4][8], pc[4][8];
  alignas(64) double tex_w[8], tex_h[8];
  M scalar = 0;
  for (int k = 0; k < 8; ++k) {
    const TriangleInput& in = tri[k < n ? k : 0];
    const TriangleCorners& c = in.corners;
    if ((in.st->shade_model == ShadeModel::Flat) != flat || (in.st->texture_enable && in.tex != nullptr) != textured)
      scalar |= M(1u << k);
    tex_w[k] = textured && in.tex != nullptr ? double(in.tex->width()) : 1.0;
    tex_h[k] = textured && in.tex != nullptr ? double(in.tex->height()) : 1.0;
    for (int i = 0; i < 3; ++i) {
      const Vertex& v = *c.v[i];
      vx[i][k] = v.x, vy[i][k] = v.y, vz[i][k] = v.z, vq[i][k] = v.q, vs[i][k] = v.s, vt[i][k] = v.t;
      vc[i][0][k] = v.r, vc[i][1][k] = v.g, vc[i][2][k] = v.b, vc[i][3][k] = v.a;
    }
    pc[0][k] = c.provoking->r, pc[1][k] = c.provoking->g, pc[2][k] = c.provoking->b, pc[3][k] = c.provoking->a;
  }
  const M lanes = M((1u << n) - 1u);

  // finite_xy(), q in (0, 3e38), a finite z: abs compares, false for NaN.
  M kept = lanes;
  const F abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const F max_coord = _mm256_set1_ps(kMaxCoord), inf = _mm256_set1_ps(std::numeric_limits<float>::infinity());
  F x[3], y[3], q[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = _mm256_load_ps(vx[i]), y[i] = _mm256_load_ps(vy[i]), q[i] = _mm256_load_ps(vq[i]);
    const F z = _mm256_load_ps(vz[i]);
    kept &= _mm256_cmp_ps_mask(_mm256_and_ps(x[i], abs_mask), max_coord, _CMP_LT_OQ);
    kept &= _mm256_cmp_ps_mask(_mm256_and_ps(y[i], abs_mask), max_coord, _CMP_LT_OQ);
    kept &= _mm256_cmp_ps_mask(q[i], _mm256_setzero_ps(), _CMP_GT_OQ);
    kept &= _mm256_cmp_ps_mask(q[i], _mm256_set1_ps(3.0e38f), _CMP_LT_OQ);
    kept &= _mm256_cmp_ps_mask(_mm256_and_ps(z, abs_mask), inf, _CMP_LT_OQ);
  }
  if (!kept) return 0;

  L X[3], Y[3];
  for (int i = 0; i < 3; ++i) X[i] = snap(x[i]), Y[i] = snap(y[i]);
  const L area2 = isub(imul(isub(X[1], X[0]), isub(Y[2], Y[0])), imul(isub(X[2], X[0]), isub(Y[1], Y[0])));
  const L zero = _mm512_setzero_si512();
  kept &= _mm512_cmpneq_epi64_mask(area2, zero);

  // The edges on a counter-clockwise order: corners 1 and 2 swap where the
  // area is negative.
  const M cw = _mm512_cmplt_epi64_mask(area2, zero);
  const L ox[3] = {X[0], sel(cw, X[2], X[1]), sel(cw, X[1], X[2])};
  const L oy[3] = {Y[0], sel(cw, Y[2], Y[1]), sel(cw, Y[1], Y[2])};
  LaneValues lv;
  const L half = _mm512_set1_epi64(kSubpixelOne / 2), one = _mm512_set1_epi64(1);
  for (int e = 0; e < 3; ++e) {
    const L ax = ox[e], ay = oy[e], bx = ox[(e + 1) % 3], by = oy[(e + 1) % 3];
    const L dx = isub(bx, ax), dy = isub(by, ay);
    _mm512_store_si512(lv.ea[e], isub(zero, _mm512_slli_epi64(dy, kSubpixelBits)));
    _mm512_store_si512(lv.eb[e], _mm512_slli_epi64(dx, kSubpixelBits));
    const L ec = isub(imul(dx, isub(half, ay)), imul(dy, isub(half, ax)));
    const M owns = _mm512_cmplt_epi64_mask(dy, zero) |
                   (_mm512_cmpeq_epi64_mask(dy, zero) & _mm512_cmplt_epi64_mask(dx, zero));
    _mm512_store_si512(lv.ec[e], _mm512_mask_sub_epi64(ec, M(~owns), ec, one));
  }

  // The box: centre_range() of the corners' extremes, clipped.
  const L xmin = _mm512_min_epi64(_mm512_min_epi64(X[0], X[1]), X[2]);
  const L xmax = _mm512_max_epi64(_mm512_max_epi64(X[0], X[1]), X[2]);
  const L ymin = _mm512_min_epi64(_mm512_min_epi64(Y[0], Y[1]), Y[2]);
  const L ymax = _mm512_max_epi64(_mm512_max_epi64(Y[0], Y[1]), Y[2]);
  const auto first = [&](L lo) { return isub(zero, floor_shift(isub(zero, isub(lo, half)))); };  // ceil
  const auto last = [&](L hi) { return floor_shift(isub(hi, half)); };
  const __m256i b0 = _mm256_max_epi32(_mm512_cvtepi64_epi32(first(xmin)), _mm256_setzero_si256());
  const __m256i b1 = _mm256_max_epi32(_mm512_cvtepi64_epi32(first(ymin)), _mm256_setzero_si256());
  const __m256i b2 = _mm256_min_epi32(_mm512_cvtepi64_epi32(last(xmax)), _mm256_set1_epi32(fb_width - 1));
  const __m256i b3 = _mm256_min_epi32(_mm512_cvtepi64_epi32(last(ymax)), _mm256_set1_epi32(fb_height - 1));
  kept &= ~(_mm256_cmpgt_epi32_mask(b0, b2) | _mm256_cmpgt_epi32_mask(b1, b3));
  if (!kept) return 0;
  _mm256_store_si256(reinterpret_cast<__m256i*>(lv.box[0]), b0);
  _mm256_store_si256(reinterpret_cast<__m256i*>(lv.box[1]), b1);
  _mm256_store_si256(reinterpret_cast<__m256i*>(lv.box[2]), b2);
  _mm256_store_si256(reinterpret_cast<__m256i*>(lv.box[3]), b3);

  // The snapped corners in pixels, and the planes.
  const D sub_one = _mm512_set1_pd(double(kSubpixelOne));
  D px[3], py[3];
  for (int i = 0; i < 3; ++i) px[i] = div(_mm512_cvtepi64_pd(X[i]), sub_one), py[i] = div(_mm512_cvtepi64_pd(Y[i]), sub_one);
  _mm256_store_ps(lv.x0, narrow(px[0]));
  _mm256_store_ps(lv.y0, narrow(py[0]));
  Planes pl;
  pl.ex1 = sub(px[1], px[0]), pl.ey1 = sub(py[1], py[0]), pl.ex2 = sub(px[2], px[0]), pl.ey2 = sub(py[2], py[0]);
  pl.det = sub(mul(pl.ex1, pl.ey2), mul(pl.ex2, pl.ey1));
  const auto store_plane = [&](int k, F c, F dx, F dy) {
    _mm256_store_ps(lv.plane[k][0], c), _mm256_store_ps(lv.plane[k][1], dx), _mm256_store_ps(lv.plane[k][2], dy);
  };
  const auto constant_plane = [&](int k, F c) { store_plane(k, c, _mm256_setzero_ps(), _mm256_setzero_ps()); };
  const auto plane = [&](int k, D a0, D a1, D a2) {
    F c, dx, dy;
    pl.make(a0, a1, a2, c, dx, dy);
    store_plane(k, c, dx, dy);
    return Slopes{dx, dy};
  };
  plane(0, cvt(_mm256_load_ps(vz[0])), cvt(_mm256_load_ps(vz[1])), cvt(_mm256_load_ps(vz[2])));
  const M perspective = M(~(_mm256_cmp_ps_mask(q[0], q[1], _CMP_EQ_OQ) & _mm256_cmp_ps_mask(q[1], q[2], _CMP_EQ_OQ)));
  const D qd[3] = {cvt(q[0]), cvt(q[1]), cvt(q[2])};
  F qc, qdx, qdy;
  pl.make(qd[0], qd[1], qd[2], qc, qdx, qdy);
  const F one_f = _mm256_set1_ps(1.0f), zero_f = _mm256_setzero_ps();
  qc = _mm256_mask_blend_ps(perspective, one_f, qc);
  qdx = _mm256_mask_blend_ps(perspective, zero_f, qdx);
  qdy = _mm256_mask_blend_ps(perspective, zero_f, qdy);
  store_plane(1, qc, qdx, qdy);

  // Colour: constant planes, of the provoking vertex under flat shading or
  // of corner 0 where the corners agree; other lanes go to the scalar copy.
  for (int k = 0; k < 4; ++k) {
    const F c0 = vertex_color(_mm256_load_ps(vc[0][k]));
    if (!flat) {
      const F c1 = vertex_color(_mm256_load_ps(vc[1][k])), c2 = vertex_color(_mm256_load_ps(vc[2][k]));
      scalar |= M(~(_mm256_cmp_ps_mask(c0, c1, _CMP_EQ_OQ) & _mm256_cmp_ps_mask(c1, c2, _CMP_EQ_OQ)));
    }
    constant_plane(2 + k, flat ? vertex_color(_mm256_load_ps(pc[k])) : c0);
  }
  scalar &= kept;

  // Texture planes and the level of detail (the filter the fragments use).
  M use_min = 0;
  if (textured) {
    const auto attr = [&](const float (*v)[8], int i) {
      const D a = cvt(_mm256_load_ps(v[i]));
      return sel(perspective, mul(a, qd[i]), a);
    };
    const auto [sdx, sdy] = plane(6, attr(vs, 0), attr(vs, 1), attr(vs, 2));
    const auto [tdx, tdy] = plane(7, attr(vt, 0), attr(vt, 1), attr(vt, 2));
    const D s0 = cvt(_mm256_load_ps(vs[0])), t0 = cvt(_mm256_load_ps(vt[0]));
    const D dqx = cvt(qdx), dqy = cvt(qdy);
    const auto deriv = [&](F dsq, D dq, D a) {
      const D d = cvt(dsq);
      return sel(perspective, div(sub(d, mul(a, dq)), qd[0]), d);
    };
    const D tw = _mm512_load_pd(tex_w), th = _mm512_load_pd(tex_h);
    const D dsdx = mul(deriv(sdx, dqx, s0), tw), dsdy = mul(deriv(sdy, dqy, s0), tw);
    const D dtdx = mul(deriv(tdx, dqx, t0), th), dtdy = mul(deriv(tdy, dqy, t0), th);
    const D ra = add(mul(dsdx, dsdx), mul(dtdx, dtdx)), rb = add(mul(dsdy, dsdy), mul(dtdy, dtdy));
    const D rho2 = sel(_mm512_cmp_pd_mask(ra, rb, _CMP_LT_OQ), rb, ra);  // std::max(ra, rb)
    use_min = M(~_mm512_cmp_pd_mask(rho2, _mm512_set1_pd(1.0), _CMP_LE_OQ));
  } else {
    constant_plane(6, zero_f);
    constant_plane(7, zero_f);
  }

  unsigned result = 0;
  for (unsigned m = kept; m; m &= m - 1) {
    const int k = __builtin_ctz(m);
    TriangleSetup& t = *out[k];
    const TriangleInput& in = tri[k];
    if (scalar & (1u << k)) {
      const TriangleCorners& c = in.corners;
      if (kAvx2Setup.triangle(c.v, *c.provoking, *in.st, in.tex, fb_width, fb_height, in.state, t)) result |= 1u << k;
      continue;
    }
    const PipelineState& st = *in.st;
    t.box = {lv.box[0][k], lv.box[1][k], lv.box[2][k], lv.box[3][k]};
    for (int e = 0; e < 3; ++e) t.ea[e] = lv.ea[e][k], t.eb[e] = lv.eb[e][k], t.ec[e] = lv.ec[e][k];
    t.x0 = lv.x0[k];
    t.y0 = lv.y0[k];
    Plane* planes[8] = {&t.z, &t.q, &t.color[0], &t.color[1], &t.color[2], &t.color[3], &t.s, &t.t};
    for (int p = 0; p < 8; ++p) *planes[p] = Plane{lv.plane[p][0][k], lv.plane[p][1][k], lv.plane[p][2][k]};
    const bool persp = (perspective >> k) & 1;
    t.color_perspective = false;
    t.tex_perspective = textured && persp;
    t.filter = textured && ((use_min >> k) & 1) ? st.min_filter : st.mag_filter;
    t.filter_per_fragment = textured && persp && st.min_filter != st.mag_filter;
    t.state = in.state;
    t.paired = false;
    result |= 1u << k;
  }
  return result;
}

}  // namespace refsplat::detail

REFSPLAT_TARGET_POP()

#endif  // __x86_64__
