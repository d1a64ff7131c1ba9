// The de-powering schemes of 5.1.3: RED with ftj and rfm, and the reef.
#include "lib/aero/depowering.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/aero/test_configurations.h"

namespace orc::aero {
namespace {

constexpr double kMinJib = 0.9;  // aero.depowering.min_jib_overlap

// P 12, BAS 1.5, IG 12.6 (fractionality 0.9333), a 150 % genoa.
AeroConfiguration SimpleMainAndGenoa() {
  AeroConfiguration c = testing::SingleSail();
  c.rig = {12, 1.5, 12.6, 1};
  c.effective_height.overlap = 1.5;
  Sail jib = c.sails[0];
  jib.role = SailRole::kJib;
  jib.datum_m = 0;
  jib.ce_height_m = 4.5;
  jib.area_m2 = 30;
  c.sails.push_back(jib);
  return c;
}

TEST(Depowering, RedSplitsIntoFtjAndRfm) {
  const AeroConfiguration c = SimpleMainAndGenoa();
  const std::pair<double, std::pair<double, double>> cases[] = {
      {2.0, {1, 1}}, {1.5, {0.5, 1}}, {1.0, {0, 1}}, {0.8, {0, 0.8}}, {0.3, {0, 0.3}}};
  for (const auto& [red, expected] : cases) {
    const ReducedPlan p = ReducePlan(c, red, kMinJib);
    EXPECT_DOUBLE_EQ(p.ftj, expected.first) << red;
    EXPECT_DOUBLE_EQ(p.rfm, expected.second) << red;
    EXPECT_DOUBLE_EQ(p.scale, expected.second) << red;
  }
}

TEST(Depowering, JibFootToTheMinimumJibThenMainAndJibTogether) {
  const AeroConfiguration c = SimpleMainAndGenoa();
  const Sail& main = c.sails[0];
  const Sail& jib = c.sails[1];
  // Full sail: the measured plan; b = P + BAS = 13.5 (the jib head is lower).
  ReducedPlan p = ReducePlan(c, 2, kMinJib);
  EXPECT_DOUBLE_EQ(p.overlap, 1.5);
  EXPECT_NEAR(p.fractionality, 12.6 / 13.5, 1e-15);
  EXPECT_DOUBLE_EQ(p.b_m, 13.5);
  EXPECT_DOUBLE_EQ(ReducedArea(jib, c.depowering, p), 30);
  // RED 1.5: LPG/J = 0.9 + 0.5 (1.5 - 0.9) = 1.2, jib area x 1.2 / 1.5.
  p = ReducePlan(c, 1.5, kMinJib);
  EXPECT_NEAR(p.overlap, 1.2, 1e-15);
  EXPECT_NEAR(ReducedArea(jib, c.depowering, p), 24, 1e-13);
  EXPECT_DOUBLE_EQ(ReducedArea(main, c.depowering, p), 20);
  EXPECT_DOUBLE_EQ(ReducedHeight(jib, c.depowering, p), 4.5);  // cut at the foot
  // RED 1: the minimum jib, LPG = 0.9 J.
  p = ReducePlan(c, 1, kMinJib);
  EXPECT_NEAR(p.overlap, 0.9, 1e-15);
  EXPECT_NEAR(ReducedArea(jib, c.depowering, p), 18, 1e-13);
  // RED 0.8: rfm 0.8 scales lengths by 0.8 and areas by 0.64 above each
  // datum: main head 0.8 x 12 + 1.5 = 11.1, jib head 0.8 x 12.6 = 10.08.
  p = ReducePlan(c, 0.8, kMinJib);
  EXPECT_NEAR(p.overlap, 0.72, 1e-15);
  EXPECT_NEAR(p.fractionality, 10.08 / 11.1, 1e-15);
  EXPECT_NEAR(p.b_m, 11.1, 1e-14);
  EXPECT_NEAR(ReducedArea(main, c.depowering, p), 12.8, 1e-13);
  EXPECT_NEAR(ReducedArea(jib, c.depowering, p), 18 * 0.64, 1e-13);
  EXPECT_NEAR(ReducedHeight(main, c.depowering, p), 1 + 0.8 * 4, 1e-15);
  EXPECT_NEAR(ReducedHeight(jib, c.depowering, p), 0.8 * 4.5, 1e-15);
}

TEST(Depowering, JibAlreadySmallerThanTheMinimumKeepsItsFoot) {
  AeroConfiguration c = SimpleMainAndGenoa();
  c.effective_height.overlap = 0.85;
  const ReducedPlan p = ReducePlan(c, 1, kMinJib);
  EXPECT_DOUBLE_EQ(p.overlap, 0.85);
  EXPECT_DOUBLE_EQ(ReducedArea(c.sails[1], c.depowering, p), 30);
}

TEST(Depowering, MastheadJibHeadAboveTheMainsailHead) {
  AeroConfiguration c = SimpleMainAndGenoa();
  c.rig.ig_m = 14;  // eq 5.45: b is the mean of the heads, (13.5 + 14) / 2
  EXPECT_DOUBLE_EQ(ReducePlan(c, 2, kMinJib).b_m, 13.75);
  // At rfm 0.5 the jib head (7) is below the mainsail head (7.5).
  EXPECT_DOUBLE_EQ(ReducePlan(c, 0.5, kMinJib).b_m, 7.5);
  EXPECT_DOUBLE_EQ(HighestPoint(10, 9), 10);
  EXPECT_DOUBLE_EQ(HighestPoint(10, 12), 11);
}

TEST(Depowering, ReefSchemeScalesAreasAndHeights) {
  AeroConfiguration c = SimpleMainAndGenoa();
  c.depowering = Depowering::kReef;
  c.min_reef = 0.7;
  const ReducedPlan p = ReducePlan(c, 0.8, kMinJib);
  EXPECT_DOUBLE_EQ(p.rfm, 0.8);
  EXPECT_DOUBLE_EQ(p.ftj, 1);
  EXPECT_DOUBLE_EQ(p.overlap, 1.5);  // shape kept: ratios unchanged
  EXPECT_NEAR(p.fractionality, 12.6 / 13.5, 1e-15);
  EXPECT_NEAR(p.b_m, 0.8 * 13.5, 1e-14);
  // A reef^2, Z_CE reef (5.1.3), heights taken from the base of I.
  EXPECT_NEAR(ReducedArea(c.sails[0], c.depowering, p), 20 * 0.64, 1e-13);
  EXPECT_NEAR(ReducedArea(c.sails[1], c.depowering, p), 30 * 0.64, 1e-13);
  EXPECT_NEAR(ReducedHeight(c.sails[0], c.depowering, p), 0.8 * 5, 1e-15);
  EXPECT_NEAR(ReducedHeight(c.sails[1], c.depowering, p), 0.8 * 4.5, 1e-15);
}

TEST(Depowering, AreasFallMonotonicallyWithRed) {
  const AeroConfiguration c = SimpleMainAndGenoa();
  double last_area = 1e9, last_height = 1e9;
  for (int k = 200; k >= 0; --k) {
    const ReducedPlan p = ReducePlan(c, k / 100.0, kMinJib);
    double area = 0, height = 0;
    for (const Sail& s : c.sails) {
      area += ReducedArea(s, c.depowering, p);
      height = std::max(height, ReducedHeight(s, c.depowering, p));
    }
    EXPECT_LE(area, last_area) << k;
    EXPECT_LE(height, last_height) << k;
    if (k < 200) {
      EXPECT_LT(area, last_area) << k;  // every stage removes area
    }
    last_area = area;
    last_height = height;
  }
  EXPECT_EQ(last_area, 0);
}

TEST(Depowering, ReportedReefIsHalfTheRed) {
  EXPECT_DOUBLE_EQ(ReportedReef(Depowering::kJibRed, 1.2), 0.6);
  EXPECT_DOUBLE_EQ(ReportedReef(Depowering::kReef, 0.9), 0.9);
}

}  // namespace
}  // namespace orc::aero
