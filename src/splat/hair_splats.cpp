#include "splat/hair_splats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <glm/geometric.hpp>

#include "scene/hair_params.h"
#include "splat/chunk_parts_p.h"
#include "splat/splat_common.h"
#include "splat/splat_rng.h"
#include "volume/hsv_p.h"
#include "volume/sample.h"

namespace refsplat {

glm::vec3 blend_hair_hsv(glm::vec3 root, glm::vec3 head, glm::vec3 splat, float rb, float vb, float sb,
                         glm::vec3 jitter) {
  const glm::vec3 sum = root * rb + head * vb + splat * sb + jitter;
  return {sum.x - std::floor(sum.x), std::clamp(sum.y, 0.0f, 1.0f), std::clamp(sum.z, 0.0f, 1.0f)};
}

glm::vec3 blend_hair_rgb(glm::vec3 root, glm::vec3 head, glm::vec3 splat_hsv, float rb, float vb, float sb,
                         glm::vec3 jitter) {
  const glm::vec3 splat = detail::hsv_to_rgb(detail::jitter_hsv(splat_hsv, jitter));
  return glm::clamp(root * rb + head * vb + splat * sb, glm::vec3(0.0f), glm::vec3(1.0f));
}

std::vector<glm::dvec3> hair_directions(const HairParams& p, glm::dvec3 normal, glm::dvec3 vector) {
  const double ln = glm::length(normal), lv = glm::length(vector);
  if (!(ln > 0) || !(lv > 0)) return {};
  const glm::dvec3 n = normal / ln, v = vector / lv;
  std::vector<glm::dvec3> out;
  out.reserve(size_t(p.segments));
  for (int s = 0; s < p.segments; ++s) {
    const double pn = p.percent_norm[size_t(s)];
    const glm::dvec3 d = pn * n + (1.0 - pn) * v;
    // Renormalised, so that a segment is Stiffness splat sizes long however
    // far the two directions are apart (opposite ones at 1/2 give zero).
    const double l = glm::length(d);
    out.push_back(l > 0 ? d / l : glm::dvec3(0));
  }
  return out;
}

namespace {

// Calls hair(vertices, colors) for each drawn hair of the point, with
// segments + 1 entries each; returns how many were drawn. The random
// numbers of hair h are draws 6h..6h+5 of the point's stream whether or not
// earlier hairs were drawn, so a hair never depends on another.
// grid_unit is grid.min_spacing(), found once by the caller.
template <class Sink>
int for_each_hair(const Grid& grid, double grid_unit, const HairFields& f, const SplatPoint& pt, const HairParams& p,
                  std::vector<glm::dvec3>& verts, std::vector<glm::vec4>& colors, Sink&& hair) {
  const size_t idx = pt.index;
  if (f.normal->is_missing(idx) || f.vector->is_missing(idx) || f.scalar->is_missing(idx)) return 0;
  const glm::dvec3 normal = glm::dvec3(f.normal->vector(idx)) * (p.flip_normal ? -1.0 : 1.0);
  const std::vector<glm::dvec3> dirs = hair_directions(p, normal, glm::dvec3(f.vector->vector(idx)));
  if (dirs.empty()) return 0;
  const double unit = p.splat_size * grid_unit;
  const glm::vec3 splat_hsv = rgb_to_hsv(glm::vec3((*f.tf)(f.scalar->data[idx])));
  const size_t nv = size_t(p.segments) + 1;
  verts.resize(nv);
  colors.resize(nv);
  SplatRng rng(p.seed, pt.node_id, RngPurpose::Hairs);
  int drawn = 0;
  for (int h = 0; h < p.count; ++h) {
    const glm::dvec3 r{rng.symmetric(), rng.symmetric(), rng.symmetric()};
    const glm::vec3 j{rng.symmetric(), rng.symmetric(), rng.symmetric()};
    const glm::dvec3 start = pt.position + unit * (p.jitter * r);
    glm::dvec3 root = start;
    if (p.contour) {
      // The first-order distance of the start to the contour (7.3), with f
      // and grad f interpolated there.
      const auto fs = sample_scalar(grid, *f.scalar, start);
      const auto gs = sample_vector(grid, *f.gradient, start);
      if (!fs || !gs) continue;
      const double gm = glm::length(*gs), off = *fs - *p.contour;
      if (!(gm > 0)) {
        if (off != 0) continue;
      } else {
        const double dist = off / gm;
        if (!(std::fabs(dist) < p.width * grid_unit)) continue;
        root = start - p.push * dist * (*gs / gm);
      }
    }
    verts[0] = root;
    for (size_t s = 0; s + 1 < nv; ++s) verts[s + 1] = verts[s] + (p.stiffness[s] * unit) * dirs[s];
    for (size_t v = 0; v < nv; ++v) {
      const glm::vec3 jit = p.hsv_jitter[v] * j;
      const glm::vec3 rgb =
          p.color_space == HairColorSpace::Hsv
              ? detail::hsv_to_rgb(blend_hair_hsv(p.root_color, p.vector_color, splat_hsv, p.root_blend[v],
                                                  p.vec_blend[v], p.splat_blend[v], jit))
              : blend_hair_rgb(p.root_color, p.vector_color, splat_hsv, p.root_blend[v], p.vec_blend[v],
                               p.splat_blend[v], jit);
      colors[v] = glm::vec4(rgb, p.opacity[v]);
    }
    hair(verts, colors);
    ++drawn;
  }
  return drawn;
}

}  // namespace

std::vector<Hair> make_hairs(const Grid& grid, const HairFields& f, const SplatPoint& pt, const HairParams& p) {
  std::vector<Hair> out;
  std::vector<glm::dvec3> verts;
  std::vector<glm::vec4> colors;
  for_each_hair(grid, grid.min_spacing(), f, pt, p, verts, colors,
                [&](const std::vector<glm::dvec3>& v, const std::vector<glm::vec4>& c) { out.push_back(Hair{v, c}); });
  return out;
}

HairSplatTechnique HairSplatTechnique::prepare(const TechniqueInputs& in, Selection& selection) {
  const Scene& s = in.scene;
  HairSplatTechnique t;
  t.params_ = with_hair_defaults(s.hairs);
  t.params_.seed = s.seed;
  check_hair_params(t.params_);
  auto vector_field = [&](const std::string& name, const char* key) -> const Field& {
    if (!in.volume.has(name))
      throw std::invalid_argument(std::string("hairs.") + key + ": the volume has no field '" + name + "'");
    const Field& f = in.volume.field(name);
    if (f.kind != FieldKind::Vector)
      throw std::invalid_argument(std::string("hairs.") + key + ": '" + name + "' is not a vector field");
    return f;
  };
  t.fields_.normal = &vector_field(hair_normal_field(s, s.vector), "normal");
  t.fields_.vector = &vector_field(hair_vector_field(s, s.vector), "vector");
  t.fields_.scalar = &in.scalar;
  t.fields_.tf = &in.tf;
  selection.require(*t.fields_.normal).require(*t.fields_.vector);
  if (t.params_.contour) {
    t.fields_.gradient = &vector_field(in.scene.scalar + "_gradient", "contour");
    // Which points have a hair in the band: the test at every point, once.
    const Grid& g = in.volume.grid();
    auto keep = std::make_shared<std::vector<uint8_t>>(g.point_count(), 0);
    const double unit = g.min_spacing();
    tbb::task_arena arena(resolve_threads(s.threads));
    arena.execute([&] {
      tbb::parallel_for(size_t(0), (g.point_count() + kSplatChunk - 1) / kSplatChunk, [&](size_t c) {
        std::vector<glm::dvec3> verts;
        std::vector<glm::vec4> colors;
        const size_t end = std::min(g.point_count(), (c + 1) * kSplatChunk);
        for (size_t n = c * kSplatChunk; n < end; ++n)
          (*keep)[n] = for_each_hair(g, unit, t.fields_, SplatPoint::at(g, uint32_t(n)), t.params_, verts, colors,
                                     [](const auto&, const auto&) {}) > 0;
      });
    });
    selection.point_mask(std::move(keep));
  }
  return t;
}

size_t HairSplatTechnique::emit(DrawList& dl, const FrameInputs& f) const {
  PipelineState st = translucent_state();
  st.line_smooth = params_.smooth;
  st.line_width = params_.line_width;
  dl.set_state(st);
  const Grid& grid = f.points.grid();
  const double unit = grid.min_spacing();
  auto fill = [&](size_t begin, size_t end, LineVertexTable& out) {
    std::vector<glm::dvec3> verts;
    std::vector<glm::vec4> colors;
    std::vector<WindowPoint> win;
    size_t splats = 0;
    out.reserve((end - begin) * size_t(params_.count) * size_t(params_.segments) * 2);
    for (size_t n = begin; n < end; ++n) {
      const int drawn = for_each_hair(grid, unit, fields_, f.points[n], params_, verts, colors,
                                      [&](const std::vector<glm::dvec3>& v, const std::vector<glm::vec4>& c) {
                                        win.resize(v.size());
                                        for (size_t k = 0; k < v.size(); ++k) win[k] = f.camera.to_window(v[k]);
                                        auto vert = [&](size_t k) {
                                          return LineVertex{float(win[k].x), float(win[k].y), float(win[k].z),
                                                            c[k].r,          c[k].g,          c[k].b,
                                                            c[k].a};
                                        };
                                        for (size_t k = 0; k + 1 < v.size(); ++k) {
                                          // A segment reaching behind a perspective eye is dropped.
                                          if (!win[k].in_front || !win[k + 1].in_front) continue;
                                          out.push_back(vert(k));
                                          out.push_back(vert(k + 1));
                                        }
                                      });
      if (drawn > 0) ++splats;
    }
    return splats;
  };
  return detail::build_in_chunks<LineVertexTable>(f.points.size(), f.threads, fill,
                                                  [&](size_t n) { return dl.append_lines(n); });
}

}  // namespace refsplat
