#include "volume/colormap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/pinned_math.h"
#include "volume/hsv_p.h"

namespace refsplat {

namespace {

glm::vec3 hex(unsigned v) { return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f}; }

// Moreland, "Diverging Color Maps for Scientific Visualization" (2009):
// sRGB -> linear -> XYZ (D65) -> CIELAB -> Msh and back.
struct Msh {
  double m, s, h;
};

double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : pm::powd((c + 0.055) / 1.055, 2.4); }
double to_srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * pm::powd(c, 1 / 2.4) - 0.055; }
constexpr double kWhite[3] = {0.95047, 1.0, 1.08883};

Msh rgb_to_msh(glm::vec3 rgb) {
  const double r = to_linear(rgb.r), g = to_linear(rgb.g), b = to_linear(rgb.b);
  const double xyz[3] = {0.4124 * r + 0.3576 * g + 0.1805 * b, 0.2126 * r + 0.7152 * g + 0.0722 * b,
                         0.0193 * r + 0.1192 * g + 0.9505 * b};
  double f[3];
  for (int i = 0; i < 3; ++i) {
    const double t = xyz[i] / kWhite[i];
    f[i] = t > 0.008856 ? pm::cbrtd(t) : 7.787 * t + 16.0 / 116.0;
  }
  const double L = 116 * f[1] - 16, A = 500 * (f[0] - f[1]), B = 200 * (f[1] - f[2]);
  const double M = std::sqrt(L * L + A * A + B * B);
  return {M, M > 0 ? pm::acosd(L / M) : 0.0, pm::atan2d(B, A)};
}

glm::vec3 msh_to_rgb(Msh c) {
  const double L = c.m * pm::cosd(c.s), A = c.m * pm::sind(c.s) * pm::cosd(c.h), B = c.m * pm::sind(c.s) * pm::sind(c.h);
  const double fy = (L + 16) / 116, fx = fy + A / 500, fz = fy - B / 200;
  auto inv = [](double f) { return f * f * f > 0.008856 ? f * f * f : (f - 16.0 / 116.0) / 7.787; };
  const double X = inv(fx) * kWhite[0], Y = inv(fy) * kWhite[1], Z = inv(fz) * kWhite[2];
  const double r = 3.2406 * X - 1.5372 * Y - 0.4986 * Z, g = -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
               b = 0.0557 * X - 0.2040 * Y + 1.0570 * Z;
  auto out = [](double v) { return float(std::clamp(to_srgb(std::clamp(v, 0.0, 1.0)), 0.0, 1.0)); };
  return {out(r), out(g), out(b)};
}

double adjust_hue(Msh c, double m_unsat) {
  if (c.m >= m_unsat) return c.h;
  const double spin = c.s * std::sqrt(m_unsat * m_unsat - c.m * c.m) / (c.m * pm::sind(c.s));
  return c.h > -pm::kPi / 3 ? c.h + spin : c.h - spin;
}

glm::vec3 diverging_at(glm::vec3 lo, glm::vec3 hi, double t) {
  Msh a = rgb_to_msh(lo), b = rgb_to_msh(hi);
  if (a.s > 0.05 && b.s > 0.05 && std::fabs(a.h - b.h) > pm::kPi / 3) {
    const double mid = std::max({a.m, b.m, 88.0});
    if (t < 0.5) {
      b = {mid, 0, 0};
      t = 2 * t;
    } else {
      a = {mid, 0, 0};
      t = 2 * t - 1;
    }
  }
  if (a.s < 0.05 && b.s > 0.05)
    a.h = adjust_hue(b, a.m);
  else if (b.s < 0.05 && a.s > 0.05)
    b.h = adjust_hue(a, b.m);
  return msh_to_rgb({(1 - t) * a.m + t * b.m, (1 - t) * a.s + t * b.s, (1 - t) * a.h + t * b.h});
}

}  // namespace

ColorMap::ColorMap(std::vector<std::pair<float, glm::vec3>> points) : points_(std::move(points)) {
  if (points_.size() < 2) throw std::invalid_argument("a colour map needs at least two control points");
  if (points_.front().first != 0.0f || points_.back().first != 1.0f)
    throw std::invalid_argument("colour map control points must run from 0 to 1");
  for (size_t i = 1; i < points_.size(); ++i)
    if (!(points_[i].first > points_[i - 1].first))
      throw std::invalid_argument("colour map control points must be strictly increasing");
  for (const auto& p : points_)
    for (int c = 0; c < 3; ++c)
      if (!(p.second[c] >= 0 && p.second[c] <= 1)) throw std::invalid_argument("colour map colours must be in [0, 1]");
}

ColorMap ColorMap::diverging(glm::vec3 low, glm::vec3 high) {
  ColorMap m;
  m.diverging_ = true;
  m.low_ = low;
  m.high_ = high;
  return m;
}

std::vector<std::string> ColorMap::names() {
  return {"grey", "cold-to-hot", "hot-to-cold", "magenta-yellow", "viridis", "cool-to-warm", "heat"};
}

ColorMap ColorMap::named(const std::string& name) {
  if (name == "grey" || name == "gray") return ColorMap({{0.0f, {0, 0, 0}}, {1.0f, {1, 1, 1}}});
  const std::vector<std::pair<float, glm::vec3>> cold_to_hot = {
      {0.0f, {0, 0, 1}}, {0.2f, {0, 1, 1}}, {0.4f, {0, 1, 0}}, {0.6f, {1, 1, 0}}, {0.8f, {1, 0, 0}}, {1.0f, {1, 1, 1}}};
  if (name == "cold-to-hot") return ColorMap(cold_to_hot);
  if (name == "hot-to-cold") {
    std::vector<std::pair<float, glm::vec3>> r;
    for (auto it = cold_to_hot.rbegin(); it != cold_to_hot.rend(); ++it) r.push_back({1.0f - it->first, it->second});
    r.front().first = 0.0f;
    return ColorMap(r);
  }
  if (name == "magenta-yellow") return ColorMap({{0.0f, {1, 0, 1}}, {1.0f, {1, 1, 0}}});
  // Black, red, yellow, white: the thesis's map for coloured noise (8.4).
  if (name == "heat") return ColorMap({{0.0f, {0, 0, 0}}, {1.0f / 3, {1, 0, 0}}, {2.0f / 3, {1, 1, 0}}, {1.0f, {1, 1, 1}}});
  if (name == "viridis") {
    const unsigned v[10] = {0x440154, 0x482878, 0x3e4a89, 0x31688e, 0x26828e,
                            0x1f9e89, 0x35b779, 0x6dcd59, 0xb4de2c, 0xfde725};
    std::vector<std::pair<float, glm::vec3>> p;
    for (int i = 0; i < 10; ++i) p.push_back({i == 9 ? 1.0f : float(i) / 9.0f, hex(v[i])});
    return ColorMap(p);
  }
  if (name == "cool-to-warm")
    return diverging({0.231373f, 0.298039f, 0.752941f}, {0.705882f, 0.0156863f, 0.14902f});
  std::string all;
  for (const auto& n : names()) all += (all.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown colour map '" + name + "' (known: " + all + ")");
}

glm::vec3 ColorMap::at(float t) const {
  if (!(t >= 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  if (diverging_) return diverging_at(low_, high_, t);
  if (points_.empty()) return {0, 0, 0};
  size_t i = 1;
  while (i + 1 < points_.size() && t > points_[i].first) ++i;
  const auto& a = points_[i - 1];
  const auto& b = points_[i];
  const float u = (t - a.first) / (b.first - a.first);
  return a.second * (1.0f - u) + b.second * u;
}

TransferFunction::TransferFunction(ColorMap colors, float lo, float hi, std::vector<std::pair<float, float>> opacity)
    : colors_(std::move(colors)), lo_(lo), hi_(hi), opacity_(std::move(opacity)) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi >= lo))
    throw std::invalid_argument("transfer function range needs finite lo <= hi");
  for (size_t i = 1; i < opacity_.size(); ++i)
    if (!(opacity_[i].first > opacity_[i - 1].first))
      throw std::invalid_argument("opacity control points must be strictly increasing in value");
  for (const auto& p : opacity_)
    if (!(p.second >= 0 && p.second <= 1)) throw std::invalid_argument("opacities must be in [0, 1]");
}

glm::vec4 TransferFunction::operator()(float v) const {
  const float t = hi_ > lo_ ? (v - lo_) / (hi_ - lo_) : 0.5f;
  const glm::vec3 c = colors_.at(t);
  float a = 1.0f;
  if (!opacity_.empty()) {
    if (!(v > opacity_.front().first))
      a = opacity_.front().second;
    else if (v >= opacity_.back().first)
      a = opacity_.back().second;
    else {
      size_t i = 1;
      while (v > opacity_[i].first) ++i;
      const auto& p = opacity_[i - 1];
      const auto& q = opacity_[i];
      const float u = (v - p.first) / (q.first - p.first);
      a = p.second * (1.0f - u) + q.second * u;
    }
  }
  return {c, a};
}

glm::vec3 rgb_to_hsv(glm::vec3 c) {
  const float mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  const float d = mx - mn;
  float h = 0;
  if (d > 0) {
    if (mx == c.r)
      h = (c.g - c.b) / d;
    else if (mx == c.g)
      h = 2 + (c.b - c.r) / d;
    else
      h = 4 + (c.r - c.g) / d;
    h /= 6;
    if (h < 0) h += 1;
  }
  return {h, mx > 0 ? d / mx : 0.0f, mx};
}

glm::vec3 hsv_to_rgb(glm::vec3 hsv) { return detail::hsv_to_rgb(hsv); }

glm::vec3 jitter_hsv(glm::vec3 hsv, glm::vec3 delta) { return detail::jitter_hsv(hsv, delta); }

}  // namespace refsplat
