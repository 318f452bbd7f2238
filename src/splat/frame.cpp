#include "splat/frame.h"

#include <algorithm>
#include <stdexcept>

#include "scene/hair_params.h"
#include "splat/opaque.h"
#include "splat/techniques.h"
#include "volume/derived.h"
#include "util/pinned_math.h"

namespace refsplat {

struct PreparedTechnique {
  AnyTechnique technique;
};

SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

namespace {

// The default opacity, when a scene gives none: a linear ramp over the
// colour range (ParaView's default shape) from 0 to 4 / N, N the points
// along the longest axis, so that a column of N points of the highest value
// reaches 1 - (1 - 4/N)^N, about 98 %, and the inside of the volume shows.
// (A constant 1 drew an opaque coloured cube.)
std::vector<std::pair<float, float>> default_opacity(std::pair<float, float> range, const Grid& g) {
  const int n = std::max({g.dim(0), g.dim(1), g.dim(2), 4});
  if (!(range.first < range.second)) return {{range.first, 4.0f / float(n)}};  // a constant field
  return {{range.first, 0.0f}, {range.second, 4.0f / float(n)}};
}

// The vector techniques' default field: the volume's only vector.
std::string only_vector_field(const Volume& v) {
  std::vector<std::string> names;
  // A next time step's copy loaded beside its field (scene/hair_params.h)
  // is not a choice of its own.
  auto next_copy = [&](const std::string& n) {
    for (const Field& f : v.fields())
      if (f.kind == FieldKind::Vector && next_step_name(f.name) == n) return true;
    return false;
  };
  for (const Field& f : v.fields())
    if (f.kind == FieldKind::Vector && !next_copy(f.name)) names.push_back(f.name);
  if (names.size() == 1) return names[0];
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument(names.empty() ? "the technique needs a vector field and the volume has none (a data file's "
                                              "data.vector names its components)"
                                            : "the volume has several vector fields (" + list + "): name one as \"vector\"");
}

}  // namespace

SceneRenderer::SceneRenderer(Scene scene, Volume volume)
    : scene_(std::move(scene)), volume_(std::make_unique<Volume>(std::move(volume))) {
  // Derived fields the scene names (wind_magnitude, T_gradient, ...) are made
  // now, before anything holds a reference into the volume's field list.
  if (scene_.vector.empty() && scene_uses_vector(scene_)) scene_.vector = only_vector_field(*volume_);
  for (const SceneField& f : scene_field_names(scene_, scene_.vector)) {
    try {
      field_or_derived(*volume_, f.name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(f.key + ": " + e.what());
    }
  }
  scalar_ = &volume_->field(scene_.scalar);
  if (scalar_->kind != FieldKind::Scalar) {
    const std::vector<std::string> d = derivable_names(*scalar_);
    throw std::invalid_argument("'" + scene_.scalar + "' is a vector field, not a scalar; use " + d[0] +
                                ", or a component: " + d[1] + ", " + d[2] + ", " + d[3]);
  }
  octree_ = std::make_unique<Octree>(volume_->grid(), std::vector<const Field*>{scalar_}, scene_.threads);
  kernel_ = std::make_unique<Kernel>(scene_.kernel);
  std::pair<float, float> range;
  if (scene_.range) {
    range = *scene_.range;
  } else {
    const auto r = value_range(*scalar_);
    if (!r)
      throw std::invalid_argument("'" + scene_.scalar + "' has no values (all missing)" +
                                  (scene_.file.empty() ? std::string() : " in " + scene_.file));
    range = *r;
  }
  tf_ = std::make_unique<TransferFunction>(ColorMap::named(scene_.colormap), range.first, range.second,
                                           scene_.opacity.empty() ? default_opacity(range, volume_->grid()) : scene_.opacity);
  selection_.require(*scalar_);
  technique_ = std::make_unique<PreparedTechnique>(
      PreparedTechnique{prepare_technique(TechniqueInputs{scene_, *volume_, *scalar_, *tf_, *kernel_}, selection_)});
  if (scene_.select_range) selection_.value_range(*scalar_, scene_.select_range->first, scene_.select_range->second);
  selection_.stride(scene_.stride);
  iso_ = scene_isosurface(scene_);
  if (iso_) mesh_ = isosurface(volume_->grid(), volume_->field(iso_->field), iso_->value);
  // The drawn z as an affine function of the data's z, through the first
  // and last levels ("height" keeps the data's z: volume/vertical.h). A
  // volume drawn as it is keeps float(z) == height exactly: no map then.
  const Grid& g = volume_->grid();
  const int top = g.dim(2) - 1;
  const Field* h = volume_->has("height") ? &volume_->field("height") : nullptr;
  const bool remapped = h != nullptr && (float(g.coord(2, 0)) != h->data[g.index(0, 0, 0)] ||
                                         float(g.coord(2, top)) != h->data[g.index(0, 0, top)]);
  if (remapped) {
    const double h0 = h->data[g.index(0, 0, 0)], h1 = h->data[g.index(0, 0, top)];
    // One level: nothing to scale by, so the eye moves with the level.
    const double a = top > 0 && h1 != h0 ? (g.coord(2, top) - g.coord(2, 0)) / (h1 - h0) : 1.0;
    z_map_ = std::make_pair(a, g.coord(2, 0) - a * h0);
  }
}

glm::dvec3 SceneRenderer::drawn_point(glm::dvec3 p) const {
  if (!z_map_) return p;
  p.z = z_map_->first * p.z + z_map_->second;
  return p;
}

Camera SceneRenderer::camera(int frame) const {
  const Grid& g = volume_->grid();
  const glm::dvec3 lo = g.lower(), hi = g.upper();
  const glm::dvec3 centre = 0.5 * (lo + hi);
  // The scene's eye and target are in the data's coordinates: a remapped
  // z axis carries them along, so a z_scale keeps the view it scales.
  const glm::dvec3 target = scene_.target ? drawn_point(*scene_.target) : centre;
  const double radius = 0.5 * glm::length(hi - lo);
  glm::dvec3 eye = scene_.eye ? drawn_point(*scene_.eye) : target + glm::dvec3(0, 0, 3 * radius);
  // camera.zoom narrows the field of view (an exact identity at zoom 1).
  const double fovy = scene_.zoom == 1
                          ? scene_.fovy
                          : 2 * pm::atan2d(pm::tand(0.5 * scene_.fovy * pm::kPi / 180), scene_.zoom) * 180 / pm::kPi;
  if (z_map_ && scene_.projection == Projection::Perspective && eye != target) {
    // Stretched, the volume may not fit the field of view from the carried
    // eye (no similarity maps the view): back off along the line of sight
    // until its bounding sphere does.
    const double aspect = double(scene_.width) / double(scene_.height);
    const double half_v = 0.5 * fovy * pm::kPi / 180;
    const double half = std::min(half_v, pm::atan2d(pm::tand(half_v) * aspect, 1.0));
    const double need = (glm::length(centre - target) + 1.05 * radius) / pm::sind(half);
    const double have = glm::length(eye - target);
    if (have < need) eye = target + (eye - target) * (need / have);
  }
  Camera cam(eye, target, scene_.up, scene_.projection, scene_.width, scene_.height);
  if (scene_.projection == Projection::Perspective) cam.set_fovy_degrees(fovy);
  if (scene_.orbit_frames > 0) cam = cam.orbited(frame, scene_.orbit_frames);
  // Frame the volume (and the opaque planes) so that nothing is clipped.
  glm::dvec3 blo = lo, bhi = hi;
  for (const PlaneParams& p : scene_.planes) {
    blo = glm::min(blo, drawn_point(p.center) - glm::dvec3(p.size));
    bhi = glm::max(bhi, drawn_point(p.center) + glm::dvec3(p.size));
  }
  cam.frame_box(blo, bhi);
  if (scene_.projection == Projection::Orthographic) {
    // Keep the view of the volume itself, not of the planes.
    cam.set_ortho_height(2 * radius * 1.05 / std::min(1.0, double(scene_.width) / scene_.height) / scene_.zoom);
  }
  return cam;
}

DrawList SceneRenderer::opaque_draw_list(int frame) const {
  const Camera cam = camera(frame);
  DrawList dl(scene_.width, scene_.height);
  dl.clear({scene_.background, 1.0f, true, true});
  for (PlaneParams p : scene_.planes) {
    p.center = drawn_point(p.center);  // in the data's coordinates, as the camera
    emit_plane(dl, cam, p);
  }
  if (!mesh_.positions.empty()) emit_mesh(dl, cam, mesh_, iso_->color);
  return dl;
}

std::vector<uint32_t> SceneRenderer::draw_order(int frame) const {
  return back_to_front(*octree_, camera(frame), selection_, scene_.order, scene_.threads);
}

DrawList SceneRenderer::splat_draw_list(int frame, std::span<const uint32_t> points) const {
  DrawList dl(scene_.width, scene_.height);
  emit(technique_->technique, dl, FrameInputs{camera(frame), SplatPoints(volume_->grid(), points), frame, scene_.threads});
  return dl;
}

DrawList SceneRenderer::draw_list(int frame, FrameInfo* info) const {
  const Camera cam = camera(frame);
  DrawList dl = opaque_draw_list(frame);
  const std::vector<uint32_t> order = draw_order(frame);
  const SplatPoints points(volume_->grid(), order);
  const size_t splats = emit(technique_->technique, dl, FrameInputs{cam, points, frame, scene_.threads});
  if (info) {
    info->points = volume_->grid().point_count();
    info->selected = order.size();
    info->splats = splats;
    info->opaque_triangles = mesh_.positions.size() / 3 + 2 * scene_.planes.size();
    info->primitives = dl.primitive_count();
  }
  return dl;
}

Framebuffer SceneRenderer::render(int frame, const RasterOptions& options, FrameInfo* info) const {
  const DrawList dl = draw_list(frame, info);
  Framebuffer fb(scene_.width, scene_.height, scene_.framebuffer);
  RasterOptions opt = options;
  if (opt.threads == 0) opt.threads = scene_.threads;
  const RasterStats stats = rasterize(dl, fb, opt);
  if (info) info->culled = stats.culled;
  return fb;
}

size_t SceneRenderer::memory_bytes() const {
  size_t n = octree_->memory_bytes() + mesh_.positions.size() * 2 * sizeof(glm::vec3);
  for (const Field& f : volume_->fields()) n += f.data.size() * sizeof(float);
  return n;
}

}  // namespace refsplat
