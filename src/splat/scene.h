// A scene: what to draw and how, as the scene file (docs/scene-file.md)
// describes it. Plain data with defaults; src/io/scene_file.cpp reads and
// validates it from JSON, src/splat/frame.cpp draws it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "raster/framebuffer.h"
#include "raster/texture.h"
#include "splat/kernels.h"
#include "splat/line_bundles.h"
#include "splat/textured_splats.h"
#include "volume/camera.h"
#include "volume/traversal.h"
#include "volume/vertical.h"

namespace refsplat {

// The base splat kinds of the thesis (6.8).
enum class SplatKind {
  Constant,      // constant-coloured squares (SoSplatConstant)
  Polygon,       // a regular polygon fanned from the centre, linear fall-off (SoSplatLinear)
  GaussianMesh,  // Laur-Hanrahan's Gaussian triangle mesh (SoSplatGaussian)
  Texture,       // texture-mapped squares with the footprint texture (SoSplatTexture)
};

// Optical models as blend choices (thesis 3.1).
enum class OpticalModel {
  Over,        // absorption and emission: SRC_ALPHA, ONE_MINUS_SRC_ALPHA
  Emission,    // emission only, additive: ONE, ONE
  Absorption,  // absorption only, X-ray like: ZERO, ONE_MINUS_SRC_ALPHA
};

SplatKind splat_kind_from_string(const std::string& s);
OpticalModel optical_model_from_string(const std::string& s);
const char* to_string(SplatKind k);
const char* to_string(OpticalModel m);

struct PlaneSpec {
  glm::dvec3 center{0.5, 0.5, 0.0};
  glm::dvec3 normal{0, 0, 1};
  double size = 1.0;  // side length, world units
  glm::vec3 color{0.6f, 0.6f, 0.6f};
};

struct IsosurfaceSpec {
  std::string field;
  float value = 0;
  glm::vec3 color{0.9f, 0.85f, 0.7f};
};

enum class Technique { Scalar, LineBundles, TexturedSplats };

struct Scene {
  Technique technique = Technique::Scalar;
  // Data: a file (NetCDF, VTK, NRRD, raw + JSON), or a procedural field.
  std::string file;                         // when set, read instead of `procedural`
  std::vector<std::string> file_variables;  // empty: all
  std::vector<std::string> file_vector;     // component variables of the vector field "wind"
  int time_step = 0;
  std::string procedural = "tornado";  // tornado, gravity, sines
  int size = 32;                       // points per axis
  double time = 0;
  // The z axis as drawn (volume/vertical.h); the "height" field keeps the
  // data's own z coordinate.
  VerticalAxis vertical = VerticalAxis::Coordinate;
  double z_scale = 1;

  // What is splatted and its transfer function.
  std::string scalar = "magnitude";
  std::string colormap = "cold-to-hot";
  std::optional<std::pair<float, float>> range;   // colour range; the data range when absent
  std::vector<std::pair<float, float>> opacity;   // (value, alpha) points; constant 1 when empty
  float opacity_scale = 1.0f;                     // multiplies the transfer function's alpha

  // Vector techniques.
  std::string vector = "velocity";
  LineBundleParams line_bundles;
  bool color_by_scalar = false;  // line bundles: base colour from the scalar's transfer function
  TexturedSplatParams textured;
  IconTableSpec icons;
  std::string icon_color_by;       // VandS: the icons' colour variable ("" = textured.icon_color)
  std::string icon_colormap = "hot-to-cold";

  // Selection.
  std::optional<std::pair<float, float>> select_range;
  int stride = 1;

  // Splats.
  SplatKind kind = SplatKind::Texture;
  KernelKind kernel = KernelKind::CrawfisMax;
  double splat_size = 1.0;   // in grid units
  int texture_size = 32;
  TexelType texture_type = TexelType::U8;
  double texture_extent = crawfis_max::t;
  OpticalModel model = OpticalModel::Over;
  DrawOrder order = DrawOrder::Octree;

  // Camera and image.
  Projection projection = Projection::Orthographic;
  std::optional<glm::dvec3> eye;     // default: along +z, framing the volume
  std::optional<glm::dvec3> target;  // default: the volume's centre
  glm::dvec3 up{0, 1, 0};
  double fovy = 30;
  int orbit_frames = 0;  // > 0: frame f orbits 360 f / orbit_frames degrees about up
  int width = 512, height = 512;
  Rgba background{0, 0, 0, 1};
  ColorFormat framebuffer = ColorFormat::Float32;

  // Opaque geometry, drawn first with depth writes.
  std::vector<PlaneSpec> planes;
  std::optional<IsosurfaceSpec> isosurface;

  uint64_t seed = 1;
  int threads = 0;
};

// The built-in example scenes: "tornado" (texture splats, over) and
// "tornado-line-bundles" (colour-coded line bundles).
Scene example_scene(const std::string& name);
std::vector<std::string> example_names();

}  // namespace refsplat
