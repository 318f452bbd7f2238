// A scene: what to draw and how, as the scene file (docs/scene-file.md)
// describes it. Plain data with defaults: src/io/scene_file.cpp reads and
// validates it from JSON, src/io/scene_volume.cpp loads the volume it names,
// and the frame driver (src/splat/frame.h) draws it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "raster/framebuffer.h"
#include "raster/texture.h"
#include "scene/technique_params.h"
#include "volume/camera.h"
#include "volume/traversal.h"
#include "volume/vertical.h"

namespace refsplat {


struct PlaneParams {
  glm::dvec3 center{0.5, 0.5, 0.0};
  glm::dvec3 normal{0, 0, 1};
  double size = 1.0;  // side length, world units
  glm::vec3 color{0.6f, 0.6f, 0.6f};
};

struct IsosurfaceParams {
  std::string field;
  float value = 0;
  glm::vec3 color{0.9f, 0.85f, 0.7f};
};

enum class Technique { Scalar, LineBundles, TexturedSplats, HairSplats, NoiseSplats };

struct Scene {
  Technique technique = Technique::Scalar;
  // Data: a file (NetCDF, VTK, NRRD, raw + JSON), or a procedural field.
  std::string file;                         // when set, read instead of `procedural`
  std::vector<std::string> file_variables;  // empty: all
  std::vector<std::string> file_vector;     // component variables of the vector field "wind"
  glm::dvec3 vector_scale{1, 1, 1};         // multiplies the file's vector components (units, signs)
  int time_step = 0;
  std::string procedural = "tornado";  // tornado, gravity, sines
  int size = 32;                       // points per axis
  double time = 0;
  // The z axis as drawn (volume/vertical.h); the "height" field keeps the
  // data's own z coordinate.
  VerticalAxis vertical = VerticalAxis::Coordinate;
  double z_scale = 1;
  // Whether z grows downward (pressure, depth); unset: as the data file says
  // (CF positive / pressure units), else up.
  std::optional<bool> z_positive_down;

  // What is splatted and its transfer function.
  std::string scalar = "magnitude";
  std::string colormap = "cold-to-hot";
  std::optional<std::pair<float, float>> range;   // colour range; the data range when absent
  std::vector<std::pair<float, float>> opacity;   // (value, alpha) points; empty: a ramp over the range (frame.cpp)
  float opacity_scale = 1.0f;                     // multiplies the transfer function's alpha

  // Vector techniques.
  std::string vector;  // empty: the volume's only vector field
  LineBundleParams line_bundles;
  bool color_by_scalar = false;  // line bundles: base colour from the scalar's transfer function
  TexturedSplatParams textured;
  IconTableParams icons;
  std::string icon_color_by;       // VandS: the icons' colour variable ("" = textured.icon_color)
  std::string icon_colormap = "hot-to-cold";
  HairParams hairs;
  NoiseParams noise;

  // Selection.
  std::optional<std::pair<float, float>> select_range;
  int stride = 1;

  // Splats.
  SplatKind kind = SplatKind::Texture;
  KernelKind kernel = KernelKind::CrawfisMax;
  double splat_size = 1.0;   // in grid units
  int texture_size = 32;
  TexelType texture_type = TexelType::U8;
  double texture_extent = kCrawfisMaxSupport;
  OpticalModel model = OpticalModel::Over;
  DrawOrder order = DrawOrder::Octree;

  // Camera and image.
  Projection projection = Projection::Orthographic;
  std::optional<glm::dvec3> eye;     // default: along +z, framing the volume
  std::optional<glm::dvec3> target;  // default: the volume's centre
  glm::dvec3 up{0, 1, 0};
  double fovy = 30;
  double zoom = 1;  // > 1 magnifies: the orthographic height or the perspective tan(fovy / 2) divided by it
  int orbit_frames = 0;  // > 0: frame f orbits 360 f / orbit_frames degrees about up
  int width = 512, height = 512;
  Rgba background{0, 0, 0, 1};
  ColorFormat framebuffer = ColorFormat::Float32;

  // Opaque geometry, drawn first with depth writes.
  std::vector<PlaneParams> planes;
  std::optional<IsosurfaceParams> isosurface;

  uint64_t seed = 1;
  int threads = 0;
  // SceneRenderer::render() draws the splats in DrawLists of about this many
  // bytes (the scene file's drawlist_chunk_mb, in MiB), each generated and
  // rasterized before the next, so that a frame's memory does not grow with
  // its splat count; 0: the whole DrawList at once. The image is the same
  // bits either way. 64 MiB: each chunk reuses the blocks the one before it
  // freed, so a frame touches fresh pages for one chunk only, and a first
  // touch is costly on the project's virtual machines; larger chunks were
  // no faster, smaller ones slower on two threads (docs/performance.md,
  // "The chunk's default size").
  size_t drawlist_chunk_bytes = size_t(64) << 20;
};

// Every field the scene reads by name (derived ones included, so that the
// frame driver can make them first), each with the scene file key that
// names it (for messages): the scalar, the vector, the icons' colour
// variable, the isosurface's field and the hairs' fields. `vector` is the
// vector field's name once resolved (the volume's only one when the scene
// names none; empty for a scalar scene).
struct SceneField {
  std::string key;   // "scalar", "hairs.normal", ...
  std::string name;  // "magnitude", "magnitude_gradient", ...
};
std::vector<SceneField> scene_field_names(const Scene& s, const std::string& vector);

// Whether the scene's technique reads a vector field (the frame driver then
// picks the volume's only one when the scene names none).
bool scene_uses_vector(const Scene& s);

// The opaque isosurface the scene draws: opaque.isosurface, or else a hairy
// surface's contour (hairs.contour with hairs.draw_surface).
std::optional<IsosurfaceParams> scene_isosurface(const Scene& s);


}  // namespace refsplat
