// The frame driver: scene + volume + frame index -> camera -> selection ->
// back-to-front traversal -> technique -> DrawList -> raster -> image.
//
// A SceneRenderer prepares what does not change between frames (derived
// fields, the octree, the technique's tables, the isosurface) once. It is
// given its volume (src/io/scene_volume.h loads the one a scene names) and
// touches no files.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "raster/renderer.h"
#include "scene/scene.h"
#include "splat/kernels.h"
#include "volume/colormap.h"
#include "volume/isosurface.h"
#include "volume/octree.h"
#include "volume/selection.h"

namespace refsplat {

struct FrameInfo {
  size_t points = 0;    // grid points
  size_t selected = 0;  // points the selection kept
  size_t splats = 0;    // splats (or bundles) drawn
  size_t opaque_triangles = 0;
  uint64_t primitives = 0;  // DrawList::primitive_count(): triangles (a quad is two), lines, points
  // render() and draw_chunks() only:
  size_t chunks = 0;               // DrawLists the splats were drawn in (Scene::drawlist_chunk_bytes)
  size_t largest_chunk_bytes = 0;  // DrawList::table_bytes() of the largest
  size_t drawlist_bytes = 0;       // of all the chunks: about the whole DrawList's
  // render() only:
  uint64_t culled = 0;         // primitives the raster dropped (RasterStats::culled)
  uint64_t dropped = 0;        // triangles skipped as changing no pixel (RasterStats::dropped)
  uint64_t fragments = 0;      // RasterStats::fragments
  uint64_t paired_quads = 0;   // RasterStats::paired_quads
  double build_seconds = 0;    // traversal and DrawList generation
  double raster_seconds = 0;
};

// What a SceneRenderer of a window of a volume (Grid::window: a rank's
// brick read from its hyperslab, src/cluster/) takes from the whole volume,
// so that it draws the window's points exactly as the whole volume's
// SceneRenderer draws them: the whole drawn grid (camera framing, default
// opacity), every field's summary (colour ranges, reference magnitudes)
// and the "height" of the first and last levels (the z remap).
struct WholeVolume {
  std::shared_ptr<const Grid> grid;
  FieldSummaries fields;
  std::optional<std::pair<float, float>> heights;  // none: the volume has no "height"
};

// A frame's camera, and its clear and opaque planes, over a volume drawn on
// the grid `drawn` whose first and last levels have the "height"s given:
// what SceneRenderer::camera() and opaque_draw_list() give with no
// isosurface, for a rank that holds no window of the volume (src/cluster/).
Camera scene_camera(const Scene& scene, const Grid& drawn, std::optional<std::pair<float, float>> heights, int frame);
DrawList scene_planes_draw_list(const Scene& scene, const Grid& drawn, std::optional<std::pair<float, float>> heights,
                                int frame);

// Resolves the scene's vector field (the volume's only one when it names
// none) and makes the derived fields it names (wind_magnitude, T_gradient,
// ...) in v. A SceneRenderer does it to its volume; a window's must be made
// before the window is cut (src/cluster/), where the neighbours a gradient
// needs are there. Throws std::invalid_argument naming the scene key.
void add_scene_fields(Scene& scene, Volume& v);

// The scene's technique, prepared (splat/techniques.h); kept out of this
// header, which is part of the installed API, with the techniques' insides.
struct PreparedTechnique;

class SceneRenderer {
 public:
  // Throws std::invalid_argument for scenes that name unknown fields or
  // values out of range (the scene file reader reports most errors earlier).
  SceneRenderer(Scene scene, Volume volume);
  // A window's renderer. Throws std::invalid_argument for a scene with an
  // isosurface (its mesh needs the whole field) and for a grid that is not
  // a window of whole.grid.
  SceneRenderer(Scene scene, Volume window, WholeVolume whole);
  ~SceneRenderer();
  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;

  const Scene& scene() const { return scene_; }
  const Volume& volume() const { return *volume_; }
  Camera camera(int frame) const;
  // A point of the data's coordinates where the drawn volume has it (the
  // z axis remapped as volume/vertical.h draws it).
  glm::dvec3 drawn_point(glm::dvec3 data_point) const;
  DrawList draw_list(int frame, FrameInfo* info = nullptr) const;
  // The parts of draw_list(), for renderers that split a frame (bricks,
  // src/cluster/): the clear and the opaque geometry; the selected points
  // in drawing order; the splats of some of those points, with no clear.
  // draw_list() is the first followed by the last of all the points.
  DrawList opaque_draw_list(int frame) const;
  std::vector<uint32_t> draw_order(int frame) const;
  DrawList splat_draw_list(int frame, std::span<const uint32_t> points) const;
  const Octree& octree() const { return *octree_; }
  const Selection& selection() const { return selection_; }
  // Where a chunk of draw_chunks() is in the frame's drawing order: the
  // selected points [first, first + count) of total (count 0: the opaque one).
  struct ChunkPosition {
    size_t first, count, total;
  };
  // The frame's DrawLists as render() draws them: the clear and the opaque
  // geometry, then the splats in chunks of about Scene::drawlist_chunk_bytes
  // in drawing order, each handed to `take` before the next is made (and
  // freed after). Fills info as draw_list() does, and its chunk counts.
  void draw_chunks(int frame, const std::function<void(const DrawList&, const ChunkPosition&)>& take,
                   FrameInfo* info = nullptr) const;
  // Draws the frame: the opaque DrawList, then the splats in DrawLists of
  // about Scene::drawlist_chunk_bytes each, in drawing order, each
  // rasterized before the next is made. The image is draw_list()'s, bit for
  // bit, for every chunk size. options.progress is called after each chunk
  // with the selected points drawn and their total.
  Framebuffer render(int frame, const RasterOptions& options, FrameInfo* info = nullptr) const;
  // Bytes held by the prepared scene (fields, octree, mesh).
  size_t memory_bytes() const;

 private:
  Scene scene_;
  std::unique_ptr<Volume> volume_;  // on the heap: the technique and selection point into it
  const Field* scalar_ = nullptr;
  std::unique_ptr<Octree> octree_;
  std::unique_ptr<Kernel> kernel_;
  std::unique_ptr<TransferFunction> tf_;
  Selection selection_;
  std::optional<IsosurfaceParams> iso_;
  TriangleMesh mesh_;
  std::unique_ptr<PreparedTechnique> technique_;
  std::optional<std::pair<double, double>> z_map_;  // drawn z = first * data z + second
  std::optional<WholeVolume> whole_;                // set for a window
  void prepare(Volume volume);
  const Grid& whole_grid() const { return whole_ ? *whole_->grid : volume_->grid(); }
};

}  // namespace refsplat
