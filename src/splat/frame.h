// The frame driver: scene + frame index -> camera -> selection ->
// back-to-front traversal -> splat generator -> DrawList -> raster -> image.
//
// A SceneRenderer prepares what does not change between frames (the volume,
// derived fields, the octree, the footprint texture, the isosurface) once.
#pragma once

#include <functional>
#include <memory>

#include "raster/renderer.h"
#include "splat/opaque.h"
#include "splat/scalar_splats.h"
#include "splat/scene.h"
#include "volume/octree.h"

namespace refsplat {

struct FrameInfo {
  size_t points = 0;    // grid points
  size_t selected = 0;  // points the selection kept
  size_t splats = 0;    // splats drawn
  size_t opaque_triangles = 0;
  uint64_t primitives = 0;  // DrawList primitives
};

class SceneRenderer {
 public:
  // Throws std::invalid_argument for scenes that name unknown fields or
  // values out of range (the scene file reader reports most errors earlier).
  explicit SceneRenderer(Scene scene);

  const Scene& scene() const { return scene_; }
  const Volume& volume() const { return *volume_; }
  Camera camera(int frame) const;
  DrawList draw_list(int frame, FrameInfo* info = nullptr) const;
  Framebuffer render(int frame, const RasterOptions& options, FrameInfo* info = nullptr) const;
  // Bytes held by the prepared scene (fields, octree, mesh).
  size_t memory_bytes() const;

 private:
  void fill_info(FrameInfo* info, size_t selected, size_t splats, const DrawList& dl) const;

  Scene scene_;
  std::unique_ptr<Volume> volume_;
  const Field* scalar_ = nullptr;
  const Field* vectors_ = nullptr;
  std::unique_ptr<Octree> octree_;
  std::unique_ptr<Kernel> kernel_;
  std::unique_ptr<TransferFunction> tf_;
  Selection selection_;
  TriangleMesh mesh_;
  std::unique_ptr<IconTable> icons_;
  const Field* icon_scalar_ = nullptr;
  std::unique_ptr<TransferFunction> icon_tf_;
  Texture footprint_;
};

// The volume a scene's data section describes.
Volume make_scene_volume(const Scene& scene);

}  // namespace refsplat
