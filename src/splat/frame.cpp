#include "splat/frame.h"

#include <stdexcept>

#include "splat/footprint_texture.h"
#include "io/volume_file.h"
#include "volume/procedural.h"

namespace refsplat {

Volume make_scene_volume(const Scene& s) {
  if (s.file.empty() && (s.size < 2 || s.size > 1024)) throw std::invalid_argument("data.size must be in 2..1024");
  Volume v = [&] {
    if (!s.file.empty()) {
      VolumeReadOptions o;
      o.variables = s.file_variables;
      o.vector_components = s.file_vector;
      o.time_begin = s.time_step;
      o.time_end = s.time_step + 1;
      TimeSeries ts = read_volume_file(s.file, o);
      Volume out(ts.grid);
      for (const Field& f : ts.steps.at(0).fields()) out.add(f);
      return out;
    }
    if (s.procedural == "tornado") return tornado_volume(s.size, s.time);
    if (s.procedural == "gravity") return gravity_volume(s.size);
    if (s.procedural == "sines") return sines_volume(s.size);
    throw std::invalid_argument("unknown procedural field '" + s.procedural + "' (known: tornado, gravity, sines)");
  }();
  // The z coordinate as a field ("height", the altitude of thesis 6-6): the
  // data's own, before the vertical axis is remapped for drawing.
  std::vector<float> h(v.grid().point_count());
  const auto& d = v.grid().dims();
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) h[v.grid().index(i, j, k)] = float(v.grid().coord(2, k));
  if (s.vertical != VerticalAxis::Coordinate || s.z_scale != 1) {
    Volume drawn(remap_vertical(v.grid(), s.vertical, s.z_scale));
    for (const Field& f : v.fields()) drawn.add(f);
    v = std::move(drawn);
  }
  v.add_scalar("height", std::move(h));
  return v;
}

SceneRenderer::SceneRenderer(Scene scene) : scene_(std::move(scene)) {
  volume_ = std::make_unique<Volume>(make_scene_volume(scene_));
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
  if (scene_.technique == Technique::TexturedSplats) {
    vectors_ = &volume_->field(scene_.vector);
    if (vectors_->kind != FieldKind::Vector) throw std::invalid_argument("'" + scene_.vector + "' is not a vector field");
    selection_.require(*vectors_);
    IconTableSpec spec = scene_.icons;
    spec.seed = scene_.seed;
    icons_ = std::make_unique<IconTable>(*kernel_, spec,
                                         scene_.textured.technique == TexturedTechnique::Vectors
                                             ? IconTextureKind::IconsOnly
                                             : IconTextureKind::IconsAndFootprint);
    if (!scene_.icon_color_by.empty()) {
      icon_scalar_ = &volume_->field(scene_.icon_color_by);
      const auto r = value_range(*icon_scalar_);
      if (!r) throw std::invalid_argument("'" + scene_.icon_color_by + "' has no values");
      icon_tf_ = std::make_unique<TransferFunction>(ColorMap::named(scene_.icon_colormap), r->first, r->second);
    }
  }
  if (scene_.technique == Technique::LineBundles) {
    vectors_ = &volume_->field(scene_.vector);
    if (vectors_->kind != FieldKind::Vector) throw std::invalid_argument("'" + scene_.vector + "' is not a vector field");
    selection_.require(*vectors_);
  }
  if (scene_.select_range) selection_.value_range(*scalar_, scene_.select_range->first, scene_.select_range->second);
  selection_.stride(scene_.stride);
  if (scene_.isosurface) {
    const Field& f = volume_->field(scene_.isosurface->field);
    mesh_ = isosurface(volume_->grid(), f, scene_.isosurface->value);
  }
  if (scene_.kind == SplatKind::Texture) {
    FootprintTextureSpec spec;
    spec.resolution = scene_.texture_size;
    spec.extent = scene_.texture_extent;
    spec.type = scene_.texture_type;
    footprint_ = footprint_texture(*kernel_, spec, scene_.model == OpticalModel::Over);
  }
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
  for (const PlaneSpec& p : scene_.planes) {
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
  for (const PlaneSpec& p : scene_.planes) emit_plane(dl, cam, p);
  if (!mesh_.positions.empty()) emit_mesh(dl, cam, mesh_, scene_.isosurface->color);
  const std::vector<uint32_t> order = back_to_front(*octree_, cam, selection_, scene_.order, scene_.threads);
  if (scene_.technique == Technique::TexturedSplats) {
    std::vector<uint32_t> ids;
    for (int r = 0; r < icons_->spec().foreshortening; ++r)
      for (int p = 0; p < icons_->spec().phases; ++p) ids.push_back(dl.upload_texture(icons_->texture(r, p)));
    TexturedSplatParams prm = scene_.textured;
    prm.seed = scene_.seed;
    prm.opacity_scale = scene_.opacity_scale;
    TexturedColoring coloring;
    coloring.scalar = scalar_;
    coloring.tf = tf_.get();
    coloring.icon_scalar = icon_scalar_;
    coloring.icon_tf = icon_tf_.get();
    const size_t splats =
        emit_textured_splats(dl, volume_->grid(), *vectors_, order, cam, prm, coloring, *icons_, ids, frame, scene_.threads);
    fill_info(info, order.size(), splats, dl);
    return dl;
  }
  if (scene_.technique == Technique::LineBundles) {
    LineBundleParams prm = scene_.line_bundles;
    prm.seed = scene_.seed;
    BundleColoring coloring;
    if (scene_.color_by_scalar) {
      coloring.scalar = scalar_;
      coloring.tf = tf_.get();
    }
    const size_t bundles = emit_line_bundles(dl, volume_->grid(), *vectors_, order, cam, prm, coloring, scene_.threads);
    fill_info(info, order.size(), bundles, dl);
    return dl;
  }
  ScalarSplatConfig cfg;
  cfg.kind = scene_.kind;
  cfg.model = scene_.model;
  cfg.kernel = kernel_.get();
  cfg.splat_size = scene_.splat_size;
  cfg.texture_extent = scene_.texture_extent;
  cfg.opacity_scale = scene_.opacity_scale;
  if (scene_.kind == SplatKind::Texture) cfg.texture = dl.upload_texture(footprint_);
  const size_t splats =
      emit_scalar_splats(dl, volume_->grid(), *scalar_, order, cam, *tf_, cfg, scene_.threads);
  fill_info(info, order.size(), splats, dl);
  return dl;
}

void SceneRenderer::fill_info(FrameInfo* info, size_t selected, size_t splats, const DrawList& dl) const {
  if (!info) return;
  info->points = volume_->grid().point_count();
  info->selected = selected;
  info->splats = splats;
  info->opaque_triangles = mesh_.positions.size() / 3 + 2 * scene_.planes.size();
  info->primitives = dl.primitive_count();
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
