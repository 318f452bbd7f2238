// The one place where refsplat calls transcendental functions for anything
// that reaches a pixel (DESIGN.md, determinism contract 3). Today each
// function evaluates the C library's double-precision version and rounds to
// float: glibc's double sin, cos, tan, exp, log, pow, atan2 are correctly
// rounded or within 1 ulp of double, so the float results agree across libm
// builds in all but vanishingly rare halfway cases. Should a platform differ,
// this header is where a pinned implementation goes.
#pragma once

#include <cmath>

namespace refsplat::pm {

inline float sin(float x) { return float(std::sin(double(x))); }
inline float cos(float x) { return float(std::cos(double(x))); }
inline float tan(float x) { return float(std::tan(double(x))); }
inline float exp(float x) { return float(std::exp(double(x))); }
inline float log(float x) { return float(std::log(double(x))); }
inline float pow(float x, float y) { return float(std::pow(double(x), double(y))); }
inline float atan2(float y, float x) { return float(std::atan2(double(y), double(x))); }
inline float cbrt(float x) { return float(std::cbrt(double(x))); }
// sqrt is correctly rounded by IEEE 754 and needs no pinning.
inline float sqrt(float x) { return std::sqrt(x); }

inline double sind(double x) { return std::sin(x); }
inline double cosd(double x) { return std::cos(x); }
inline double tand(double x) { return std::tan(x); }
inline double atan2d(double y, double x) { return std::atan2(y, x); }
inline double acosd(double x) { return std::acos(x); }
inline double expd(double x) { return std::exp(x); }
inline double logd(double x) { return std::log(x); }
inline double powd(double x, double y) { return std::pow(x, y); }
inline double cbrtd(double x) { return std::cbrt(x); }

constexpr double kPi = 3.14159265358979323846;

}  // namespace refsplat::pm
