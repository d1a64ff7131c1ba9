#include "lib/core/interpolation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"

namespace orc {
namespace {

TEST(InterpolateLinear, InsideAndAtKnots) {
  std::vector<double> xs{0, 1, 3}, ys{0, 10, 30};
  EXPECT_DOUBLE_EQ(InterpolateLinear(xs, ys, 0.5), 5.0);
  EXPECT_DOUBLE_EQ(InterpolateLinear(xs, ys, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(InterpolateLinear(xs, ys, 2.0), 20.0);
}

TEST(InterpolateLinear, ClampOrExtrapolateOutside) {
  std::vector<double> xs{0, 1}, ys{1, 3};
  EXPECT_DOUBLE_EQ(InterpolateLinear(xs, ys, -1), 1.0);
  EXPECT_DOUBLE_EQ(InterpolateLinear(xs, ys, 2), 3.0);
  EXPECT_DOUBLE_EQ(InterpolateLinear(xs, ys, -1, Extrapolation::kLinear), -1.0);
  EXPECT_DOUBLE_EQ(InterpolateLinear(xs, ys, 2, Extrapolation::kLinear), 5.0);
}

TEST(Table1D, RejectsUnsortedAbscissae) {
  EXPECT_THROW(Table1D({0, 2, 1}, {1, 2, 3}), InternalError);
  EXPECT_THROW(Table1D({0, 1}, {1}), InternalError);
}

TEST(Table2D, BilinearIsExactOnABilinearFunction) {
  // f = 1 + 2x + 3y + 4xy is reproduced exactly by bilinear interpolation.
  std::vector<double> xs{0, 1, 2}, ys{0, 0.5, 2}, v;
  for (double x : xs)
    for (double y : ys) v.push_back(1 + 2 * x + 3 * y + 4 * x * y);
  Table2D t(xs, ys, v);
  for (double x : {0.0, 0.3, 1.7, 2.0})
    for (double y : {0.0, 0.2, 1.1, 2.0})
      EXPECT_NEAR(t(x, y), 1 + 2 * x + 3 * y + 4 * x * y, 1e-12);
  EXPECT_NEAR(t(5, 5), t(2, 2), 1e-12);  // clamped outside the grid
}

TEST(CubicSpline, ReproducesCubicWithinSmallError) {
  // A natural spline of sin on a fine grid is accurate to O(h^4) inside.
  std::vector<double> xs, ys;
  for (int i = 0; i <= 40; ++i) {
    xs.push_back(i * 0.1);
    ys.push_back(std::sin(i * 0.1));
  }
  CubicSpline s(xs, ys);
  for (double x = 0.5; x < 3.5; x += 0.037) {
    EXPECT_NEAR(s(x), std::sin(x), 1e-5);
    EXPECT_NEAR(s.Derivative(x), std::cos(x), 1e-3);
  }
}

TEST(CubicSpline, TwoPointsIsALine) {
  CubicSpline s({0, 2}, {1, 5});
  EXPECT_DOUBLE_EQ(s(1), 3);
  EXPECT_DOUBLE_EQ(s(3), 7);  // linear continuation outside
}

// The blend weights of the C1 cubic: exact at the points, a linear function
// reproduced exactly (the chord slopes of a line are its slope), weights
// summing to one, and the slope continuous across every point.
TEST(CubicWeights, ExactC1AndLinearPreserving) {
  const std::vector<double> xs = {0, 0.1, 0.25, 0.3, 0.6, 1.0};
  const std::vector<double> ys = {0.3, -0.2, 0.9, 1.4, 0.1, 2.0};
  auto value = [&](const std::vector<double>& y, double x) {
    const CubicWeights w = CubicWeightsAt(xs, x);
    double v = 0, sum = 0;
    for (int k = 0; k < w.count; ++k) {
      v += w.weight[size_t(k)] * y[w.first + size_t(k)];
      sum += w.weight[size_t(k)];
    }
    EXPECT_NEAR(sum, 1, 1e-12) << x;
    return v;
  };
  for (size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(value(ys, xs[i]), ys[i], 1e-12);
  std::vector<double> line;
  for (double x : xs) line.push_back(2 - 3 * x);
  for (double x = 0; x <= 1; x += 0.013) EXPECT_NEAR(value(line, x), 2 - 3 * x, 1e-12) << x;
  // One-sided differences 1e-7 either side of an inner point agree to the
  // second-order truncation (a kink would differ by O(1)).
  for (size_t i = 1; i + 1 < xs.size(); ++i) {
    const double h = 1e-7, x = xs[i];
    const double left = (value(ys, x) - value(ys, x - h)) / h,
                 right = (value(ys, x + h) - value(ys, x)) / h;
    EXPECT_NEAR(left, right, 1e-4 * (1 + std::fabs(left))) << "at " << x;
  }
  EXPECT_DOUBLE_EQ(value(ys, -1), ys.front());
  EXPECT_DOUBLE_EQ(value(ys, 5), ys.back());
}

// The monotone cubic table: through its points, no overshoot on monotone
// or flat stretches (a linear table's values bound it segment by segment),
// slope continuous at the points.
TEST(Table1D, MonotoneCubicNeitherKinksNorOvershoots) {
  const std::vector<double> xs = {0, 5, 10, 15, 20, 25, 30};
  const std::vector<double> ys = {1.20, 1.15, 1.09, 1.04, 1.0, 1.0, 1.0};  // Figure 6.10's shape
  const Table1D t(xs, ys, Extrapolation::kClamp, Interpolation::kMonotoneCubic);
  for (size_t i = 0; i < xs.size(); ++i) EXPECT_NEAR(t(xs[i]), ys[i], 1e-12);
  double previous = t(0);
  for (double x = 0; x <= 30; x += 0.01) {
    const double v = t(x);
    const size_t i = std::min(size_t(x / 5), xs.size() - 2);
    EXPECT_LE(v, std::max(ys[i], ys[i + 1]) + 1e-12) << x;
    EXPECT_GE(v, std::min(ys[i], ys[i + 1]) - 1e-12) << x;
    EXPECT_LE(v, previous + 1e-12) << x;  // non-increasing data, non-increasing curve
    previous = v;
  }
  for (size_t i = 1; i + 1 < xs.size(); ++i) {
    const double h = 1e-7, x = xs[i];
    const double left = (t(x) - t(x - h)) / h, right = (t(x + h) - t(x)) / h;
    EXPECT_NEAR(left, right, 1e-5) << "at " << x;
  }
  EXPECT_DOUBLE_EQ(t(40), 1.0);
}

}  // namespace
}  // namespace orc
