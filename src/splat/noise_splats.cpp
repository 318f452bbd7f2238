#include "splat/noise_splats.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "splat/line_bundles.h"
#include "splat/splat_common.h"
#include "splat/splat_rng.h"
#include "splat/textured_splats.h"
#include "util/bulk_allocator.h"
#include "util/pinned_math.h"
#include "util/memory_limit.h"
#include "util/threads.h"

namespace refsplat {

int noise_row(float value, float lo, float hi, int rows) {
  if (!(hi > lo) || rows <= 1) return 0;
  const double t = std::clamp((double(value) - lo) / (double(hi) - lo), 0.0, 1.0);
  return int(std::lround(t * (rows - 1)));
}

int noise_column(uint64_t seed, uint64_t node_id, int frame, int columns, bool sparkle, int loop_length) {
  SplatRng rng(seed, node_id, RngPurpose::Noise);
  if (sparkle) {
    const int f = ((frame % loop_length) + loop_length) % loop_length;
    rng.discard(uint64_t(f));
  }
  return std::min(columns - 1, int(rng.uniform() * float(columns)));
}

CombinedNoiseTable::CombinedNoiseTable(const Kernel& k, const IconTableParams& icons, NoiseTableSpec noise)
    : icons_(k, icons, IconTextureKind::IconsAndFootprint), noise_(k, [&] {
        if (noise.generator == NoiseGenerator::WhiteNoise)
          throw std::invalid_argument("noise.icons: the combined table needs a dot generator, not white noise");
        noise.resolution = icons.resolution;
        noise.extent = icons.extent;
        return noise;
      }()) {
  const int F = icons.foreshortening, R = noise_.spec().rows, P = icons.phases, n = icons.resolution;
  check_memory(32.0 * n * n * F * R * P, "a combined icon and noise table of " + std::to_string(F) + " x " +
                                             std::to_string(R) + " x " + std::to_string(P) + " textures of " +
                                             std::to_string(n) + "^2 texels");
  textures_.resize(size_t(F) * size_t(R) * size_t(P));
  tbb::task_arena arena(resolve_threads(noise_.spec().threads));
  arena.execute([&] { tbb::parallel_for(0, F * R * P, [&](int at) {
    const int f = at / (R * P), r = at / P % R, p = at % P;
    const std::vector<float>& icon = icons_.intensity(f, p);
    const std::vector<float>& alpha = icons_.opacity(f, p);
    const std::vector<float>& dots = noise_.intensity(r, p % noise_.spec().columns);
    std::vector<uint8_t> b(size_t(n) * size_t(n) * 2);
    for (size_t t = 0; t < size_t(n) * size_t(n); ++t) {
      b[2 * t] = uint8_t(std::lround(std::clamp(std::max(icon[t], dots[t]), 0.0f, 1.0f) * 255.0f));
      b[2 * t + 1] = uint8_t(std::lround(std::clamp(alpha[t], 0.0f, 1.0f) * 255.0f));
    }
    textures_[size_t(at)] = std::make_shared<const Texture>(Texture::from_u8(TexFormat::LuminanceAlpha, n, n, std::move(b)));
  }); });
}

const std::shared_ptr<const Texture>& CombinedNoiseTable::shared_texture(int f, int r, int p) const {
  const IconTableParams& s = icons_.spec();
  const int R = noise_.spec().rows;
  if (f < 0 || f >= s.foreshortening || r < 0 || r >= R) throw std::out_of_range("combined noise table: no such texture");
  p = ((p % s.phases) + s.phases) % s.phases;
  return textures_[(size_t(f) * size_t(R) + size_t(r)) * size_t(s.phases) + size_t(p)];
}

NoiseSplatTechnique NoiseSplatTechnique::prepare(const TechniqueInputs& in, Selection& selection) {
  const Scene& s = in.scene;
  NoiseSplatTechnique t;
  t.params_ = s.noise;
  t.params_.seed = s.seed;
  if (s.model != OpticalModel::Over)
    throw std::invalid_argument("optical_model: noise splats composite with \"over\" (their noise lives in the opacity)");
  if (s.kind != SplatKind::Texture) throw std::invalid_argument("splat.kind: noise splats are texture splats");
  if (t.params_.loop_length < 1 || t.params_.loop_length > 4096) throw std::invalid_argument("noise.loop_length: must be in 1..4096");
  t.density_ = &in.scalar;
  t.tf_ = &in.tf;
  t.splat_size_ = s.splat_size;
  t.opacity_scale_ = s.opacity_scale;
  auto scalar_field = [&](const std::string& name, const char* key) -> const Field& {
    if (name.empty()) throw std::invalid_argument(std::string("noise.") + key + ": missing: noise splats need the noise field's name");
    if (!in.volume.has(name)) throw std::invalid_argument(std::string("noise.") + key + ": the volume has no field '" + name + "'");
    const Field& f = in.volume.field(name);
    if (f.kind != FieldKind::Scalar) throw std::invalid_argument(std::string("noise.") + key + ": '" + name + "' is not a scalar");
    return f;
  };
  t.noise_field_ = &scalar_field(t.params_.field, "field");
  selection.require(*t.noise_field_);
  if (t.params_.range) {
    t.noise_range_ = *t.params_.range;
  } else {
    const auto r = whole_value_range(in, *t.noise_field_);
    if (!r) throw std::invalid_argument("noise.field: '" + t.params_.field + "' has no values");
    t.noise_range_ = *r;
  }
  if (!t.params_.color_by.empty()) {
    t.color_field_ = &scalar_field(t.params_.color_by, "color_by");
    const auto r = whole_value_range(in, *t.color_field_);
    if (!r) throw std::invalid_argument("noise.color_by: '" + t.params_.color_by + "' has no values");
    t.color_tf_ = std::make_shared<const TransferFunction>(ColorMap::named(t.params_.colormap), r->first, r->second);
  }
  if (t.params_.icons) {
    t.vectors_ = &scene_vector_field(in);
    selection.require(*t.vectors_);
    IconTableParams icons = s.icons;
    icons.seed = s.seed;
    NoiseTableSpec spec = noise_table_spec(t.params_, icons.extent);
    spec.threads = s.threads;
    t.combined_ = std::make_shared<const CombinedNoiseTable>(in.kernel, icons, spec);
    t.extent_ = icons.extent;
  } else {
    NoiseTableSpec spec = noise_table_spec(t.params_, s.texture_extent);
    spec.threads = s.threads;
    t.table_ = std::make_shared<const NoiseTable>(in.kernel, spec);
    t.extent_ = s.texture_extent;
  }
  return t;
}

namespace {

struct NoiseRecord {
  bool drawn = false;
  uint32_t state;  // index into the frame's state palette
  Rgba env;
  Vertex v[4];
};

}  // namespace

size_t NoiseSplatTechnique::emit(DrawList& dl, const FrameInputs& f) const {
  const Camera& cam = f.camera;
  const SplatPoints& points = f.points;
  const double unit = points.grid().min_spacing();
  const bool icons = combined_ != nullptr;
  const NoiseTable& table = icons ? combined_->noise() : *table_;
  const bool dots = table.has_dots();
  const int rows = table.spec().rows, columns = table.spec().columns;
  const int F = icons ? combined_->icon_spec().foreshortening : 1, P = icons ? combined_->icon_spec().phases : 1;
  const float alpha_scale = table.alpha_scale();

  // One state per texture (and dot colour, when constant): the splats name
  // these entries instead of adding a state each.
  PipelineState base = translucent_state();
  base.texture_enable = true;
  base.env_mode = dots ? TexEnvMode::Blend : TexEnvMode::Modulate;
  base.min_filter = base.mag_filter = TexFilter::Linear;
  base.wrap_s = base.wrap_t = TexWrap::ClampToEdge;
  base.shade_model = ShadeModel::Smooth;
  base.env_color = {params_.color.r, params_.color.g, params_.color.b, 1.0f};
  const size_t palette_size = size_t(F) * size_t(rows) * size_t(icons ? P : columns);
  std::vector<uint32_t> texture_ids(palette_size);
  for (size_t at = 0; at < palette_size; ++at) {
    const int a = int(at / (size_t(rows) * size_t(icons ? P : columns))), r = int(at / size_t(icons ? P : columns) % size_t(rows)),
              c = int(at % size_t(icons ? P : columns));
    texture_ids[at] = dl.upload_texture(icons ? combined_->shared_texture(a, r, c) : table_->shared_texture(r, c));
  }
  std::vector<uint32_t> palette(palette_size, UINT32_MAX);  // state entries, made on first use

  std::vector<NoiseRecord, BulkAllocator<NoiseRecord>> rec(points.size());
  tbb::task_arena arena(resolve_threads(f.threads));
  // One splat; its basis comes from splat_bases(), a block of points at a time.
  const auto splat = [&](size_t n, const SplatBasis& basis) {
    const SplatPoint& sp = basis.point;
    const uint32_t p = sp.index;
    const glm::dvec3 c = sp.position;
    if (!cam.in_front(c)) return;
    const glm::vec4 rgba = (*tf_)(density_->data[p]);
    const float alpha = std::clamp(rgba.a * opacity_scale_ * alpha_scale, 0.0f, 1.0f);
    const int row = noise_row(noise_field_->data[p], noise_range_.first, noise_range_.second, rows);
    const glm::dvec3 us = basis.u, vs = basis.v;
    glm::dvec3 a = us, b = vs;
    size_t entry;
    if (icons) {
      const glm::dvec3 v(vectors_->vector(p));
      if (!(glm::length(v) > 0)) return;  // no direction for the icons
      const IconOrientation io = icon_orientation(cam, c, us, vs, v, unit, F);
      const double ct = pm::cosd(io.theta), st = pm::sind(io.theta);
      a = ct * us + st * vs;
      b = -st * us + ct * vs;
      // The icons' phase and the dots' column move together (8.4).
      const int phase = icon_phase(sp.node_id, f.frame, params_.sparkle ? 1.0 / 16 : 0.0, P, params_.loop_length, params_.seed);
      entry = (size_t(io.row) * size_t(rows) + size_t(row)) * size_t(P) + size_t(phase);
    } else {
      const int col = noise_column(params_.seed, sp.node_id, f.frame, columns, params_.sparkle, params_.loop_length);
      entry = size_t(row) * size_t(columns) + size_t(col);
    }
    NoiseRecord& r = rec[n];
    r.env = {params_.color.r, params_.color.g, params_.color.b, 1.0f};
    if (color_field_ != nullptr && !color_field_->is_missing(p)) {
      const glm::vec4 cc = (*color_tf_)(color_field_->data[p]);
      r.env = {cc.r, cc.g, cc.b, 1.0f};
    }
    const double h = extent_ * splat_size_ * unit;
    auto vert = [&](const glm::dvec3& q, float s, float t) {
      const WindowPoint w = cam.to_window(q);
      return Vertex{float(w.x), float(w.y), float(w.z), float(w.q), rgba.r, rgba.g, rgba.b, alpha, s, t};
    };
    r.v[0] = vert(c - h * a - h * b, 0, 0);
    r.v[1] = vert(c + h * a - h * b, 1, 0);
    r.v[2] = vert(c + h * a + h * b, 1, 1);
    r.v[3] = vert(c - h * a + h * b, 0, 1);
    r.state = uint32_t(entry);
    r.drawn = true;
  };
  arena.execute([&] {
    const tbb::blocked_range<size_t> all(0, points.size(), kBasisBlock);
    tbb::parallel_for(all, [&](const tbb::blocked_range<size_t>& block) {
      thread_local std::vector<SplatBasis> bases;  // kept between blocks
      splat_bases(cam, points, block.begin(), block.end(), bases);
      for (size_t n = block.begin(); n < block.end(); ++n) splat(n, bases[n - block.begin()]);
    });
  });
  size_t drawn = 0;
  // A state change and a quad a splat; with a colour field, a state too.
  dl.reserve_more(4 * points.size(), 0, color_field_ != nullptr ? points.size() : 0, 2 * points.size());
  uint32_t current = UINT32_MAX;
  Rgba current_env{-1, -1, -1, -1};
  for (const NoiseRecord& r : rec) {
    if (!r.drawn) continue;
    if (color_field_ != nullptr) {
      // A dot colour per splat: the state changes with it.
      if (r.state != current || !(r.env == current_env)) {
        PipelineState st = base;
        st.texture = texture_ids[r.state];
        st.env_color = r.env;
        dl.set_state(st);
        current = r.state;
        current_env = r.env;
      }
    } else if (r.state != current) {
      if (palette[r.state] == UINT32_MAX) {
        PipelineState st = base;
        st.texture = texture_ids[r.state];
        palette[r.state] = dl.add_state_entry(st);
      }
      dl.append_command({Op::SetState, palette[r.state], 0});
      current = r.state;
    }
    dl.quad(r.v[0], r.v[1], r.v[2], r.v[3]);
    ++drawn;
  }
  return drawn;
}

}  // namespace refsplat
