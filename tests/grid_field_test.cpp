// Grids, fields, derived fields and bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"
#include "volume/derived.h"
#include "volume/field.h"
#include "volume/isosurface.h"
#include "volume/vertical.h"

using namespace refsplat;

namespace {

TEST(Grid, RegularAndRectilinearCoordinatesAndCells) {
  const Grid g = Grid::regular({4, 3, 2}, {1, 2, 3}, {0.5, 1, 2});
  EXPECT_EQ(g.point_count(), 24u);
  EXPECT_EQ(g.position(3, 2, 1), glm::dvec3(2.5, 4, 5));
  EXPECT_EQ(g.cell(0, 0)[0], 0.75);
  EXPECT_EQ(g.cell(0, 3)[1], 2.75);
  const Grid r = Grid::rectilinear({0, 1, 3, 7}, {10, 5, 0}, {2});
  EXPECT_FALSE(r.increasing(1));
  EXPECT_EQ(r.cell(0, 1)[0], 0.5);
  EXPECT_EQ(r.cell(0, 1)[1], 2.0);
  EXPECT_EQ(r.cell(1, 1)[0], 2.5);  // decreasing axis: (low, high) still ordered
  EXPECT_EQ(r.cell(1, 1)[1], 7.5);
  EXPECT_EQ(r.spacing_at(0, 2), 3.0);
  EXPECT_EQ(r.lower(), glm::dvec3(-0.5, -2.5, 1.5));
}

TEST(Grid, BadGridsAreRejected) {
  EXPECT_THROW(Grid::regular({0, 4, 4}), std::invalid_argument);
  EXPECT_THROW(Grid::regular({4, 4, -1}), std::invalid_argument);
  EXPECT_THROW(Grid::regular({70000, 1, 1}), std::invalid_argument);
  EXPECT_THROW(Grid::regular({4, 4, 4}, {0, 0, 0}, {1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(Grid::regular({4, 4, 4}, {0, 0, 0}, {1, std::nan(""), 1}), std::invalid_argument);
  EXPECT_THROW(Grid::rectilinear({0, 1, 1}, {0}, {0}), std::invalid_argument);  // not strictly monotonic
  EXPECT_THROW(Grid::rectilinear({0, 2, 1}, {0}, {0}), std::invalid_argument);
  EXPECT_THROW(Grid::rectilinear({}, {0}, {0}), std::invalid_argument);
  EXPECT_THROW(Grid::rectilinear({0, INFINITY}, {0}, {0}), std::invalid_argument);
}

// Pressure levels drawn as they are, evenly spaced, or as log-pressure.
TEST(Grid, VerticalAxisRemapping) {
  const Grid p = Grid::rectilinear({0, 2.5, 5}, {-1, 1}, {1000, 500, 100, 10});
  const Grid idx = remap_vertical(p, VerticalAxis::Index, 3, /*positive_down=*/true);
  EXPECT_FALSE(idx.is_regular());  // x and y were rectilinear input
  for (int k = 0; k < 4; ++k) EXPECT_EQ(idx.coord(2, k), 3.0 * k);
  EXPECT_EQ(idx.coord(0, 1), 2.5);
  EXPECT_EQ(idx.coord(1, 0), -1.0);
  const Grid lg = remap_vertical(p, VerticalAxis::Log, 2, /*positive_down=*/true);
  EXPECT_TRUE(lg.increasing(2));  // pressure falls with height: -ln p rises
  EXPECT_DOUBLE_EQ(lg.coord(2, 3) - lg.coord(2, 0), 2 * std::log(100.0));
  const Grid same = remap_vertical(p, VerticalAxis::Coordinate, 0.5);
  EXPECT_EQ(same.coord(2, 0), 500.0);
  EXPECT_FALSE(same.increasing(2));
  // A regular grid stays regular where z stays evenly spaced.
  const Grid r = Grid::regular({4, 3, 5}, {1, 2, 3}, {0.5, 0.5, 10});
  const Grid rs = remap_vertical(r, VerticalAxis::Coordinate, 0.1);
  ASSERT_TRUE(rs.is_regular());
  EXPECT_DOUBLE_EQ(rs.coord(2, 4), (3 + 40) * 0.1);
  EXPECT_EQ(rs.coord(0, 3), 2.5);
  EXPECT_TRUE(remap_vertical(r, VerticalAxis::Index, 1).is_regular());
  EXPECT_FALSE(remap_vertical(r, VerticalAxis::Log, 1).is_regular());
  // Bad requests are errors, not NaN coordinates.
  EXPECT_THROW(remap_vertical(Grid::regular({2, 2, 3}, {0, 0, -1}), VerticalAxis::Log, 1), std::invalid_argument);
  EXPECT_THROW(remap_vertical(p, VerticalAxis::Index, 0), std::invalid_argument);
  EXPECT_THROW(parse_vertical_axis("pressure"), std::invalid_argument);
}

// CF 4.3: up is drawn up in every mode, whichever way the data's z grows and
// whichever order its levels are stored in. The top level (the lowest
// pressure, or the greatest height) is drawn highest.
TEST(Grid, VerticalAxisIsUprightInEveryMode) {
  struct Axis {
    std::vector<double> z;
    bool positive_down;
    int top;  // the level that is highest in the world
  };
  const Axis axes[] = {
      {{1000, 850, 500, 200}, true, 3},  // pressure, surface first (nc4uvt.nc)
      {{200, 500, 850, 1000}, true, 0},  // pressure, top first (GFS)
      {{0, 1000, 3000, 9000}, false, 3}, // height, ground first
      {{9000, 3000, 1000, 0}, false, 0}, // height, top first
  };
  for (const Axis& a : axes)
    for (VerticalAxis mode : {VerticalAxis::Coordinate, VerticalAxis::Index, VerticalAxis::Log}) {
      if (mode == VerticalAxis::Log && (!a.positive_down || a.z[0] == 0 || a.z[3] == 0)) continue;  // log-pressure only
      const Grid g = remap_vertical(Grid::rectilinear({0, 1}, {0, 1}, a.z), mode, 1.0, a.positive_down);
      for (int k = 0; k < 4; ++k) {
        if (k == a.top) continue;
        EXPECT_GT(g.coord(2, a.top), g.coord(2, k)) << "mode " << int(mode) << " z0 " << a.z[0];
      }
    }
}

// A global longitude (0 .. 357.5 by 2.5) is periodic: gradients at its ends
// are central across the seam, and an isosurface closes across it.
TEST(Grid, PeriodicLongitudeWrapsGradientsAndIsosurfaces) {
  const int nx = 144;
  Grid g = Grid::regular({nx, 2, 3}, {0, 0, 0}, {2.5, 1, 1});
  EXPECT_THROW(Grid(g).set_period(0, 350.0), std::invalid_argument);  // the steps go round 360
  EXPECT_THROW(Grid(g).set_period(1, 2.0), std::invalid_argument);    // too few nodes
  g.set_period(0, 360.0);
  EXPECT_EQ(g.coord_after(0, nx - 1), 360.0);
  EXPECT_EQ(g.coord_before(0, 0), -2.5);
  EXPECT_EQ(g.coord_after(0, 3), g.coord(0, 4));
  const double k = 2 * M_PI / 360, h = 2.5;
  std::vector<float> s(g.point_count());
  for (size_t p = 0; p < s.size(); ++p) s[p] = float(std::cos(k * g.coord(0, int(p % nx))));
  Volume v(g);
  const Field grad = gradient(g, v.add_scalar("s", s));
  // Central differences give -sin(k x) sin(k h) / h everywhere, seam
  // included: 0 at x = 0, where a one-sided difference gives -k^2 h / 2.
  EXPECT_NEAR(grad.data[0], 0.0, 1e-7);
  EXPECT_NEAR(grad.data[3 * size_t(nx - 1)], -std::sin(k * 357.5) * std::sin(k * h) / h, 1e-7);
  // cos(k x) = 0.5 crosses the seam: the cells across it are cut too.
  const TriangleMesh m = isosurface(g, v.field("s"), 0.99999f);
  bool across = false;
  for (const glm::vec3& q : m.positions) across = across || q.x > 357.5f;
  EXPECT_TRUE(across) << "no triangle between 357.5 and 360";
}

TEST(Field, LengthsNamesAndMissingData) {
  Volume v(Grid::regular({2, 2, 2}));
  EXPECT_THROW(v.add_scalar("a", std::vector<float>(7)), std::invalid_argument);
  EXPECT_THROW(v.add_vector("b", std::vector<float>(8)), std::invalid_argument);
  EXPECT_THROW(v.add_scalar("", std::vector<float>(8)), std::invalid_argument);
  const Field& f = v.add_scalar("t", {1, -999, 3, NAN, INFINITY, 6, 7, 8}, -999.0f);
  EXPECT_EQ(f.missing, 3u);  // the fill value, NaN and Inf
  EXPECT_TRUE(f.is_missing(1));
  EXPECT_TRUE(f.is_missing(4));
  EXPECT_FALSE(f.is_missing(0));
  EXPECT_THROW(v.add_scalar("t", std::vector<float>(8)), std::invalid_argument);
  const Field& w = v.add_vector("w", {1, 2, 3, 1, NAN, 3, 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4, 5, 5, 5});
  EXPECT_EQ(w.missing, 1u);
  EXPECT_TRUE(std::isnan(w.data[3]));  // a vector with one NaN component is missing whole
  try {
    v.field("nope");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t, w"), std::string::npos) << e.what();
  }
  const auto r = value_range(f);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->first, 1.0f);
  EXPECT_EQ(r->second, 8.0f);
}

TEST(Derived, GradientIsExactOnLinearFieldsWithRectilinearSpacing) {
  const Grid g = Grid::rectilinear({0, 0.1, 0.5, 0.6, 2.0}, {3, 2, 0.5, -1}, {0, 1, 1.25});
  Volume v(g);
  std::vector<float> f(g.point_count());
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) {
        const glm::dvec3 p = g.position(i, j, k);
        f[g.index(i, j, k)] = float(2 * p.x - 3 * p.y + 0.5 * p.z + 1);
      }
  f[g.index(2, 1, 1)] = NAN;  // a hole: its neighbours use one-sided differences
  const Field& s = v.add_scalar("f", f);
  const Field grad = gradient(g, s);
  // The hole, and the points whose only neighbour along an axis is the hole:
  // (2, 0, 1) along y, (2, 1, 0) and (2, 1, 2) along z.
  EXPECT_EQ(grad.missing, 4u);
  for (auto [i, j, k] : {std::array{2, 0, 1}, {2, 1, 0}, {2, 1, 2}}) EXPECT_TRUE(grad.is_missing(g.index(i, j, k)));
  for (size_t p = 0; p < g.point_count(); ++p) {
    if (grad.is_missing(p)) continue;
    const glm::vec3 d = grad.vector(p);
    EXPECT_NEAR(d.x, 2.0f, 2e-5f);
    EXPECT_NEAR(d.y, -3.0f, 2e-5f);
    EXPECT_NEAR(d.z, 0.5f, 2e-5f);
  }
}

TEST(Derived, MagnitudeComponentAndUnitVectors) {
  Volume v(Grid::regular({3, 1, 1}));
  const Field& w = v.add_vector("w", {3, 4, 0, 0, 0, 0, NAN, 1, 1});
  const Field m = magnitude(w);
  EXPECT_EQ(m.data[0], 5.0f);
  EXPECT_EQ(m.data[1], 0.0f);
  EXPECT_TRUE(std::isnan(m.data[2]));
  EXPECT_EQ(component(w, 1).data[0], 4.0f);
  EXPECT_THROW(component(w, 3), std::invalid_argument);
  const Field u = unit_vectors(w);
  EXPECT_FLOAT_EQ(u.data[0], 0.6f);
  EXPECT_EQ(u.data[3], 0.0f);  // a zero vector stays zero, not NaN
  EXPECT_FALSE(std::isnan(u.data[4]));
  EXPECT_TRUE(u.is_missing(2));
  EXPECT_THROW(magnitude(m), std::invalid_argument);
}

}  // namespace
