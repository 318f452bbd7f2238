// Colour maps, transfer functions (scalar -> RGBA) and HSV helpers.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace refsplat {

// A piecewise-linear map from t in [0, 1] to RGB (sRGB values in [0, 1]),
// or Moreland's diverging interpolation in Msh space between two colours
// (ParaView's "Cool to Warm").
class ColorMap {
 public:
  ColorMap() = default;
  // Control points (t, rgb), t strictly increasing from 0 to 1. Throws
  // std::invalid_argument otherwise.
  explicit ColorMap(std::vector<std::pair<float, glm::vec3>> points);
  static ColorMap diverging(glm::vec3 low, glm::vec3 high);

  // The named maps: "grey", "cold-to-hot" (the thesis's blue, cyan, green,
  // yellow, red, white ramp), "hot-to-cold" (its reverse), "magenta-yellow",
  // "viridis" (from ten samples of matplotlib's map), "cool-to-warm", "heat"
  // (black, red, yellow, white: the thesis's noise colours, 8.4).
  // Throws std::invalid_argument listing the names for an unknown one.
  static ColorMap named(const std::string& name);
  static std::vector<std::string> names();

  glm::vec3 at(float t) const;  // t is clamped to [0, 1]; NaN maps to 0

 private:
  std::vector<std::pair<float, glm::vec3>> points_;
  bool diverging_ = false;
  glm::vec3 low_{0}, high_{0};
};

// Scalar -> RGBA: a colour map over [lo, hi] plus separate opacity control
// points (value, alpha) in data units, piecewise linear and clamped at the
// ends.
class TransferFunction {
 public:
  TransferFunction(ColorMap colors, float lo, float hi, std::vector<std::pair<float, float>> opacity = {});
  // A range taken from the data: [min, max] of the non-missing values.
  float lo() const { return lo_; }
  float hi() const { return hi_; }
  glm::vec4 operator()(float v) const;

 private:
  ColorMap colors_;
  float lo_, hi_;
  std::vector<std::pair<float, float>> opacity_;
};

// HSV with h in [0, 1) (fractions of a turn), s and v in [0, 1].
glm::vec3 rgb_to_hsv(glm::vec3 rgb);
glm::vec3 hsv_to_rgb(glm::vec3 hsv);
// Adds a jitter to an HSV colour: the hue wraps around, S and V clamp.
glm::vec3 jitter_hsv(glm::vec3 hsv, glm::vec3 delta);

}  // namespace refsplat
