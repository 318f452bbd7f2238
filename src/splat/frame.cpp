#include "splat/frame.h"

#include <algorithm>
#include <chrono>
#include <functional>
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


// The drawn z as an affine function of the data's z, through the first
// and last levels ("height" keeps the data's z: volume/vertical.h), whose
// heights are h. A volume drawn as it is keeps float(z) == height exactly:
// no map then.
std::optional<std::pair<double, double>> z_map_of(const Grid& g, std::optional<std::pair<float, float>> h) {
  const int top = g.dim(2) - 1;
  if (!h || (float(g.coord(2, 0)) == h->first && float(g.coord(2, top)) == h->second)) return std::nullopt;
  const double h0 = h->first, h1 = h->second;
  // One level: nothing to scale by, so the eye moves with the level.
  const double a = top > 0 && h1 != h0 ? (g.coord(2, top) - g.coord(2, 0)) / (h1 - h0) : 1.0;
  return std::make_pair(a, g.coord(2, 0) - a * h0);
}

}  // namespace

void add_scene_fields(Scene& scene, Volume& v) {
  if (scene.vector.empty() && scene_uses_vector(scene)) scene.vector = only_vector_field(v);
  for (const SceneField& f : scene_field_names(scene, scene.vector)) {
    try {
      field_or_derived(v, f.name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(f.key + ": " + e.what());
    }
  }
}

SceneRenderer::SceneRenderer(Scene scene, Volume window, WholeVolume whole) : scene_(std::move(scene)) {
  if (!whole.grid) throw std::invalid_argument("a window's renderer needs the whole volume's grid");
  const Grid& w = window.grid();
  for (int a = 0; a < 3; ++a)
    if (w.offset()[a] < 0 || w.offset()[a] + w.dim(a) > whole.grid->dim(a))
      throw std::invalid_argument("the volume is not a window of the whole volume's grid");
  if (scene_isosurface(scene_))
    throw std::invalid_argument("an isosurface needs the whole volume's field: a window of it cannot draw one");
  whole_ = std::move(whole);
  prepare(std::move(window));
}

SceneRenderer::SceneRenderer(Scene scene, Volume volume) : scene_(std::move(scene)) { prepare(std::move(volume)); }

void SceneRenderer::prepare(Volume volume) {
  volume_ = std::make_unique<Volume>(std::move(volume));
  // Derived fields the scene names (wind_magnitude, T_gradient, ...) are made
  // now, before anything holds a reference into the volume's field list.
  add_scene_fields(scene_, *volume_);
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
    const auto r = whole_ ? summary_of(whole_->fields, *scalar_).range : value_range(*scalar_);
    if (!r)
      throw std::invalid_argument("'" + scene_.scalar + "' has no values (all missing)" +
                                  (scene_.file.empty() ? std::string() : " in " + scene_.file));
    range = *r;
  }
  tf_ = std::make_unique<TransferFunction>(ColorMap::named(scene_.colormap), range.first, range.second,
                                           scene_.opacity.empty() ? default_opacity(range, whole_grid()) : scene_.opacity);
  selection_.require(*scalar_);
  technique_ = std::make_unique<PreparedTechnique>(
      PreparedTechnique{prepare_technique(
          TechniqueInputs{scene_, *volume_, *scalar_, *tf_, *kernel_, whole_ ? &whole_->fields : nullptr}, selection_)});
  if (scene_.select_range) selection_.value_range(*scalar_, scene_.select_range->first, scene_.select_range->second);
  selection_.stride(scene_.stride);
  iso_ = scene_isosurface(scene_);
  if (iso_) mesh_ = isosurface(volume_->grid(), volume_->field(iso_->field), iso_->value);
  if (whole_) {
    z_map_ = z_map_of(*whole_->grid, whole_->heights);
  } else {
    const Grid& g = volume_->grid();
    const Field* h = volume_->has("height") ? &volume_->field("height") : nullptr;
    if (h) z_map_ = z_map_of(g, std::make_pair(h->data[g.index(0, 0, 0)], h->data[g.index(0, 0, g.dim(2) - 1)]));
  }
}

namespace {

using ZMap = std::optional<std::pair<double, double>>;

glm::dvec3 drawn_point_of(const ZMap& z_map, glm::dvec3 p) {
  if (!z_map) return p;
  p.z = z_map->first * p.z + z_map->second;
  return p;
}

Camera camera_of(const Scene& scene_, const Grid& g, const ZMap& z_map_, int frame) {
  auto drawn_point = [&](glm::dvec3 p) { return drawn_point_of(z_map_, p); };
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

// The clear and the planes.
DrawList planes_of(const Scene& scene, const Camera& cam, const ZMap& z_map) {
  DrawList dl(scene.width, scene.height);
  dl.clear({scene.background, 1.0f, true, true});
  for (PlaneParams p : scene.planes) {
    p.center = drawn_point_of(z_map, p.center);  // in the data's coordinates, as the camera
    emit_plane(dl, cam, p);
  }
  return dl;
}

}  // namespace

glm::dvec3 SceneRenderer::drawn_point(glm::dvec3 p) const { return drawn_point_of(z_map_, p); }

Camera SceneRenderer::camera(int frame) const { return camera_of(scene_, whole_grid(), z_map_, frame); }

Camera scene_camera(const Scene& scene, const Grid& drawn, std::optional<std::pair<float, float>> heights, int frame) {
  return camera_of(scene, drawn, z_map_of(drawn, heights), frame);
}

DrawList scene_planes_draw_list(const Scene& scene, const Grid& drawn, std::optional<std::pair<float, float>> heights,
                                int frame) {
  const ZMap z_map = z_map_of(drawn, heights);
  return planes_of(scene, camera_of(scene, drawn, z_map, frame), z_map);
}

DrawList SceneRenderer::opaque_draw_list(int frame) const {
  const Camera cam = camera(frame);
  DrawList dl = planes_of(scene_, cam, z_map_);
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

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The first chunk's points, before a chunk's bytes per point are known:
// 16 KB a point, more than any technique's default draws (a line bundle of
// 25 lines is 1.4 KB, a point's 10 hairs of 8 segments 4.5 KB), up to 4096.
size_t first_chunk_points(size_t budget) { return std::clamp<size_t>(budget / 16384, 1, 4096); }

}  // namespace

void SceneRenderer::draw_chunks(int frame, const std::function<void(const DrawList&, const ChunkPosition&)>& take,
                                FrameInfo* info) const {
  FrameInfo fi;
  const Camera cam = camera(frame);
  const std::vector<uint32_t> order = draw_order(frame);
  {
    const DrawList opaque = opaque_draw_list(frame);
    fi.primitives += opaque.primitive_count();
    take(opaque, ChunkPosition{0, 0, order.size()});
  }
  const size_t budget = scene_.drawlist_chunk_bytes > 0 ? scene_.drawlist_chunk_bytes : SIZE_MAX;
  size_t n = budget == SIZE_MAX ? order.size() : first_chunk_points(budget);
  for (size_t done = 0; done < order.size();) {
    n = std::min(n, order.size() - done);
    DrawList dl(scene_.width, scene_.height);
    const SplatPoints points(volume_->grid(), std::span<const uint32_t>(order).subspan(done, n));
    fi.splats += emit(technique_->technique, dl, FrameInputs{cam, points, frame, scene_.threads});
    const size_t bytes = dl.table_bytes();
    fi.largest_chunk_bytes = std::max(fi.largest_chunk_bytes, bytes);
    fi.drawlist_bytes += bytes;
    fi.primitives += dl.primitive_count();
    ++fi.chunks;
    take(dl, ChunkPosition{done, n, order.size()});
    done += n;
    // The next chunk's points from this one's bytes per point.
    if (budget != SIZE_MAX) n = std::max<size_t>(1, budget / std::max<size_t>(1, bytes / n));
  }
  fi.points = volume_->grid().point_count();
  fi.selected = order.size();
  fi.opaque_triangles = mesh_.positions.size() / 3 + 2 * scene_.planes.size();
  if (info) *info = fi;
}

Framebuffer SceneRenderer::render(int frame, const RasterOptions& options, FrameInfo* info) const {
  RasterOptions opt = options;
  if (opt.threads == 0) opt.threads = scene_.threads;
  Framebuffer fb(scene_.width, scene_.height, scene_.framebuffer);
  RasterStats sum;
  double raster_seconds = 0;
  const auto start = std::chrono::steady_clock::now();
  FrameInfo fi;
  draw_chunks(
      frame,
      [&](const DrawList& dl, const ChunkPosition& c) {
        // The raster's progress through a chunk, as points of the frame.
        if (options.progress && c.count > 0)
          opt.progress = [&](uint64_t d, uint64_t t) { options.progress(c.first + c.count * d / std::max<uint64_t>(t, 1), c.total); };
        else
          opt.progress = nullptr;
        const auto t0 = std::chrono::steady_clock::now();
        const RasterStats s = rasterize(dl, fb, opt);
        raster_seconds += seconds_since(t0);
        sum.culled += s.culled;
        sum.dropped += s.dropped;
        sum.fragments += s.fragments;
        sum.paired_quads += s.paired_quads;
        if (options.progress && c.count > 0) options.progress(c.first + c.count, c.total);
      },
      &fi);
  fi.culled = sum.culled;
  fi.dropped = sum.dropped;
  fi.fragments = sum.fragments;
  fi.paired_quads = sum.paired_quads;
  fi.raster_seconds = raster_seconds;
  fi.build_seconds = seconds_since(start) - raster_seconds;
  if (info) *info = fi;
  return fb;
}

size_t SceneRenderer::memory_bytes() const {
  size_t n = octree_->memory_bytes() + mesh_.positions.size() * 2 * sizeof(glm::vec3);
  for (const Field& f : volume_->fields()) n += f.data.size() * sizeof(float);
  return n;
}

}  // namespace refsplat
