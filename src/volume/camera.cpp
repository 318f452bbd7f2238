#include "volume/camera.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "util/pinned_math.h"

namespace refsplat {

Camera::Camera(glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up, Projection projection, int width, int height)
    : eye_(eye), target_(target), up_(up), projection_(projection), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 1..16384");
  update();
  update_projection();
}

void Camera::update_projection() {
  focal_ = 1.0 / pm::tand(fovy_deg_ * pm::kPi / 360.0);
  update_window();
}

void Camera::update_window() {
  const double aspect = double(width_) / double(height_);
  if (projection_ == Projection::Orthographic) {
    const double t = ortho_height_ / 2;
    terms_.nx_scale = t * aspect;
    terms_.ny_scale = t;
  } else {
    terms_.nx_scale = focal_ / aspect;
    terms_.ny_scale = focal_;
  }
  terms_.sum = far_ + near_;
  terms_.product = 2 * far_ * near_;
  terms_.range = far_ - near_;
}

void Camera::update() {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(eye_[a]) || !std::isfinite(target_[a]) || !std::isfinite(up_[a]))
      throw std::invalid_argument("camera eye, target and up must be finite");
  const glm::dvec3 f = target_ - eye_;
  const double len = glm::length(f);
  if (!(len > 0)) throw std::invalid_argument("camera eye and target coincide");
  forward_ = f / len;
  glm::dvec3 r = glm::cross(forward_, up_);
  const double rl = glm::length(r);
  if (!(rl > 1e-12 * glm::length(up_)) || !(glm::length(up_) > 0))
    throw std::invalid_argument("camera up vector is zero or parallel to the view direction");
  right_ = r / rl;
  true_up_ = glm::cross(right_, forward_);
}

Camera& Camera::set_ortho_height(double h) {
  if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("orthographic height must be positive");
  ortho_height_ = h;
  update_window();
  return *this;
}

Camera& Camera::set_fovy_degrees(double deg) {
  if (!(deg > 0 && deg < 180)) throw std::invalid_argument("field of view must be in (0, 180) degrees");
  fovy_deg_ = deg;
  update_projection();
  return *this;
}

Camera& Camera::set_clip_planes(double n, double f) {
  if (!std::isfinite(n) || !std::isfinite(f) || !(f > n) || (projection_ == Projection::Perspective && !(n > 0)))
    throw std::invalid_argument("clip planes need near < far (and near > 0 in perspective)");
  near_ = n;
  far_ = f;
  update_window();
  return *this;
}

Camera& Camera::frame_box(glm::dvec3 lower, glm::dvec3 upper, double margin) {
  const glm::dvec3 c = 0.5 * (lower + upper);
  const double radius = 0.5 * glm::length(upper - lower) * margin;
  const double d = glm::dot(c - eye_, forward_);
  const double aspect = double(width_) / double(height_);
  if (projection_ == Projection::Orthographic) {
    ortho_height_ = 2 * radius / std::min(1.0, aspect);
    near_ = d - radius;
    far_ = d + radius;
  } else {
    near_ = std::max(d - radius, 1e-3 * radius);
    far_ = std::max(d + radius, near_ * 2);
  }
  update_window();
  return *this;
}

Camera Camera::orbited(int frame, int frames) const {
  if (frames < 1) throw std::invalid_argument("an orbit needs at least one frame");
  const double angle = 2 * pm::kPi * double(frame % frames) / double(frames);
  // Rodrigues' rotation of (eye - target) about the unit up axis.
  const glm::dvec3 k = glm::normalize(up_), v = eye_ - target_;
  const double c = pm::cosd(angle), s = pm::sind(angle);
  const glm::dvec3 rotated = v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1 - c);
  Camera out = *this;
  out.eye_ = target_ + rotated;
  out.update();
  return out;
}

glm::dmat4 Camera::view_matrix() const {
  glm::dmat4 m(1.0);
  for (int a = 0; a < 3; ++a) {
    m[a][0] = right_[a];
    m[a][1] = true_up_[a];
    m[a][2] = -forward_[a];
  }
  m[3][0] = -glm::dot(right_, eye_);
  m[3][1] = -glm::dot(true_up_, eye_);
  m[3][2] = glm::dot(forward_, eye_);
  return m;
}

glm::dmat4 Camera::projection_matrix() const {
  const double aspect = double(width_) / double(height_);
  glm::dmat4 p(0.0);
  if (projection_ == Projection::Orthographic) {
    const double t = ortho_height_ / 2, r = t * aspect;
    p[0][0] = 1 / r;
    p[1][1] = 1 / t;
    p[2][2] = -2 / (far_ - near_);
    p[3][2] = -(far_ + near_) / (far_ - near_);
    p[3][3] = 1;
  } else {
    const double f = focal_;
    p[0][0] = f / aspect;
    p[1][1] = f;
    p[2][2] = -(far_ + near_) / (far_ - near_);
    p[2][3] = -1;
    p[3][2] = -2 * far_ * near_ / (far_ - near_);
  }
  return p;
}

bool Camera::in_front(const glm::dvec3& world) const {
  // w of to_window(): -vz = dot(world - eye, forward) (negation is exact).
  return projection_ == Projection::Orthographic || glm::dot(world - eye_, forward_) > 0;
}

glm::dvec3 Camera::to_view_vector(const glm::dvec3& v) const {
  return {glm::dot(v, right_), glm::dot(v, true_up_), -glm::dot(v, forward_)};
}

double Camera::pixels_per_world_unit(const glm::dvec3& world) const {
  if (projection_ == Projection::Orthographic) return height_ / ortho_height_;
  const double depth = glm::dot(world - eye_, forward_);
  return depth > 0 ? focal_ * 0.5 * height_ / depth : 0.0;
}

double Camera::sort_depth(const glm::dvec3& world) const {
  if (projection_ == Projection::Orthographic) return glm::dot(world - eye_, forward_);
  return glm::length(world - eye_);
}

}  // namespace refsplat
