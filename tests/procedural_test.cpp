// The procedural test fields against independent evaluations.
#include <gtest/gtest.h>

#include <cmath>

#include "volume/derived.h"
#include "volume/procedural.h"

using namespace refsplat;

namespace {

// The tornado written out again from DESIGN.md, independently of the library.
void tornado_reference(double x, double y, double z, double time, double out[3]) {
  double xc = 0.5 + 0.1 * sin(0.04 * time + 10 * z);
  double yc = 0.5 + 0.1 * cos(0.03 * time + 3 * z);
  double r = 0.1 + 0.4 * z * z + 0.1 * z * sin(8 * z);
  double r2 = 0.2 + 0.1 * z;
  double D = hypot(x - xc, y - yc);
  double q = fabs(r - D);
  if (q > r2)
    q = 0.8 - q;
  else
    q = 1.0;
  double z0 = 0.1 * (0.1 - D * z);
  if (z0 < 0) z0 = 0;
  double Dp = sqrt(D * D + z0 * z0);
  q = (r + r2 - Dp) * q / (Dp + 1e-11) / (1 + z);
  out[0] = q * (y - yc) + 0.1 * (x - xc);
  out[1] = -q * (x - xc) + 0.1 * (y - yc);
  out[2] = q * z0;
}

TEST(Tornado, MatchesTheFormulaAtChosenPoints) {
  for (double time : {0.0, 17.0}) {
    const int n = 17;
    const Volume v = tornado_volume(n, time);
    const Field& vel = v.field("velocity");
    for (auto [i, j, k] : {std::array{0, 0, 0}, {8, 8, 8}, {16, 3, 11}, {5, 12, 16}, {9, 7, 1}, {13, 13, 0}}) {
      double ref[3];
      tornado_reference(i / 16.0, j / 16.0, k / 16.0, time, ref);
      const glm::vec3 got = vel.vector(v.grid().index(i, j, k));
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], ref[c], 1e-6 * (1 + std::fabs(ref[c]))) << i << " " << j << " " << k;
    }
  }
}

TEST(Tornado, MagnitudesInTheExpectedRange) {
  const Volume v = tornado_volume(32);
  const auto r = value_range(v.field("magnitude"));
  ASSERT_TRUE(r);
  // No point is still (the 0.1 radial term), none explodes near the core
  // (the 1e-11 and z0 terms keep q bounded).
  EXPECT_GT(r->first, 0.01f);
  EXPECT_LT(r->first, 0.05f);
  EXPECT_GT(r->second, 0.25f);
  EXPECT_LT(r->second, 0.5f);
  std::printf("[ tornado 32^3 |v| in [%.4f, %.4f] ]\n", r->first, r->second);
}

TEST(Gravity, FieldIsMinusTheGradientOfThePotential) {
  const Volume v = gravity_volume(24);
  const Field grad = gradient(v.grid(), v.field("potential"));
  const Field& g = v.field("gravity");
  // Away from the masses the numeric gradient matches the analytic field.
  const int i = 20, j = 4, k = 18;
  const size_t p = v.grid().index(i, j, k);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(-grad.vector(p)[c], g.vector(p)[c], 0.02 * std::fabs(g.vector(p)[c]) + 1e-3);
}

TEST(Sines, ValuesAndGradient) {
  SinesParams s;
  s.terms = {{2.0, {1, 0, 0}, 0.0}};
  const Volume v = sines_volume(9, s);
  const Field& f = v.field("sines");
  EXPECT_NEAR(f.data[v.grid().index(2, 0, 0)], 2.0f, 1e-6f);  // x = 1/4: 2 sin(pi/2)
  EXPECT_NEAR(v.field("sines_gradient").vector(v.grid().index(0, 3, 3)).x, float(2 * 2 * M_PI), 1e-4f);
  EXPECT_THROW(sines_volume(1), std::invalid_argument);
}

}  // namespace
