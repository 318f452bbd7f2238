#include "splat/line_bundles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "splat/chunk_parts_p.h"
#include "splat/splat_common.h"
#include "splat/splat_rng.h"
#include "volume/hsv_p.h"

namespace refsplat {

namespace {

// An orthonormal frame whose third axis is the unit vector w, chosen by a
// fixed rule so that it depends on w alone.
void frame_for(const glm::dvec3& w, glm::dvec3& a, glm::dvec3& b) {
  const glm::dvec3 helper = std::fabs(w.x) < 0.8 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  a = glm::normalize(glm::cross(helper, w));
  b = glm::cross(w, a);
}

glm::vec4 with_alpha(glm::vec3 rgb, float a) { return {rgb, a}; }

// The local bundle of one colour: positions in the unit cube (z along the
// vector) and per-line colours (tail, middle, head), from one RNG.
struct LocalLine {
  glm::dvec3 p;  // position of the middle in [-0.5, 0.5]^3
  glm::vec4 tail, middle, head;
};

std::vector<LocalLine> local_bundle(SplatRng& rng, const LineBundleParams& prm, glm::vec3 base, float alpha) {
  std::vector<LocalLine> out(size_t(prm.lines));
  const glm::vec3 hsv = rgb_to_hsv(base);
  for (LocalLine& l : out) {
    l.p = {rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
    const glm::vec3 j{rng.symmetric() * prm.hsv_jitter.x, rng.symmetric() * prm.hsv_jitter.y,
                      rng.symmetric() * prm.hsv_jitter.z};
    const glm::vec3 c = detail::jitter_hsv(hsv, j);
    const glm::vec3 rgb = detail::hsv_to_rgb(c);
    if (prm.head_and_tail) {
      l.tail = with_alpha(rgb, 0.0f);
      l.middle = with_alpha(rgb, alpha);
      l.head = with_alpha(detail::hsv_to_rgb({c.x, c.y * (1.0f - prm.head_desaturation), c.z}), alpha * prm.head_alpha);
    } else {
      l.tail = l.middle = l.head = with_alpha(rgb, alpha);
    }
  }
  return out;
}

}  // namespace

std::vector<BundleLine> make_bundle(const Grid& grid, const Field& vectors, const SplatPoint& pt,
                                    const LineBundleParams& prm, const BundleColoring& coloring, double vref,
                                    const Camera& light) {
  std::vector<BundleLine> out;
  const size_t p = pt.index;
  if (vectors.is_missing(p)) return out;
  const glm::dvec3 v(vectors.vector(p));
  const double mag = glm::length(v);
  if (!(mag > 0) || mag < prm.min_vec_length || mag > prm.max_vec_length) return out;  // zero vectors have no direction
  const uint64_t id = pt.node_id;
  const double unit = grid.min_spacing();

  // Base colour and opacity.
  glm::vec3 base = prm.base_color;
  if (coloring.scalar != nullptr && coloring.tf != nullptr) {
    if (coloring.scalar->is_missing(p)) return out;
    base = glm::vec3((*coloring.tf)(coloring.scalar->data[p]));
  }
  float alpha = prm.opacity;
  if (prm.trans_scale > 0) alpha *= float(std::min(1.0, prm.trans_scale * mag / vref));

  // The local bundle: per splat, or from the table of quantised colours.
  std::vector<LocalLine> local;
  if (prm.table_size > 0) {
    // Quantise the base colour to one of table_size entries along the
    // colour map (colour-coded) or use entry 0 (homogeneous).
    int entry = 0;
    if (coloring.scalar != nullptr && coloring.tf != nullptr) {
      const float t = (coloring.scalar->data[p] - coloring.tf->lo()) / std::max(1e-30f, coloring.tf->hi() - coloring.tf->lo());
      entry = std::clamp(int(t * float(prm.table_size)), 0, prm.table_size - 1);
      const float centre = coloring.tf->lo() + (float(entry) + 0.5f) / float(prm.table_size) * (coloring.tf->hi() - coloring.tf->lo());
      base = glm::vec3((*coloring.tf)(centre));
    }
    SplatRng trng(prm.seed, uint64_t(entry), RngPurpose::BundleTable);
    local = local_bundle(trng, prm, base, alpha);
  } else {
    SplatRng rng(prm.seed, id, RngPurpose::BundleLines);
    local = local_bundle(rng, prm, base, alpha);
  }

  // Orientation, length, jittered centre.
  const glm::dvec3 w = v / mag;
  glm::dvec3 a, b;
  frame_for(w, a, b);
  const double cube = prm.splat_size * unit;
  const double length = prm.splat_size * prm.vec_scale * mag / vref * unit;
  SplatRng jr(prm.seed, id, RngPurpose::BundleJitter);
  const glm::dvec3 jitter{jr.symmetric() * prm.vec_jitter.x, jr.symmetric() * prm.vec_jitter.y,
                          jr.symmetric() * prm.vec_jitter.z};
  const glm::dvec3 centre = pt.position + jitter * unit;
  float shade = 1.0f;
  if (prm.lighting) {
    // Diffuse light on a line: the best normal's cosine, sqrt(1 - (T.L)^2).
    glm::dvec3 l = light.projection() == Projection::Orthographic ? -light.direction() : light.eye() - centre;
    l = glm::normalize(l);
    const double tl = glm::dot(w, l);
    shade = prm.ambient + prm.diffuse * float(std::sqrt(std::max(0.0, 1.0 - tl * tl)));
  }
  out.reserve(local.size());
  for (const LocalLine& l : local) {
    const glm::dvec3 m = centre + cube * (l.p.x * a + l.p.y * b + l.p.z * w);
    BundleLine bl;
    bl.tail = m - 0.5 * length * w;
    bl.middle = m;
    bl.head = m + 0.5 * length * w;
    auto lit = [&](glm::vec4 c) { return glm::vec4(glm::min(glm::vec3(c) * shade, glm::vec3(1.0f)), c.a); };
    bl.tail_color = lit(l.tail);
    bl.middle_color = lit(l.middle);
    bl.head_color = lit(l.head);
    out.push_back(bl);
  }
  return out;
}

size_t emit_line_bundles(DrawList& dl, const SplatPoints& points, const Field& vectors, const Camera& cam,
                         const LineBundleParams& prm, const BundleColoring& coloring, int threads) {
  if (prm.lines < 1 || prm.lines > 10000) throw std::invalid_argument("line bundles need 1..10000 lines");
  if (!(prm.splat_size > 0) || !(prm.vec_scale >= 0)) throw std::invalid_argument("bundle size and vector scale must be positive");
  const double vref = prm.vec_reference > 0 ? prm.vec_reference : std::max(largest_magnitude(vectors), 1e-30);
  PipelineState st = translucent_state();
  st.line_smooth = prm.smooth;
  st.line_width = prm.line_width;
  dl.set_state(st);
  auto fill = [&](size_t begin, size_t end, LineVertexTable& out) {
    size_t bundles = 0;
    out.reserve((end - begin) * size_t(prm.lines) * (prm.head_and_tail ? 4 : 2));
    for (size_t n = begin; n < end; ++n) {
      const std::vector<BundleLine> lines = make_bundle(points.grid(), vectors, points[n], prm, coloring, vref, cam);
      if (lines.empty()) continue;
      ++bundles;
      auto vert = [](const WindowPoint& w, const glm::vec4& col) {
        return LineVertex{float(w.x), float(w.y), float(w.z), col.r, col.g, col.b, col.a};
      };
      for (const BundleLine& l : lines) {
        const WindowPoint wt = cam.to_window(l.tail), wm = cam.to_window(l.middle), wh = cam.to_window(l.head);
        // Lines reaching behind a perspective eye are dropped whole.
        if (!wt.in_front || !wh.in_front) continue;
        const LineVertex t = vert(wt, l.tail_color), m = vert(wm, l.middle_color), h = vert(wh, l.head_color);
        if (prm.head_and_tail) {
          out.insert(out.end(), {t, m, m, h});
        } else {
          out.insert(out.end(), {t, h});
        }
      }
    }
    return bundles;
  };
  return detail::build_in_chunks<LineVertexTable>(points.size(), threads, fill,
                                                  [&](size_t n) { return dl.append_lines(n); });
}

LineBundleTechnique LineBundleTechnique::prepare(const TechniqueInputs& in, Selection& selection) {
  LineBundleTechnique t;
  t.vectors_ = &scene_vector_field(in);
  selection.require(*t.vectors_);
  t.params_ = in.scene.line_bundles;
  t.params_.seed = in.scene.seed;
  // A scan of the whole field: once per scene, not per frame.
  if (!(t.params_.vec_reference > 0)) t.params_.vec_reference = std::max(whole_largest_magnitude(in, *t.vectors_), 1e-30);
  if (in.scene.color_by_scalar) {
    t.coloring_.scalar = &in.scalar;
    t.coloring_.tf = &in.tf;
  }
  return t;
}

size_t LineBundleTechnique::emit(DrawList& dl, const FrameInputs& f) const {
  return emit_line_bundles(dl, f.points, *vectors_, f.camera, params_, coloring_, f.threads);
}

}  // namespace refsplat
