#include "splat/frame.h"

#include <stdexcept>

#include "splat/opaque.h"

namespace refsplat {

SceneRenderer::SceneRenderer(Scene scene, Volume volume)
    : scene_(std::move(scene)), volume_(std::make_unique<Volume>(std::move(volume))) {
  scalar_ = &volume_->field(scene_.scalar);
  if (scalar_->kind != FieldKind::Scalar) throw std::invalid_argument("'" + scene_.scalar + "' is not a scalar field");
  octree_ = std::make_unique<Octree>(volume_->grid(), std::vector<const Field*>{scalar_}, scene_.threads);
  kernel_ = std::make_unique<Kernel>(scene_.kernel);
  std::pair<float, float> range;
  if (scene_.range) {
    range = *scene_.range;
  } else {
    const auto r = value_range(*scalar_);
    if (!r) throw std::invalid_argument("'" + scene_.scalar + "' has no values (all missing)");
    range = *r;
  }
  tf_ = std::make_unique<TransferFunction>(ColorMap::named(scene_.colormap), range.first, range.second, scene_.opacity);
  selection_.require(*scalar_);
  technique_ = prepare_technique(TechniqueInputs{scene_, *volume_, *scalar_, *tf_, *kernel_}, selection_);
  if (scene_.select_range) selection_.value_range(*scalar_, scene_.select_range->first, scene_.select_range->second);
  selection_.stride(scene_.stride);
  if (scene_.isosurface) mesh_ = isosurface(volume_->grid(), volume_->field(scene_.isosurface->field), scene_.isosurface->value);
}

Camera SceneRenderer::camera(int frame) const {
  const Grid& g = volume_->grid();
  const glm::dvec3 lo = g.lower(), hi = g.upper();
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const glm::dvec3 target = scene_.target.value_or(centre);
  const double radius = 0.5 * glm::length(hi - lo);
  const glm::dvec3 eye = scene_.eye.value_or(target + glm::dvec3(0, 0, 3 * radius));
  Camera cam(eye, target, scene_.up, scene_.projection, scene_.width, scene_.height);
  if (scene_.projection == Projection::Perspective) cam.set_fovy_degrees(scene_.fovy);
  if (scene_.orbit_frames > 0) cam = cam.orbited(frame, scene_.orbit_frames);
  // Frame the volume (and the opaque planes) so that nothing is clipped.
  glm::dvec3 blo = lo, bhi = hi;
  for (const PlaneParams& p : scene_.planes) {
    blo = glm::min(blo, p.center - glm::dvec3(p.size));
    bhi = glm::max(bhi, p.center + glm::dvec3(p.size));
  }
  cam.frame_box(blo, bhi);
  if (scene_.projection == Projection::Orthographic) {
    // Keep the view of the volume itself, not of the planes.
    cam.set_ortho_height(2 * radius * 1.05 / std::min(1.0, double(scene_.width) / scene_.height));
  }
  return cam;
}

DrawList SceneRenderer::draw_list(int frame, FrameInfo* info) const {
  const Camera cam = camera(frame);
  DrawList dl(scene_.width, scene_.height);
  dl.clear({scene_.background, 1.0f, true, true});
  for (const PlaneParams& p : scene_.planes) emit_plane(dl, cam, p);
  if (!mesh_.positions.empty()) emit_mesh(dl, cam, mesh_, scene_.isosurface->color);
  const std::vector<uint32_t> order = back_to_front(*octree_, cam, selection_, scene_.order, scene_.threads);
  const SplatPoints points(volume_->grid(), order);
  const size_t splats = emit(*technique_, dl, FrameInputs{cam, points, frame, scene_.threads});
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
  rasterize(dl, fb, opt);
  return fb;
}

size_t SceneRenderer::memory_bytes() const {
  size_t n = octree_->memory_bytes() + mesh_.positions.size() * 2 * sizeof(glm::vec3);
  for (const Field& f : volume_->fields()) n += f.data.size() * sizeof(float);
  return n;
}

}  // namespace refsplat
