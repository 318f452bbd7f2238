// The parameters of each technique as a scene states them: plain data with
// the thesis's defaults, read by src/io/scene_file.cpp and consumed by the
// generators in src/splat. Names follow the thesis's Inventor fields where
// it has them (nLines, VecScale, ...).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "raster/texture.h"

namespace refsplat {

enum class KernelKind {
  CrawfisMax,    // the optimal piecewise cubic of Crawfis and Max (support 1.5562)
  Gaussian,      // Westover / Laur-Hanrahan: a Gaussian truncated at the same support
  MaxQuadratic,  // Max's optimal 2D quadratic filter, used as the footprint directly
};

// The support of the Crawfis-Max kernel (DESIGN.md), the default extent of
// footprint textures; splat/kernels.cpp checks it against the kernel.
constexpr double kCrawfisMaxSupport = 1.556227804798694;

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

struct LineBundleParams {
  int lines = 25;                 // nLines: segments per bundle
  bool smooth = true;             // smoothLines: anti-aliased lines
  float line_width = 1.0f;
  double splat_size = 1.0;        // the bundle's cube edge, in grid units
  double vec_scale = 1.0;         // VecScale: line length = splat_size * vec_scale * |v| / vec_reference
  double vec_reference = 0;       // the magnitude that gives full length; 0 = the data's largest
  double min_vec_length = 0;      // MinVecLength: bundles only where min <= |v| <= max
  double max_vec_length = 1e30;   // MaxVecLength
  glm::dvec3 vec_jitter{0.15, 0.15, 0.15};  // VecJitter: bundle translation jitter per axis, grid units
  glm::vec3 hsv_jitter{0.03f, 0.1f, 0.15f}; // HSVJitter: per-line jitter of hue, saturation, value
  glm::vec3 base_color{0.85f, 0.6f, 0.25f}; // BaseColor (homogeneous bundles)
  float opacity = 0.5f;           // BaseTrans as an opacity: alpha at the middle of a line
  double trans_scale = 0;         // TransScale: when > 0, alpha *= min(1, trans_scale |v| / vec_reference)
  bool head_and_tail = true;      // three vertices per line: tail alpha 0, head fades and desaturates
  float head_alpha = 0.7f;        // head alpha, as a fraction of the middle's
  float head_desaturation = 0.3f; // head saturation *= 1 - this
  bool lighting = false;          // ambient + diffuse from the line tangent (thesis 5.5)
  float ambient = 0.4f, diffuse = 0.9f;
  int table_size = 0;             // > 0: prebuilt bundles for this many quantised base colours
  uint64_t seed = 1;
};

struct IconTableParams {
  int resolution = 32;          // texels per side
  double extent = 2.1;          // half-width of the texture in grid units (the footprint ends at 1.56)
  int foreshortening = 10;      // rows: icon lengths from short (vector towards the eye) to full
  int phases = 16;              // columns: cyclic shifts along u; resolution must be a multiple
  int icons = 7;                // icons per texture
  double head_radius = 0.035;   // in texture units (u, v in [0, 1])
  double min_length = 0.05, max_length = 0.3;  // tail length of the shortest and longest icons
  double window = 0.2;          // the fade-out band at the v edges
  TexelType type = TexelType::U8;
  uint64_t seed = 1;
};

enum class TexturedTechnique {
  Vectors,   // vectors only: icons in the splat's colour (MODULATE, icons-only textures), optional stretch (6.7)
  VecCloud,  // a volume of |v| with icons of one colour (SoSplatVecCloud)
  VandS,     // any scalar volume-rendered, icons coloured from a third variable (SoSplatVandS)
};

struct TexturedSplatParams {
  TexturedTechnique technique = TexturedTechnique::VandS;
  double splat_size = 1.0;       // grid units; the textured square spans +-extent * size
  double phase_speed = 1.0 / 16;  // cycles of the phase table per frame
  bool per_splat_speed = false;  // speed scaled by |v| / vec_reference, clamped to [0, 1/4]
  double speed_scale = 4.0;      // the factor for per-splat speeds
  int loop_length = 16;          // frames after which the animation closes (a multiple of 16)
  glm::vec3 icon_color{1, 1, 1};  // VecCloud's icons, and VandS's without a colour variable
  double vec_reference = 0;      // |v| of full speed and stretch; 0 = the data's largest
  bool stretch = false;          // Vectors: stretch along the projected vector by |v|
  double stretch_scale = 1.0;
  float opacity_scale = 1.0f;
  uint64_t seed = 1;
};

// Noise Splats' texture generators (thesis 8.2).
enum class NoiseGenerator {
  WhiteNoise,       // 8.2.1: the footprint modulated by white noise, (1 - w) h + w h n; MODULATE env
  RandomDots,       // 8.2.2: dots uniform in the footprint's disc; BLEND env with the noise colour
  Poisson,          // 8.2.3: a Poisson disc sequence
  WeightedPoisson,  // 8.2.3: Poisson with the distance growing as the footprint falls
  DitherThreshold,  // 8.2.4: Mitchell's jittered dithering, threshold 1/2 over the footprint
  DitherIncrement,  // 8.2.4: Mitchell's jittered dithering, increment times the footprint
  Stretched,        // 8.2.5: uniform points pulled towards the centre so their density follows the footprint
};

// Noise Splats (thesis chapter 8, SoSplatNoise / SoSplatRandom /
// SoSplatPoints): the scene's scalar volume-rendered with footprint
// textures that carry noise or dots; a second field picks the texture's row
// (how much noise), a third may colour the dots.
struct NoiseParams {
  std::string field;  // AmountNoise: the noise scalar (required)
  std::optional<std::pair<float, float>> range;  // the noise values mapped to rows 0 and rows - 1; default: the data range
  NoiseGenerator generator = NoiseGenerator::Stretched;
  int rows = 8;              // numTextures: noise amounts from none to the most
  int columns = 4;           // independent textures per row (3-5 avoid regular patterns, 8.2.2)
  double max_amplitude = 0.8;  // MaxAmplitude: white noise's amplitude in the last row, in [0, 1]
  int max_dots = 12;           // the dot generators' dots in the last row
  double granularity = 2.5;    // Granularity: a noise cell's side or a dot's diameter, in texels
  glm::vec3 color{1, 1, 1};    // NoiseColor: the dots' colour (BLEND env colour)
  std::string color_by;        // a third field colouring the dots through `colormap` (8.4); "" = color
  std::string colormap = "heat";
  int texture_size = 32;       // texels per side (the textures span the splat's extent)
  bool sparkle = true;         // a new random column every frame (8.3); false: fixed
  int loop_length = 16;        // the sparkle repeats after this many frames
  bool icons = false;          // 8.4: vector icons (the textured.icons table) in the same textures
  uint64_t seed = 1;
};

// The space Hair Splats blend their vertex colours in (thesis 7.2, 7.4).
enum class HairColorSpace {
  Hsv,  // the thesis: colours are HSV triples, the weighted sum's hue wraps
  Rgb,  // section 7.4's remedy: RGB sums, so white and black ends carry no hue
};

// Hair Splats (thesis chapter 7, SoSplatHairs): at each splat point `count`
// curves of `segments` line segments. Per-segment arrays have `segments`
// entries, per-vertex arrays `segments + 1` (vertex 0 is the root); empty
// arrays take the defaults of scene/hair_params.h. The fields' names are
// resolved there too.
struct HairParams {
  int count = 4;                  // NumHairs: hairs per splat point
  int segments = 4;               // NumSegments
  std::vector<double> percent_norm;  // PercentNorm[ns]: weight of the normal in segment ns's direction
  std::vector<double> stiffness;     // Stiffness[ns]: segment ns's length, in splat sizes (unbounded)
  double splat_size = 1.0;           // grid units: the unit of stiffness and jitter
  glm::dvec3 jitter{0.5, 0.5, 0.5};  // the start's offset from the point, per axis, at most this many splat sizes
  std::string normal;  // the "normal" vector field; empty: the scalar's gradient (time mode: the vector)
  std::string vector;  // the "vector" field; empty: the scene's vector (time mode: its next time step)
  bool flip_normal = false;  // hairs start along -normal (a gradient that points into the surface's inside)
  HairColorSpace color_space = HairColorSpace::Hsv;
  glm::vec3 root_color{0.0f, 0.0f, 0.15f};   // RootHSVColor (RGB in the rgb space)
  glm::vec3 vector_color{0.0f, 0.0f, 1.0f};  // VectorColor: the head's colour
  std::vector<float> root_blend, vec_blend, splat_blend;  // RootBlend, VecBlend, SplatBlend: per vertex
  std::vector<glm::vec3> hsv_jitter;  // the splat colour's per-vertex HSV jitter amplitude
  std::vector<float> opacity;         // per-vertex alpha (transparency)
  // Hairy surfaces (7.3): hairs only where the start lies within `width`
  // grid units of the contour f = contour (to first order), roots moved
  // `push` of that distance along -grad f (1: onto the surface).
  std::optional<double> contour;  // Contour
  double width = 1.0;             // Width
  double push = 1.0;
  bool draw_surface = true;                 // the contour surface drawn opaque first
  glm::vec3 surface_color{0.55f, 0.55f, 0.6f};
  // Time-evolving glyphs (7.4): normal = v(t), vector = v(t + 1).
  bool time_evolving = false;
  std::optional<double> next_time;  // procedural data: the second time (default data.time + 10)
  bool smooth = true;               // anti-aliased lines
  float line_width = 1.0f;
  uint64_t seed = 1;
};

}  // namespace refsplat
