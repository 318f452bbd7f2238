#include "splat/scalar_splats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <glm/geometric.hpp>

#include "splat/chunk_parts_p.h"
#include "splat/footprint_texture.h"
#include "splat/splat_common.h"
#include "util/pinned_math.h"

namespace refsplat {

namespace {

constexpr int kPolygonSides = 8;
constexpr int kMeshRing1 = 6, kMeshRing2 = 12;  // Laur-Hanrahan mesh: 6 + 18 = 24 triangles

Vertex window_vertex(const WindowPoint& w, const float c[4], float s, float t) {
  return Vertex{float(w.x), float(w.y), float(w.z), float(w.q), c[0], c[1], c[2], c[3], s, t};
}

Vertex window_vertex(const Camera& cam, const glm::dvec3& p, const float c[4], float s, float t) {
  return window_vertex(cam.to_window(p), c, s, t);
}

}  // namespace

PipelineState scalar_splat_state(const ScalarSplatParams& cfg) {
  PipelineState st = translucent_state();
  switch (cfg.model) {
    case OpticalModel::Over:
      st.blend_src = BlendFactor::SrcAlpha;
      st.blend_dst = BlendFactor::OneMinusSrcAlpha;
      break;
    case OpticalModel::Emission:
      st.blend_src = BlendFactor::One;
      st.blend_dst = BlendFactor::One;
      break;
    case OpticalModel::Absorption:
      st.blend_src = BlendFactor::Zero;
      st.blend_dst = BlendFactor::OneMinusSrcAlpha;
      break;
  }
  if (cfg.kind == SplatKind::Texture) {
    st.texture_enable = true;
    st.texture = cfg.texture;
    st.env_mode = TexEnvMode::Modulate;
    st.min_filter = st.mag_filter = TexFilter::Linear;
    st.wrap_s = st.wrap_t = TexWrap::ClampToEdge;
  }
  st.shade_model = ShadeModel::Smooth;
  return st;
}

size_t emit_scalar_splats(DrawList& dl, const SplatPoints& points, const Field& scalar, const Camera& cam,
                          const TransferFunction& tf, const ScalarSplatParams& cfg, int threads) {
  if (cfg.kernel == nullptr) throw std::invalid_argument("scalar splats need a kernel");
  if (!(cfg.splat_size > 0)) throw std::invalid_argument("splat size must be positive");
  dl.set_state(scalar_splat_state(cfg));
  const Kernel& k = *cfg.kernel;
  const double unit = points.grid().min_spacing();  // one grid unit in world space
  const double size = cfg.splat_size;
  // Emission scale so that each splat integrates to its value over the image
  // plane (in grid units): the footprint's peak, or the shape's equivalent.
  const double inv_area = 1.0 / (size * size);
  const double support = k.support() * size;
  double emission_peak = 1.0;
  switch (cfg.kind) {
    case SplatKind::Texture:
    case SplatKind::GaussianMesh:
      emission_peak = k.footprint(0) * inv_area;
      break;
    case SplatKind::Constant:
      emission_peak = inv_area;
      break;
    case SplatKind::Polygon: {
      const double area = 0.5 * kPolygonSides * support * support * pm::sind(2 * pm::kPi / kPolygonSides);
      emission_peak = 3.0 / area;  // a cone of this base integrates to 1
      break;
    }
  }
  const bool triangles = cfg.kind == SplatKind::Polygon || cfg.kind == SplatKind::GaussianMesh;
  const size_t per_splat = cfg.kind == SplatKind::Polygon ? 3 * kPolygonSides
                           : cfg.kind == SplatKind::GaussianMesh ? 3 * (kMeshRing1 + 3 * kMeshRing1)
                                                                  : 4;
  auto fill = [&](size_t begin, size_t end, VertexTable& out) {
    size_t drawn = 0;
    out.reserve((end - begin) * per_splat);
    thread_local std::vector<SplatBasis> bases;  // kept between parts
    splat_bases(cam, points, begin, end, bases);
    for (size_t n = begin; n < end; ++n) {
      const SplatPoint& sp = bases[n - begin].point;
      const uint32_t p = sp.index;
      const glm::dvec3 c = sp.position;
      if (!cam.in_front(c)) continue;
      const glm::vec4 rgba = tf(scalar.data[p]);
      const float alpha = std::clamp(rgba.a * cfg.opacity_scale, 0.0f, 1.0f);
      float col[4] = {0, 0, 0, 0};
      switch (cfg.model) {
        case OpticalModel::Over:
          col[0] = rgba.r, col[1] = rgba.g, col[2] = rgba.b, col[3] = alpha;
          break;
        case OpticalModel::Emission: {
          const float e = float(alpha * emission_peak);
          col[0] = rgba.r * e, col[1] = rgba.g * e, col[2] = rgba.b * e, col[3] = e;
          break;
        }
        case OpticalModel::Absorption:
          col[0] = col[1] = col[2] = 0.0f, col[3] = alpha;
          break;
      }
      const glm::dvec3 u = bases[n - begin].u, v = bases[n - begin].v;
      auto scaled = [&](float f) {  // the colour at a vertex whose footprint is f of the peak
        return std::array<float, 4>{cfg.model == OpticalModel::Over ? col[0] : col[0] * f,
                                    cfg.model == OpticalModel::Over ? col[1] : col[1] * f,
                                    cfg.model == OpticalModel::Over ? col[2] : col[2] * f, col[3] * f};
      };
      switch (cfg.kind) {
        case SplatKind::Texture:
        case SplatKind::Constant: {
          // A square facing the viewer; the texture coordinates only matter
          // for the textured kind.
          const double h = cfg.kind == SplatKind::Texture ? cfg.texture_extent * size * unit : 0.5 * size * unit;
          out.push_back(window_vertex(cam, c - h * u - h * v, col, 0, 0));
          out.push_back(window_vertex(cam, c + h * u - h * v, col, 1, 0));
          out.push_back(window_vertex(cam, c + h * u + h * v, col, 1, 1));
          out.push_back(window_vertex(cam, c - h * u + h * v, col, 0, 1));
          break;
        }
        case SplatKind::Polygon: {
          const double R = support * unit;
          const auto rim = scaled(0.0f);
          const Vertex centre = window_vertex(cam.to_window(c), col, 0, 0);
          for (int s = 0; s < kPolygonSides; ++s) {
            const double a0 = 2 * pm::kPi * s / kPolygonSides, a1 = 2 * pm::kPi * (s + 1) / kPolygonSides;
            out.push_back(centre);
            out.push_back(window_vertex(cam, c + R * (pm::cosd(a0) * u + pm::sind(a0) * v), rim.data(), 0, 0));
            out.push_back(window_vertex(cam, c + R * (pm::cosd(a1) * u + pm::sind(a1) * v), rim.data(), 0, 0));
          }
          break;
        }
        case SplatKind::GaussianMesh: {
          // Colour and opacity only at the mesh vertices (Laur-Hanrahan):
          // the centre, a ring at half the support and one at the support.
          const double R = support * unit;
          const float f1 = float(k.footprint(0.5 * k.support()) / k.footprint(0));
          const auto ring1 = scaled(f1), ring2 = scaled(0.0f);
          const Vertex centre = window_vertex(cam.to_window(c), col, 0, 0);
          auto ring = [&](int count, double radius, int s, const std::array<float, 4>& cc) {
            const double a = 2 * pm::kPi * s / count;
            return window_vertex(cam, c + radius * (pm::cosd(a) * u + pm::sind(a) * v), cc.data(), 0, 0);
          };
          for (int s = 0; s < kMeshRing1; ++s) {
            out.push_back(centre);
            out.push_back(ring(kMeshRing1, 0.5 * R, s, ring1));
            out.push_back(ring(kMeshRing1, 0.5 * R, s + 1, ring1));
          }
          // The band between the rings: each inner edge faces two outer
          // vertices, each outer edge one inner vertex.
          for (int s = 0; s < kMeshRing1; ++s) {
            const Vertex a = ring(kMeshRing1, 0.5 * R, s, ring1), b = ring(kMeshRing1, 0.5 * R, s + 1, ring1);
            const Vertex o0 = ring(kMeshRing2, R, 2 * s, ring2), o1 = ring(kMeshRing2, R, 2 * s + 1, ring2),
                         o2 = ring(kMeshRing2, R, 2 * s + 2, ring2);
            out.insert(out.end(), {a, o0, o1, a, o1, b, b, o1, o2});
          }
          break;
        }
      }
      ++drawn;
    }
    return drawn;
  };
  return detail::build_in_chunks<VertexTable>(points.size(), threads, fill, [&](size_t n) {
    return triangles ? dl.append_triangles(n) : dl.append_quads(n);
  });
}

ScalarSplatTechnique ScalarSplatTechnique::prepare(const TechniqueInputs& in, Selection&) {
  const Scene& s = in.scene;
  ScalarSplatTechnique t;
  t.scalar_ = &in.scalar;
  t.tf_ = &in.tf;
  t.params_.kind = s.kind;
  t.params_.model = s.model;
  t.params_.kernel = &in.kernel;
  t.params_.splat_size = s.splat_size;
  t.params_.texture_extent = s.texture_extent;
  t.params_.opacity_scale = s.opacity_scale;
  if (s.kind == SplatKind::Texture) {
    FootprintTextureParams fp;
    fp.resolution = s.texture_size;
    fp.extent = s.texture_extent;
    fp.type = s.texture_type;
    t.footprint_ = std::make_shared<const Texture>(footprint_texture(in.kernel, fp, s.model == OpticalModel::Over));
  }
  return t;
}

size_t ScalarSplatTechnique::emit(DrawList& dl, const FrameInputs& f) const {
  ScalarSplatParams params = params_;
  if (footprint_ != nullptr) params.texture = dl.upload_texture(footprint_);
  return emit_scalar_splats(dl, f.points, *scalar_, f.camera, *tf_, params, f.threads);
}

}  // namespace refsplat
