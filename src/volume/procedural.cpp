#include "volume/procedural.h"

#include "util/memory_limit.h"

#include <cmath>
#include <stdexcept>

#include "util/pinned_math.h"

namespace refsplat {

namespace {

Grid unit_cube_grid(int n) {
  if (n < 2) throw std::invalid_argument("a procedural field needs at least 2 points per axis");
  return Grid::regular({n, n, n}, {0, 0, 0}, glm::dvec3(1.0 / (n - 1)));
}

}  // namespace

glm::dvec3 tornado_velocity(double x, double y, double z, double time) {
  const double xc = 0.5 + 0.1 * pm::sind(0.04 * time + 10.0 * z);
  const double yc = 0.5 + 0.1 * pm::cosd(0.03 * time + 3.0 * z);
  const double r = 0.1 + 0.4 * z * z + 0.1 * z * pm::sind(8.0 * z);
  const double r2 = 0.2 + 0.1 * z;
  const double D = std::sqrt((x - xc) * (x - xc) + (y - yc) * (y - yc));
  double q = std::fabs(r - D);
  q = q > r2 ? 0.8 - q : 1.0;  // the jump is part of the original field
  const double z0 = std::max(0.0, 0.1 * (0.1 - D * z));
  const double Dp = std::sqrt(D * D + z0 * z0);
  q = (r + r2 - Dp) * q / (Dp + 1e-11) / (1.0 + z);
  return {q * (y - yc) + 0.1 * (x - xc), -q * (x - xc) + 0.1 * (y - yc), q * z0};
}

Volume tornado_volume(int n, double time) {
  Volume vol(unit_cube_grid(n));
  const size_t count = vol.grid().point_count();
  std::vector<float> v(3 * count), mag(count);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const size_t p = vol.grid().index(i, j, k);
        const glm::dvec3 u = tornado_velocity(double(i) / (n - 1), double(j) / (n - 1), double(k) / (n - 1), time);
        for (int c = 0; c < 3; ++c) v[3 * p + size_t(c)] = float(u[c]);
        mag[p] = float(std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z));
      }
  vol.add_vector("velocity", std::move(v));
  vol.add_scalar("magnitude", std::move(mag));
  return vol;
}

Volume gravity_volume(int n, const GravityParams& params) {
  if (!(params.softening > 0)) throw std::invalid_argument("gravity softening must be positive");
  Volume vol(unit_cube_grid(n));
  const size_t count = vol.grid().point_count();
  std::vector<float> phi(count), g(3 * count);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const size_t p = vol.grid().index(i, j, k);
        const glm::dvec3 x = vol.grid().position(i, j, k);
        double potential = 0;
        glm::dvec3 acc(0);
        for (const PointMass& m : params.masses) {
          const glm::dvec3 d = x - m.position;
          const double r2 = d.x * d.x + d.y * d.y + d.z * d.z + params.softening * params.softening;
          const double inv = 1.0 / std::sqrt(r2);
          potential -= m.mass * inv;
          acc -= m.mass * inv * inv * inv * d;  // -grad phi
        }
        phi[p] = float(potential);
        for (int c = 0; c < 3; ++c) g[3 * p + size_t(c)] = float(acc[c]);
      }
  vol.add_scalar("potential", std::move(phi));
  vol.add_vector("gravity", std::move(g));
  return vol;
}

Volume sines_volume(int n, const SinesParams& params) {
  Volume vol(unit_cube_grid(n));
  const size_t count = vol.grid().point_count();
  std::vector<float> f(count), grad(3 * count);
  const double two_pi = 2.0 * pm::kPi;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const size_t p = vol.grid().index(i, j, k);
        const glm::dvec3 x = vol.grid().position(i, j, k);
        double v = 0;
        glm::dvec3 gr(0);
        for (const SineTerm& t : params.terms) {
          const double arg = two_pi * (t.frequency.x * x.x + t.frequency.y * x.y + t.frequency.z * x.z) + t.phase;
          v += t.amplitude * pm::sind(arg);
          gr += t.amplitude * pm::cosd(arg) * two_pi * t.frequency;
        }
        f[p] = float(v);
        for (int c = 0; c < 3; ++c) grad[3 * p + size_t(c)] = float(gr[c]);
      }
  vol.add_scalar("sines", std::move(f));
  vol.add_vector("sines_gradient", std::move(grad));
  return vol;
}

Volume procedural_volume(const std::string& name, int n, double time) {
  if (n < 2 || n > 1024) throw std::invalid_argument("data.size must be in 2..1024");
  // A vector and its magnitude, and the octree's share: about 24 bytes a point.
  check_memory(24.0 * double(n) * double(n) * double(n),
               "a procedural " + name + " volume of " + std::to_string(n) + "^3 points");
  if (name == "tornado") return tornado_volume(n, time);
  if (name == "gravity") return gravity_volume(n);
  if (name == "sines") return sines_volume(n);
  throw std::invalid_argument("unknown procedural field '" + name + "' (known: tornado, gravity, sines)");
}

}  // namespace refsplat
