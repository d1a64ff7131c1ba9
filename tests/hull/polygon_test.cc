#include "lib/hull/polygon.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/hull/quadrature.h"

namespace orc::hull {
namespace {

// A rectangle 2 wide, 1 deep below the waterline z = 0, 1 high above it.
std::vector<Point2> Rectangle() { return {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}; }

TEST(ImmersedMoments, UprightRectangle) {
  const SectionFrame frame(Waterplane::Level(0), 0);
  const SectionMoments m = ImmersedMoments(Rectangle(), frame, true, 0.5);
  EXPECT_NEAR(m.area, 2.0, 1e-12);
  EXPECT_NEAR(m.eta, 0.0, 1e-12);
  EXPECT_NEAR(m.zeta, 1.0, 1e-12);  // centroid 0.5 deep
  EXPECT_NEAR(m.chord, 2.0, 1e-12);
  EXPECT_NEAR(m.chord_eta, 0.0, 1e-12);
  EXPECT_NEAR(m.max_depth, 1.0, 1e-12);
  // Integral of exp(-k zeta) over 2 x 1: 2 (1 - e^-k) / k, by hand; 3-point
  // Gauss on an edge with k dzeta = 0.5 is good to (k dzeta)^6 / 2e6 ~ 1e-8.
  EXPECT_NEAR(m.area_w, 2.0 * (1.0 - std::exp(-0.5)) / 0.5, 1e-7);
  EXPECT_NEAR(m.eta_w, 0.0, 1e-12);
  // Integral of eta^2 exp(-k zeta): (2/3) (1 - e^-k) / k.
  EXPECT_NEAR(m.eta2_w, 2.0 / 3.0 * (1.0 - std::exp(-0.5)) / 0.5, 1e-7);
}

TEST(ImmersedMoments, EitherOrientation) {
  auto r = Rectangle();
  std::reverse(r.begin(), r.end());
  const SectionMoments m = ImmersedMoments(r, SectionFrame(Waterplane::Level(0.5), 0), false, 0);
  EXPECT_NEAR(m.area, 3.0, 1e-12);
  EXPECT_NEAR(m.chord, 2.0, 1e-12);
}

TEST(ImmersedMoments, HeeledSquareKeepsItsArea) {
  // A 2 x 2 square centred on the waterline heeled 30 deg: half of it is
  // under water for any heel (the waterline passes through its centre).
  const std::vector<Point2> square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  Waterplane plane;
  plane.heel_rad = units::Radians(30);
  const SectionMoments m = ImmersedMoments(square, SectionFrame(plane, 0), false, 0);
  EXPECT_NEAR(m.area, 2.0, 1e-12);
  // The waterline through the centre at 30 deg crosses the square over
  // 2 / cos(30 deg).
  EXPECT_NEAR(m.chord, 2.0 / std::cos(units::Radians(30)), 1e-12);
  // Centroid to starboard of the centre: the starboard half is deeper.
  const Point2 c = SectionFrame(plane, 0).ToStation(m.eta / m.area, m.zeta / m.area);
  EXPECT_GT(c.y, 0.0);
  EXPECT_LT(c.z, 0.0);
}

TEST(ImmersedMoments, DryAndFullyWet) {
  const auto r = Rectangle();
  EXPECT_EQ(ImmersedMoments(r, SectionFrame(Waterplane::Level(-2), 0), false, 0).area, 0.0);
  const SectionMoments wet = ImmersedMoments(r, SectionFrame(Waterplane::Level(5), 0), false, 0);
  EXPECT_NEAR(wet.area, 4.0, 1e-12);
  EXPECT_EQ(wet.chord, 0.0);  // the waterline does not cut it
}

TEST(ImmersedMoments, NonConvexSectionTwoWaterlines) {
  // A U with two arms piercing the waterline: chord is the sum of both.
  const std::vector<Point2> u{{-2, -1},  {2, -1},    {2, 1},  {1, 1},
                              {1, -0.5}, {-1, -0.5}, {-1, 1}, {-2, 1}};
  const SectionMoments m = ImmersedMoments(u, SectionFrame(Waterplane::Level(0), 0), false, 0);
  EXPECT_NEAR(m.chord, 2.0, 1e-12);
  EXPECT_NEAR(m.area, 4.0 * 0.5 + 2.0 * 0.5, 1e-12);
}

// A keeled section of 61 points (several of ContourSums' blocks of 16),
// non-convex at the keel roots: half-breadth 1.5, canoe depth 0.5, a fin
// 0.1 wide to 2 m.
std::vector<Point2> KeeledSection() {
  std::vector<Point2> half;
  for (int i = 0; i <= 20; ++i) {
    const double t = units::kPi / 2 * i / 20;  // deck edge to the keel root
    half.push_back({0.05 + 1.45 * std::cos(t), 0.6 - 0.5 * std::sin(t) - 0.6});
  }
  for (int i = 1; i <= 9; ++i) half.push_back({0.05, -0.5 - 1.5 * i / 9});
  std::vector<Point2> c;
  for (const Point2& p : half) c.push_back({-p.y, p.z});                    // port, deck to fin tip
  for (auto it = half.rbegin(); it != half.rend(); ++it) c.push_back(*it);  // starboard back up
  c.push_back({0, 0.6});                                                    // the deck
  return c;
}

TEST(ImmersedMoments, PrefixSumsAgreeWithAClippedPolygon) {
  // The reference clips the contour to the wet side in the station plane
  // and takes its area and centroid (independent code); the deepest point
  // is searched over every point. 1e-12: both are sums of a few hundred
  // products of order-one numbers.
  const std::vector<Point2> c = KeeledSection();
  ASSERT_GT(c.size(), 3 * ContourSums::kBlock);
  const ContourSums sums = SumContour(c);
  for (double heel_deg : {0.0, 7.0, 30.0, 65.0, 100.0, -45.0}) {
    for (double height : {-2.5, -1.0, -0.3, 0.0, 0.2, 0.55, 3.0}) {
      SCOPED_TRACE("heel " + std::to_string(heel_deg) + " deg, height " + std::to_string(height));
      const Waterplane plane{units::Radians(heel_deg), 0, height};
      const SectionFrame frame(plane, 0);
      const SectionMoments m = ImmersedMoments(c, sums, frame, false, 0);
      // zeta >= 0 is -s y + c z <= offset.
      const std::vector<Point2> wet = ClipContour(c, -plane.Sin(), plane.Cos(), height);
      const double area = std::abs(ContourArea(wet));
      EXPECT_NEAR(m.area, area, 1e-12);
      if (area > 1e-9) {
        const Point2 g = ContourCentroid(wet);
        EXPECT_NEAR(m.eta / m.area, frame.Eta(g), 1e-12);
        EXPECT_NEAR(m.zeta / m.area, frame.Zeta(g), 1e-12);
      }
      double deepest = -1e300;  // negative where the section is dry
      for (const Point2& p : c) deepest = std::max(deepest, frame.Zeta(p));
      EXPECT_DOUBLE_EQ(m.max_depth, deepest);
      // Without the sums (the walk over every edge): the same to round-off.
      EXPECT_NEAR(ImmersedMoments(c, frame, false, 0).area, m.area, 1e-12);
    }
  }
}

TEST(Contour, AreaCentroidClipInside) {
  const auto r = Rectangle();
  EXPECT_NEAR(ContourArea(r), 4.0, 1e-12);
  const Point2 c = ContourCentroid(r);
  EXPECT_NEAR(c.y, 0.0, 1e-12);
  EXPECT_NEAR(c.z, 0.0, 1e-12);
  EXPECT_NEAR(ContourArea(ClipContour(r, 0, 1, 0.25)), 2.5, 1e-12);  // z <= 0.25
  EXPECT_TRUE(InsideContour(r, {0.5, 0.5}));
  EXPECT_FALSE(InsideContour(r, {1.5, 0.5}));
}

TEST(Quadrature, ExactForQuadraticsOnUnevenNodes) {
  const std::vector<double> x{0.0, 0.3, 1.0, 1.4, 2.0, 2.9};
  const auto w = QuadratureWeights(x, {});
  double i0 = 0, i1 = 0, i2 = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    i0 += w[k];
    i1 += w[k] * x[k];
    i2 += w[k] * x[k] * x[k];
  }
  EXPECT_NEAR(i0, 2.9, 1e-12);
  EXPECT_NEAR(i1, 2.9 * 2.9 / 2, 1e-12);
  EXPECT_NEAR(i2, 2.9 * 2.9 * 2.9 / 3, 1e-12);
}

TEST(Quadrature, RunsAndStepsAreNotBridged) {
  // Two runs [0, 1] and [2, 3] of f = 1, and a step at x = 3.
  const std::vector<double> x{0, 0.5, 1, 2, 2.5, 3, 3, 4};
  const std::vector<char> start{0, 0, 0, 1, 0, 0, 0, 0};
  const auto w = QuadratureWeights(x, start);
  double sum = 0;
  for (double v : w) sum += v;
  EXPECT_NEAR(sum, 3.0, 1e-12);  // 1 + 1 + (3..4)
}

TEST(Quadrature, UnbalancedSpacingFallsBackToTrapezoid) {
  const std::vector<double> x{0, 0.01, 1};
  const auto w = QuadratureWeights(x, {});
  for (double v : w) EXPECT_GT(v, 0.0);
  EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12);
}

}  // namespace
}  // namespace orc::hull
