#include "raster/state.h"

namespace refsplat {

const char* to_string(BlendFactor f) {
  static const char* const names[] = {"ZERO",      "ONE",       "SRC_COLOR",           "ONE_MINUS_SRC_COLOR",
                                      "DST_COLOR", "ONE_MINUS_DST_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA",
                                      "DST_ALPHA", "ONE_MINUS_DST_ALPHA", "SRC_ALPHA_SATURATE"};
  return unsigned(f) < kBlendFactorCount ? names[unsigned(f)] : "?";
}

const char* to_string(CompareFunc f) {
  static const char* const names[] = {"NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"};
  return unsigned(f) < kCompareFuncCount ? names[unsigned(f)] : "?";
}

const char* to_string(TexEnvMode m) {
  static const char* const names[] = {"MODULATE", "BLEND", "REPLACE", "DECAL"};
  return unsigned(m) < 4 ? names[unsigned(m)] : "?";
}

const char* to_string(TexFilter f) { return f == TexFilter::Nearest ? "NEAREST" : "LINEAR"; }

const char* to_string(TexWrap w) {
  static const char* const names[] = {"REPEAT", "CLAMP", "CLAMP_TO_EDGE"};
  return unsigned(w) < 3 ? names[unsigned(w)] : "?";
}

}  // namespace refsplat
