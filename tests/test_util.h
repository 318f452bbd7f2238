// Helpers shared by the tests: a seeded random DrawList generator and small
// rendering shortcuts.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "raster/drawlist.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "util/splitmix64.h"

namespace refsplat::test {

// Random test inputs, the same on every platform (util/splitmix64.h).
struct Rng : SplitMix64 {
  float range(float lo, float hi) { return lo + float(uniform()) * (hi - lo); }
  int index(int n) { return int(next_u64() % uint64_t(n)); }
  bool coin(double p = 0.5) { return uniform() < p; }
};

// A random DrawList mixing every primitive kind and state class: textured
// and untextured triangles and quads (some perspective), smooth and aliased
// lines of several widths, points, all blend factors, depth funcs, alpha
// tests, env modes, filters and wraps, and clears.
DrawList random_drawlist(uint64_t seed, int width, int height, int primitives);

// Renders dl into a new framebuffer of the given format.
Framebuffer render(const DrawList& dl, ColorFormat format = ColorFormat::Float32, const RasterOptions& opt = {});

bool same_pixels(const Framebuffer& a, const Framebuffer& b);

// The first pixel where two framebuffers differ, as "x,y: a vs b" (or "").
std::string first_difference(const Framebuffer& a, const Framebuffer& b);

// The DrawList cut after its first `primitives` primitives, counted as its
// commands store them (a triangle, a quad, a line or a point each); state
// changes, textures and clears before the cut are kept.
DrawList drawlist_prefix(const DrawList& dl, uint64_t primitives);

// Every raster tier, for tests that run them against each other.
constexpr RasterPath kAllPaths[] = {RasterPath::Reference, RasterPath::Scalar, RasterPath::Simd, RasterPath::Wide};

// Renders dl under options a and b. When the framebuffers agree (colour and
// depth, byte for byte) returns "". Otherwise bisects the DrawList to the
// first primitive after which they differ, writes that prefix's two images
// and a difference image (differing pixels red over a dimmed copy of a) as
// NAME-a.png, NAME-b.png, NAME-diff.png into the test output directory
// (REFSPLAT_TEST_OUTPUT, else GoogleTest's temporary directory), and
// returns what it found: the command, its primitive, the first pixel.
std::string compare_renders(const DrawList& dl, ColorFormat format, const RasterOptions& a, const RasterOptions& b,
                            const std::string& name);

// The same for any two renderers (for testing the bisection itself).
using Renderer = std::function<Framebuffer(const DrawList&)>;
std::string compare_renderers(const DrawList& dl, const Renderer& a, const Renderer& b, const std::string& name);

// compare_renders() of every tier against the reference, with `base`'s
// other options; "" when all agree.
std::string compare_tiers(const DrawList& dl, ColorFormat format, const std::string& name, RasterOptions base = {});

}  // namespace refsplat::test
