#include "splat/textured_splats.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "splat/line_bundles.h"
#include "splat/splat_common.h"
#include "splat/splat_rng.h"
#include "util/bulk_allocator.h"
#include "util/pinned_math.h"
#include "util/threads.h"

namespace refsplat {

int icon_phase(uint64_t node_id, int frame, double speed, int phases, int loop, uint64_t seed) {
  SplatRng rng(seed, node_id, RngPurpose::IconPhase);
  const int start = std::min(phases - 1, int(rng.uniform() * float(phases)));
  // Whole cycles per loop, so that frame `loop` equals frame 0.
  const int64_t cycles = std::llround(speed * loop);
  const int64_t advance = (int64_t(phases) * int64_t(frame) * cycles) / int64_t(loop);
  return int((int64_t(start) + advance) % phases);
}

IconOrientation icon_orientation(const Camera& cam, const glm::dvec3& c, const glm::dvec3& us, const glm::dvec3& vs,
                                 const glm::dvec3& v, double unit, int foreshortening) {
  const glm::dvec3 normal = glm::cross(us, vs);
  const double pu = glm::dot(v, us), pv = glm::dot(v, vs), pn = glm::dot(v, normal);
  const double in_plane = std::sqrt(pu * pu + pv * pv);
  // The rotation about the normal that makes +u follow the vector on
  // screen. In orthographic views that is the projected angle in the
  // splat's plane; in perspective the splat's plane is tilted against
  // the image plane, so solve in screen space: write the vector's screen
  // direction in the screen images of the splat's axes.
  double theta = pm::atan2d(pv, pu);
  if (cam.projection() == Projection::Perspective) {
    const double mag = glm::length(v);
    const double eps = 1e-3 * unit;
    const WindowPoint w0 = cam.to_window(c), wu = cam.to_window(c + eps * us), wv = cam.to_window(c + eps * vs);
    const WindowPoint wd = cam.to_window(c + (eps / mag) * v);
    const double ux = wu.x - w0.x, uy = wu.y - w0.y, vx = wv.x - w0.x, vy = wv.y - w0.y;
    const double dx = wd.x - w0.x, dy = wd.y - w0.y;
    const double det = ux * vy - uy * vx;
    if (std::fabs(det) > 0 && (dx != 0 || dy != 0)) {
      const double alpha = (dx * vy - dy * vx) / det, beta = (ux * dy - uy * dx) / det;
      theta = pm::atan2d(beta, alpha);
    }
  }
  const int row = int(std::lround(in_plane / std::sqrt(in_plane * in_plane + pn * pn) * (foreshortening - 1)));
  return {theta, row};
}

namespace {

struct SplatRecord {
  bool drawn = false;
  uint32_t texture;
  Rgba env;
  Vertex v[4];
};

}  // namespace

size_t emit_textured_splats(DrawList& dl, const SplatPoints& points, const Field& vectors, const Camera& cam,
                            const TexturedSplatParams& prm, const TexturedColoring& col, const IconTable& table,
                            const std::vector<uint32_t>& ids, int frame, int threads) {
  const IconTableParams& spec = table.spec();
  if (ids.size() != size_t(spec.foreshortening) * size_t(spec.phases))
    throw std::invalid_argument("textured splats need the ids of every table texture");
  if (prm.loop_length < 1 || prm.loop_length % 16 != 0) throw std::invalid_argument("the loop length must be a multiple of 16");
  if (!(prm.splat_size > 0)) throw std::invalid_argument("splat size must be positive");
  const double vref = prm.vec_reference > 0 ? prm.vec_reference : std::max(largest_magnitude(vectors), 1e-30);
  const double unit = points.grid().min_spacing();
  PipelineState base = translucent_state();
  base.texture_enable = true;
  base.env_mode = prm.technique == TexturedTechnique::Vectors ? TexEnvMode::Modulate : TexEnvMode::Blend;
  base.min_filter = base.mag_filter = TexFilter::Linear;
  base.wrap_s = base.wrap_t = TexWrap::ClampToEdge;

  std::vector<SplatRecord, BulkAllocator<SplatRecord>> rec(points.size());
  tbb::task_arena arena(resolve_threads(threads));
  arena.execute([&] {
    tbb::parallel_for(size_t(0), points.size(), [&](size_t n) {
      const SplatPoint sp = points[n];
      const uint32_t p = sp.index;
      if (vectors.is_missing(p)) return;
      const glm::dvec3 v(vectors.vector(p));
      const double mag = glm::length(v);
      if (!(mag > 0)) return;  // a zero vector has no direction to draw
      const glm::dvec3 c = sp.position;
      if (!cam.in_front(c)) return;
      glm::dvec3 us, vs;
      splat_basis(cam, c, us, vs);
      const IconOrientation io = icon_orientation(cam, c, us, vs, v, unit, spec.foreshortening);
      const double theta = io.theta;
      const int row = io.row;
      double speed = prm.phase_speed;
      if (prm.per_splat_speed) speed = std::clamp(prm.phase_speed * prm.speed_scale * mag / vref, 0.0, 0.25);
      const int phase = icon_phase(sp.node_id, frame, speed, spec.phases, prm.loop_length, prm.seed);

      // Colours.
      float cp[4] = {1, 1, 1, 1};
      if (col.scalar != nullptr && col.tf != nullptr) {
        if (col.scalar->is_missing(p)) return;
        const glm::vec4 c4 = (*col.tf)(col.scalar->data[p]);
        cp[0] = c4.r, cp[1] = c4.g, cp[2] = c4.b, cp[3] = c4.a;
      }
      cp[3] = std::clamp(cp[3] * prm.opacity_scale, 0.0f, 1.0f);
      glm::vec3 ct = prm.icon_color;
      if (prm.technique == TexturedTechnique::VandS && col.icon_scalar != nullptr && col.icon_tf != nullptr &&
          !col.icon_scalar->is_missing(p))
        ct = glm::vec3((*col.icon_tf)(col.icon_scalar->data[p]));
      if (prm.technique == TexturedTechnique::Vectors && col.scalar == nullptr) cp[0] = ct.r, cp[1] = ct.g, cp[2] = ct.b;

      // The rotated (and optionally stretched) square.
      const double h = spec.extent * prm.splat_size * unit;
      const double ha = prm.technique == TexturedTechnique::Vectors && prm.stretch ? h * (1 + prm.stretch_scale * mag / vref) : h;
      const double ct_ = pm::cosd(theta), st_ = pm::sind(theta);
      const glm::dvec3 a = ct_ * us + st_ * vs, b = -st_ * us + ct_ * vs;
      SplatRecord& r = rec[n];
      auto vert = [&](const glm::dvec3& q, float s, float t) {
        const WindowPoint w = cam.to_window(q);
        return Vertex{float(w.x), float(w.y), float(w.z), float(w.q), cp[0], cp[1], cp[2], cp[3], s, t};
      };
      r.v[0] = vert(c - ha * a - h * b, 0, 0);
      r.v[1] = vert(c + ha * a - h * b, 1, 0);
      r.v[2] = vert(c + ha * a + h * b, 1, 1);
      r.v[3] = vert(c - ha * a + h * b, 0, 1);
      r.texture = ids[size_t(row) * size_t(spec.phases) + size_t(phase)];
      r.env = {ct.r, ct.g, ct.b, 1.0f};
      r.drawn = true;
    });
  });
  size_t drawn = 0;
  dl.reserve_more(4 * points.size(), 0, points.size(), 2 * points.size());  // a state and a quad a splat
  for (const SplatRecord& r : rec) {
    if (!r.drawn) continue;
    PipelineState st = base;
    st.texture = r.texture;
    st.env_color = r.env;
    dl.set_state(st);
    dl.quad(r.v[0], r.v[1], r.v[2], r.v[3]);
    ++drawn;
  }
  return drawn;
}

TexturedSplatTechnique TexturedSplatTechnique::prepare(const TechniqueInputs& in, Selection& selection) {
  const Scene& s = in.scene;
  TexturedSplatTechnique t;
  t.vectors_ = &scene_vector_field(in);
  selection.require(*t.vectors_);
  t.params_ = s.textured;
  t.params_.seed = s.seed;
  t.params_.opacity_scale = s.opacity_scale;
  // A scan of the whole field: once per scene, not per frame.
  if (!(t.params_.vec_reference > 0)) t.params_.vec_reference = std::max(whole_largest_magnitude(in, *t.vectors_), 1e-30);
  IconTableParams icons = s.icons;
  icons.seed = s.seed;
  t.icons_ = std::make_shared<const IconTable>(in.kernel, icons,
                                               s.textured.technique == TexturedTechnique::Vectors
                                                   ? IconTextureKind::IconsOnly
                                                   : IconTextureKind::IconsAndFootprint);
  t.coloring_.scalar = &in.scalar;
  t.coloring_.tf = &in.tf;
  if (!s.icon_color_by.empty()) {
    t.coloring_.icon_scalar = &in.volume.field(s.icon_color_by);
    const auto r = whole_value_range(in, *t.coloring_.icon_scalar);
    if (!r) throw std::invalid_argument("'" + s.icon_color_by + "' has no values");
    t.icon_tf_ = std::make_shared<const TransferFunction>(ColorMap::named(s.icon_colormap), r->first, r->second);
    t.coloring_.icon_tf = t.icon_tf_.get();
  }
  return t;
}

size_t TexturedSplatTechnique::emit(DrawList& dl, const FrameInputs& f) const {
  // The table's textures are shared with the DrawList, not copied.
  std::vector<uint32_t> ids;
  for (int r = 0; r < icons_->spec().foreshortening; ++r)
    for (int p = 0; p < icons_->spec().phases; ++p) ids.push_back(dl.upload_texture(icons_->shared_texture(r, p)));
  return emit_textured_splats(dl, f.points, *vectors_, f.camera, params_, coloring_, *icons_, ids, f.frame, f.threads);
}

}  // namespace refsplat
