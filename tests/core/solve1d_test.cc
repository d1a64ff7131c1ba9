#include "lib/core/solve1d.h"

#include <gtest/gtest.h>

#include <cmath>

namespace orc {
namespace {

TEST(FindRoot, SolvesSmoothAndKinkedFunctions) {
  auto r = FindRoot([](double x) { return x * x * x - 2 * x - 5; }, 2, 3, 1e-12);
  EXPECT_TRUE(r.converged);
  // Wallis's cubic: its real root by Cardano's formula, cbrt(5/2 + s) +
  // cbrt(5/2 - s) with s = sqrt(25/4 - 8/27), 2.09455.
  const double s = std::sqrt(25.0 / 4 - 8.0 / 27);
  EXPECT_NEAR(r.x, std::cbrt(2.5 + s) + std::cbrt(2.5 - s), 1e-11);
  EXPECT_LT(r.evaluations, 15);
  auto k = FindRoot([](double x) { return x < 0.3 ? -1.0 : x - 0.2; }, 0, 1, 1e-10);
  EXPECT_TRUE(k.converged);
  EXPECT_NEAR(k.x, 0.3, 1e-9);  // a jump: bisection still brackets it
}

TEST(FindRoot, ReportsAMissingBracket) {
  auto r = FindRoot([](double x) { return x * x + 1; }, -1, 2, 1e-10);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.x, -1);  // the end nearer zero
}

TEST(MaximizeGolden, InteriorAndBoundaryMaxima) {
  auto m = MaximizeGolden([](double x) { return -(x - 0.7) * (x - 0.7); }, 0, 2, 1e-8);
  EXPECT_NEAR(m.x, 0.7, 1e-7);
  auto b = MaximizeGolden([](double x) { return x; }, 0, 1, 1e-8);
  EXPECT_EQ(b.x, 1.0);
  EXPECT_EQ(b.f, 1.0);
}

}  // namespace
}  // namespace orc
