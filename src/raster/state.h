// Fixed-function pipeline state as a plain value (OpenGL 1.x semantics).
//
// Everything the rasterizer needs to know about "how" to draw is here; the
// DrawList records a PipelineState whenever it changes and each primitive
// refers to the state in force when it was submitted.
#pragma once

#include <array>
#include <cstdint>

namespace refsplat {

enum class BlendFactor : uint8_t {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  SrcAlphaSaturate,
};
constexpr int kBlendFactorCount = 11;

// NEVER..ALWAYS in the GL's enum order.
enum class CompareFunc : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
constexpr int kCompareFuncCount = 8;

enum class TexEnvMode : uint8_t { Modulate, Blend, Replace, Decal };
enum class TexFilter : uint8_t { Nearest, Linear };
enum class TexWrap : uint8_t { Repeat, Clamp, ClampToEdge };
enum class ShadeModel : uint8_t { Flat, Smooth };

using Rgba = std::array<float, 4>;

// Texture ids are indices into the DrawList's texture table; kNoTexture means
// "nothing bound" (texturing then has no effect even when enabled, as in GL
// with an incomplete texture).
constexpr uint32_t kNoTexture = 0xffffffffu;

struct PipelineState {
  // Blending: result = src * src_factor + dst * dst_factor (FUNC_ADD).
  bool blend_enable = false;
  BlendFactor blend_src = BlendFactor::One;
  BlendFactor blend_dst = BlendFactor::Zero;

  // Depth test; a fragment that passes writes its depth only when depth_write.
  bool depth_test = false;
  CompareFunc depth_func = CompareFunc::Less;
  bool depth_write = true;

  // Alpha test: the fragment survives when (alpha func alpha_ref).
  bool alpha_test = false;
  CompareFunc alpha_func = CompareFunc::Always;
  float alpha_ref = 0.0f;

  // Texturing (triangles and quads only; lines and points are untextured).
  bool texture_enable = false;
  uint32_t texture = kNoTexture;
  TexEnvMode env_mode = TexEnvMode::Modulate;
  Rgba env_color{0, 0, 0, 0};
  TexFilter min_filter = TexFilter::Linear;
  TexFilter mag_filter = TexFilter::Linear;
  TexWrap wrap_s = TexWrap::Repeat;
  TexWrap wrap_t = TexWrap::Repeat;
  Rgba border_color{0, 0, 0, 0};

  // Lines and points.
  float line_width = 1.0f;
  bool line_smooth = false;
  float point_size = 1.0f;

  ShadeModel shade_model = ShadeModel::Smooth;

  bool operator==(const PipelineState&) const = default;
};

const char* to_string(BlendFactor f);
const char* to_string(CompareFunc f);
const char* to_string(TexEnvMode m);
const char* to_string(TexFilter f);
const char* to_string(TexWrap w);

}  // namespace refsplat
