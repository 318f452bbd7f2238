// Cameras: look-at, orthographic or perspective, with the image size and the
// GL window mapping; an orbit helper for animations; the view-space
// transform of vectors (thesis 6.3).
#pragma once

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace refsplat {

enum class Projection { Orthographic, Perspective };

// A point in GL window coordinates: x, y in pixels (origin bottom-left), z
// in [0, 1] between the near and far planes, q = 1/w (1 for orthographic).
struct WindowPoint {
  double x, y, z, q;
  bool in_front;  // in front of the eye (w > 0)
};

class Camera {
 public:
  // Throws std::invalid_argument for a degenerate frame (eye == target, up
  // parallel to the view direction), sizes outside 1..16384, or bad planes.
  Camera(glm::dvec3 eye, glm::dvec3 target, glm::dvec3 up, Projection projection, int width, int height);

  // Orthographic: the world-space height of the view; perspective: the
  // vertical field of view in degrees (0, 180).
  Camera& set_ortho_height(double h);
  Camera& set_fovy_degrees(double deg);
  Camera& set_clip_planes(double near_distance, double far_distance);
  // Fits the box: the ortho height (or nothing for perspective) and the clip
  // planes so that the whole box is visible and inside [near, far].
  Camera& frame_box(glm::dvec3 lower, glm::dvec3 upper, double margin = 1.05);

  // The camera orbited about the target around the up vector by
  // 360 * frame / frames degrees (frame `frames` equals frame 0).
  Camera orbited(int frame, int frames) const;

  const glm::dvec3& eye() const { return eye_; }
  const glm::dvec3& target() const { return target_; }
  const glm::dvec3& up() const { return up_; }
  Projection projection() const { return projection_; }
  int width() const { return width_; }
  int height() const { return height_; }
  double ortho_height() const { return ortho_height_; }
  double fovy_degrees() const { return fovy_deg_; }
  double near_distance() const { return near_; }
  double far_distance() const { return far_; }

  // Unit vector from the eye towards the target.
  glm::dvec3 direction() const { return forward_; }
  glm::dmat4 view_matrix() const;
  glm::dmat4 projection_matrix() const;
  // Inline: a generator projects every corner of every splat, and a call
  // handed each point back through memory.
  WindowPoint to_window(const glm::dvec3& world) const;
  // to_window(world).in_front without the projection, for culling.
  bool in_front(const glm::dvec3& world) const;
  // A world-space vector in view space (x right, y up, z towards the
  // viewer): the rotation part of the view transform only.
  glm::dvec3 to_view_vector(const glm::dvec3& v) const;
  // The view-space basis in world space.
  const glm::dvec3& right() const { return right_; }
  const glm::dvec3& true_up() const { return true_up_; }
  // World units per pixel at a point (for sizing splats in perspective).
  double pixels_per_world_unit(const glm::dvec3& world) const;
  // Distance along the view direction (orthographic) or from the eye
  // (perspective): the depth used to sort splat centres.
  double sort_depth(const glm::dvec3& world) const;

 private:
  void update();
  void update_projection();  // caches the focal factor (one tan per change, not per point)
  void update_window();      // caches to_window()'s terms that do not depend on the point

  glm::dvec3 eye_, target_, up_;
  Projection projection_;
  int width_, height_;
  double ortho_height_ = 2.0, fovy_deg_ = 30.0, near_ = 0.01, far_ = 100.0;
  glm::dvec3 forward_, right_, true_up_;
  double focal_ = 1.0;  // 1 / tan(fovy / 2)
  // to_window()'s terms, each computed as to_window() once computed it per
  // point, so the bits are the same: the aspect's division and f / aspect
  // were two of a perspective point's seven divisions.
  struct WindowTerms {
    double nx_scale;        // perspective: f / aspect; orthographic: t * aspect
    double ny_scale;        // perspective: f; orthographic: t = ortho height / 2
    double sum, product;    // far + near; 2 * far * near
    double range;           // far - near
  } terms_{};
};

inline WindowPoint Camera::to_window(const glm::dvec3& world) const {
  // View space directly from the basis (the same as view_matrix()).
  const glm::dvec3 d = world - eye_;
  const double vx = glm::dot(d, right_), vy = glm::dot(d, true_up_), vz = -glm::dot(d, forward_);
  double nx, ny, nz, w;
  if (projection_ == Projection::Orthographic) {
    nx = vx / terms_.nx_scale;
    ny = vy / terms_.ny_scale;
    nz = (-2 * vz - terms_.sum) / terms_.range;
    w = 1;
  } else {
    w = -vz;
    const double cz = (-terms_.sum * vz - terms_.product) / terms_.range;
    nx = terms_.nx_scale * vx / w;
    ny = terms_.ny_scale * vy / w;
    nz = cz / w;
  }
  WindowPoint p;
  p.x = (nx + 1) * 0.5 * width_;
  p.y = (ny + 1) * 0.5 * height_;
  p.z = (nz + 1) * 0.5;
  p.q = 1 / w;
  p.in_front = w > 0;
  return p;
}

}  // namespace refsplat
