#include "conformance/tolerance.h"

#include <stdexcept>

namespace refsplat::conformance {
namespace {

// Measured with `refsplat suite run DIR --gl` on Mesa 22.3.6 (llvmpipe;
// softpipe with GALLIUM_DRIVER=softpipe), EGL and OSMesa giving the same
// bytes, on the project's machine kind: the worst case of each class. The
// fail limits sit above the worse driver with a margin; the warn limits at
// it, so a warning means "passes, but differs more than Mesa does".
const char* kSource = "refsplat suite run --gl, suite version 1, Mesa 22.3.6 llvmpipe and softpipe (x86-64)";

std::vector<ToleranceClass> make_classes() {
  return {
      {"texture-linear", "LINEAR filter weights and the texture environment's arithmetic may be fixed point (llvmpipe lerps with 8-bit weights)",
       {{3, 0, 0}, {1, 8, 4.4}},
       {{"llvmpipe", 3, 4.315, 0.000}, {"softpipe", 1, 0.000, 0.000}},
       kSource},
      {"texture-nearest", "where s or t falls on a texel boundary the interpolated coordinate's precision picks either texel (GL 1.5 3.8.8); the environment's arithmetic as for LINEAR",
       {{1, 7.5, 5.1}, {3, 5, 3.5}},
       {{"llvmpipe", 237, 5.078, 0.911}, {"softpipe", 237, 3.429, 3.429}},
       kSource},
      {"blend", "blending may be done in fixed point; the result is within a rounding step (GL 1.5 4.1.8)",
       {{1, 0, 0}},
       {{"llvmpipe", 1, 0.000, 0.000}, {"softpipe", 1, 0.000, 0.000}},
       kSource},
      {"depth", "depth comparisons are exact at these depths; colours within a rounding step",
       {{1, 0, 0}},
       {{"llvmpipe", 1, 0.000, 0.000}, {"softpipe", 1, 0.000, 0.000}},
       kSource},
      {"alpha-test", "the alpha test compares the fragment's alpha with the reference; a fixed-point alpha may fall either side of 0.5 by one step",
       {{1, 0, 0}},
       {{"llvmpipe", 0, 0.000, 0.000}, {"softpipe", 0, 0.000, 0.000}},
       kSource},
      {"lines-aliased-width-1", "the diamond-exit rule allows deviations at a line's ends and near diamond corners (GL 1.5 3.4.1)",
       {{1, 4, 2.8}, {3, 4, 2.8}},
       {{"llvmpipe", 252, 1.349, 0.214}, {"softpipe", 255, 2.734, 2.722}},
       kSource},
      {"lines-aliased-wide", "wide aliased lines: GL replicates columns or rows, Mesa draws a quad (both allowed within 3.4.2's bounds)",
       {{1, 20, 16.7}, {3, 15, 10.9}},
       {{"llvmpipe", 255, 12.817, 7.288}, {"softpipe", 255, 16.620, 10.876}},
       kSource},
      {"lines-smooth", "anti-aliased lines: refsplat computes the exact coverage of the line's rectangle (GL 1.5 3.4.2), an implementation may approximate it",
       {{1, 30, 24.5}, {3, 15, 10.9}, {160, 0, 0}},
       {{"llvmpipe", 139, 24.408, 10.754}, {"softpipe", 138, 24.353, 10.718}},
       kSource},
      {"points", "aliased points: the square of side size around the point's centre (GL 1.5 3.3); llvmpipe is within a step, softpipe draws 8 % of the size-6 case's pixels differently",
       {{1, 12, 8.1}, {3, 12, 7.9}},
       {{"llvmpipe", 1, 0.000, 0.000}, {"softpipe", 255, 8.081, 7.886}},
       kSource},
      {"exact-rounding", "none: GL 1.5 2.14.9 converts a colour to the nearest 8-bit value",
       {{0, 0, 0}},
       {{"llvmpipe", 0, 0.000, 0.000}, {"softpipe", 0, 0.000, 0.000}},
       kSource},
      {"triangles", "triangles: an implementation snaps vertices to its sub-pixel grid (GL 1.5 3.5.1 leaves the precision open; llvmpipe uses 1/256 pixel), which moves a pixel centre that close to an edge to its other side; colours within a rounding step",
       {{1, 0.3, 0.15}},
       {{"llvmpipe", 176, 0.024, 0.024}, {"softpipe", 244, 0.122, 0.122}},
       kSource},
      {"splats-textured", "texture splats: LINEAR footprint textures (MODULATE) blended over each other, the rounding of each blend adding up where many overlap",
       {{1, 55, 42}, {3, 25, 17.7}, {20, 0, 0}},
       {{"llvmpipe", 14, 41.992, 17.621}, {"softpipe", 9, 32.953, 6.964}},
       kSource},
      {"splats-shaded", "constant, polygon and Gaussian-mesh splats: many blended triangles with interpolated colour and alpha",
       {{1, 55, 43.4}, {3, 30, 21.9}, {40, 0, 0}},
       {{"llvmpipe", 33, 43.378, 21.844}, {"softpipe", 19, 31.305, 4.114}},
       kSource},
      {"splats-icons", "textured splats with icon textures (Textured Splats, Noise Splats): LINEAR or NEAREST lookups and MODULATE or BLEND environments, blended",
       {{1, 65, 54.2}, {3, 45, 32.8}, {30, 0, 0}},
       {{"llvmpipe", 22, 54.175, 32.745}, {"softpipe", 12, 47.449, 20.642}},
       kSource},
      {"line-bundles-smooth", "Line Bundles' anti-aliased lines: the coverage model as lines-smooth, over thousands of short lines",
       {{1, 30, 22.4}, {3, 12, 7.8}, {40, 0, 0}},
       {{"llvmpipe", 25, 22.321, 7.721}, {"softpipe", 26, 19.824, 5.676}},
       kSource},
      {"line-bundles-aliased", "Line Bundles' aliased lines: the diamond-exit rule's freedom at the ends of thousands of short lines",
       {{1, 30, 22.5}, {3, 27, 20.3}, {160, 0, 0}},
       {{"llvmpipe", 51, 11.475, 3.320}, {"softpipe", 144, 22.430, 20.227}},
       kSource},
      {"hairs", "Hair Splats: anti-aliased lines over an opaque lit surface (depth test without depth writes)",
       {{1, 30, 22.8}, {3, 23, 17.1}, {120, 0, 0}},
       {{"llvmpipe", 93, 22.772, 17.084}, {"softpipe", 93, 22.723, 16.779}},
       kSource},
  };
}

}  // namespace

const std::vector<ToleranceClass>& tolerance_classes() {
  static const std::vector<ToleranceClass> classes = make_classes();
  return classes;
}

const ToleranceClass& tolerance_class(const std::string& name) {
  for (const ToleranceClass& c : tolerance_classes())
    if (c.name == name) return c;
  throw std::invalid_argument("unknown tolerance class '" + name + "'");
}

}  // namespace refsplat::conformance
