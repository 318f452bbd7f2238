// Procedural test fields, so that every technique can be shown without
// data: Crawfis's tornado (exactly as DESIGN.md gives it), a gravity field
// (point-mass potentials) and a sum of sines, standing for the thesis's
// "gravity" and "sine" test functions of chapter 8.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "volume/field.h"

namespace refsplat {

// The tornado on an n x n x n grid spanning the unit cube (spacing
// 1/(n-1)), at a time: a vector field "velocity" and its "magnitude".
Volume tornado_volume(int n, double time = 0.0);
// The formula at normalised coordinates (x, y, z) in [0, 1].
glm::dvec3 tornado_velocity(double x, double y, double z, double time);

struct PointMass {
  glm::dvec3 position;
  double mass;
};

struct GravityParams {
  std::vector<PointMass> masses{{{0.3, 0.35, 0.4}, 1.0}, {{0.7, 0.6, 0.55}, 0.6}, {{0.45, 0.75, 0.3}, 0.35}};
  double softening = 0.05;  // epsilon in 1 / sqrt(r^2 + epsilon^2)
};

// "potential" (scalar, phi = -sum m / sqrt(r^2 + eps^2)) and "gravity"
// (vector, g = -grad phi, analytic) on an n^3 grid spanning the unit cube.
Volume gravity_volume(int n, const GravityParams& params = {});

struct SineTerm {
  double amplitude;
  glm::dvec3 frequency;  // cycles across the unit cube, per axis
  double phase;          // radians
};

struct SinesParams {
  std::vector<SineTerm> terms{{1.0, {1, 0, 0}, 0.0}, {0.7, {0, 2, 1}, 0.5}, {0.5, {1.5, 1, 2.5}, 1.3}};
};

// "sines" (scalar, sum a sin(2 pi f.p + phase)) and "sines_gradient" (its
// analytic gradient) on an n^3 grid spanning the unit cube.
Volume sines_volume(int n, const SinesParams& params = {});

// A procedural volume by name ("tornado", "gravity", "sines") with default
// parameters, n points per axis (2..1024); time is the tornado's. Throws
// std::invalid_argument for an unknown name or size.
Volume procedural_volume(const std::string& name, int n, double time = 0.0);

}  // namespace refsplat
