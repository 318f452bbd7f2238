// Golden hashes: any change to what the raster core draws changes these, and
// must be explained in the commit that updates them. The hash covers the
// colour and depth planes (io/image_hash.h).
#include <gtest/gtest.h>

#include "demo/demo_drawlist.h"
#include "io/image_hash.h"
#include "test_util.h"

using namespace refsplat;

namespace {

std::string hash_of(const DrawList& dl, ColorFormat f) { return hex64(hash_framebuffer(test::render(dl, f))); }

TEST(Golden, DemoScene) {
  const DrawList dl = make_demo_drawlist(256, 256);
  // 50ef8fcc: the spiral's ends through pm::cos / pm::sin (libm's cosf and sinf,
  // which no pinning covers, gave 22f6fab6); the 8-bit image is unchanged.
  EXPECT_EQ(hash_of(dl, ColorFormat::Float32), "50ef8fcc97d52069");
  EXPECT_EQ(hash_of(dl, ColorFormat::Unorm8), "89f1d5daa21674b1");
}

TEST(Golden, RandomStream) {
  const DrawList dl = test::random_drawlist(42, 96, 64, 1500);
  // f750fb57 / f560a574: perspective triangles whose min and mag filters
  // differ choose the filter per fragment (GL 1.5 3.8.8), not once from
  // vertex 0 (9684daaf / e44e84ee); nothing else of the stream changed.
  // d51706e2: smooth lines longer than 64 pixels find their pixels'
  // offsets in double (coverage errors of up to 1e-6 gone; the 8-bit image
  // rounds to the same bytes); checked by turning it off: f750fb57 returns.
  EXPECT_EQ(hash_of(dl, ColorFormat::Float32), "d51706e208e929d7");
  EXPECT_EQ(hash_of(dl, ColorFormat::Unorm8), "f560a574f1eb6030");
}

}  // namespace
