// The sails' tables located with one search (lookup.h): SharedGrid gives,
// for every grid it was built from, the position that grid's own Locate
// finds, to the bit. And a table carried to a finer grid by the values and
// slopes of its monotone cubic (Table1D::Slope, CubicAt) is the same cubic.
#include "lib/aero/lookup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lib/core/interpolation.h"

namespace orc::aero {
namespace {

// Locate and SharedGrid::Locate at x for every grid, compared exactly: the
// same segment and the same arithmetic for the weight.
void ExpectSharedLocatesAsOwn(const std::vector<std::vector<double>>& grids,
                              const std::vector<double>& xs) {
  std::vector<const std::vector<double>*> pointers;
  for (const std::vector<double>& g : grids) pointers.push_back(&g);
  const SharedGrid shared(pointers);
  for (double x : xs) {
    const size_t row = shared.Row(x);
    for (size_t k = 0; k < grids.size(); ++k) {
      const GridPosition own = Locate(grids[k], x);
      const GridPosition got = shared.Locate(k, grids[k], row, x);
      EXPECT_EQ(got.i, own.i) << "grid " << k << " at " << x;
      EXPECT_EQ(got.t, own.t) << "grid " << k << " at " << x;
    }
  }
}

// Grids sharing some points and not others, one of a single point and one
// inside the others' range: x on every point, just either side of it,
// between them and beyond both ends of the union.
TEST(SharedGrid, LocatesAsEachGridsOwnSearch) {
  const std::vector<std::vector<double>> grids = {
      {0, 0.12, 0.5, 1.0, 1.6, 3.14}, {0.12, 0.3, 0.5, 0.9, 2.0}, {0.7}, {0.2, 2.5}};
  std::vector<double> xs = {-1, 4};
  for (const std::vector<double>& g : grids) {
    for (double x : g) xs.insert(xs.end(), {x, x - 1e-9, x + 1e-9});
  }
  for (int k = 0; k <= 330; ++k) xs.push_back(-0.05 + 0.01 * k);
  ExpectSharedLocatesAsOwn(grids, xs);
}

// Every grid of one point (constant coefficients): the union has no
// segment, and every position is the point itself.
TEST(SharedGrid, GridsOfOnePoint) {
  ExpectSharedLocatesAsOwn({{0.0}, {0.0}}, {-1, 0, 1});
  ExpectSharedLocatesAsOwn({{0.0}, {0.5}}, {-1, 0, 0.25, 0.5, 1});
}

// A coefficient table (a jib's CL against AWA in degrees, Table 5.5's
// shape) carried to the union with a second table's points: at every x
// CubicAt on the union gives Table1D's monotone cubic on the table's own
// points (1e-12: the same cubic, written on shorter segments), and its
// Slope is its derivative (central differences, 1e-6).
TEST(CubicAt, CarriedToAFinerGridItIsTheSameCubic) {
  const std::vector<double> xs = {7, 15, 20, 27, 50, 60, 100, 150, 180};
  const std::vector<double> ys = {0, 1.0, 1.375, 1.45, 1.45, 1.25, 0.4, 0, -0.1};
  const Table1D table(xs, ys, Extrapolation::kClamp, Interpolation::kMonotoneCubic);
  std::vector<double> grid = xs;
  for (double extra : {12.0, 33.0, 41.0, 75.0, 120.0}) grid.push_back(extra);
  std::sort(grid.begin(), grid.end());
  std::vector<double> values, slopes;
  for (double x : grid) {
    values.push_back(table(x));
    slopes.push_back(table.Slope(x));
  }
  for (double x = 0; x <= 185; x += 0.37) {
    EXPECT_NEAR(CubicAt(grid, values, slopes, Locate(grid, x)), table(x), 1e-12) << x;
    if (x > 8 && x < 179) {
      const double h = 1e-5;
      EXPECT_NEAR(table.Slope(x), (table(x + h) - table(x - h)) / (2 * h), 1e-6) << x;
    }
  }
}

}  // namespace
}  // namespace orc::aero
