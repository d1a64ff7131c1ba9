// Hand-worked values of the chapter 4 formulas, one at a time.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/lpp/bulb_wing.h"
#include "lib/lpp/draft.h"
#include "lib/lpp/sailing_trim.h"
#include "lib/lpp/stability.h"
#include "lib/rules/rules.h"
#include "tests/lpp/test_rules.h"

namespace orc::lpp {
namespace {

TEST(CrewWeight, Equation4_1AndItsCap) {
  // 25.8 x 10^1.4262 = 25.8 x 26.6809 = 688.37 kg.
  EXPECT_NEAR(DefaultCrewWeight(10.0, 10000, Rules().trim()), 688.37, 0.01);
  // At most half the light ship.
  EXPECT_NEAR(DefaultCrewWeight(10.0, 1000, Rules().trim()), 500.0, 1e-9);
}

TEST(SailWeights, Equation4_6ByHand) {
  SailInputs s;
  s.p_m = 14;
  s.bas_m = 1;
  s.mainsail_area_m2 = 40;
  s.jib_area_m2 = 30;
  s.spinnaker_area_m2 = 100;
  // arm = 14 + 1 + 1.2 (HBI) + 1.8 (DHK) = 18; SA = 70;
  // RM25 = 5000 kg m: k1 = 5000 / (0.43 x 18 x 70) = 9.2285.
  const double rm25 = 5000 * units::kGravity;
  const orc::v1::SailWeights w = SailWeightsOf(s, 10.0, rm25, 1.2, 1.8, Rules().trim());
  const double k1 = 5000.0 / (0.43 * 18 * 70);
  EXPECT_NEAR(w.k1(), k1, 1e-9);
  EXPECT_NEAR(w.arm_m(), 18.0, 1e-12);
  // mw = k1 0.00065 40^2 + 0.12 40 + 1.5 = 9.5977 + 4.8 + 1.5.
  EXPECT_NEAR(w.mainsail_kg(), k1 * 0.00065 * 1600 + 4.8 + 1.5, 1e-9);
  EXPECT_NEAR(w.jib_kg(), k1 * 0.00091 * 900 + 3.6 + 1.5, 1e-9);
  // spinw = max(k1 0.0013/30 100^2, 0.08 100) = max(3.999, 8) = 8.
  EXPECT_NEAR(w.spinnaker_kg(), 8.0, 1e-9);
  // rnjibs = 3.16 + 2.345 = 5.505; rnspins = 1.16 + 2.345 = 3.505.
  EXPECT_NEAR(w.rnjibs(), 5.505, 1e-12);
  EXPECT_NEAR(w.rnspins(), 3.505, 1e-12);
  EXPECT_NEAR(w.other_sails_kg(), w.jib_kg() * 5.505 * 0.5 + 8.0 * 3.505 * 0.6, 1e-9);
  // Limits: a 40 m LSM0 holds rnjibs at 8, and two flying headsails take
  // two off it.
  s.flying_headsails = 2;
  s.flying_headsails_area_m2 = 150;
  const orc::v1::SailWeights big = SailWeightsOf(s, 40.0, rm25, 1.2, 1.8, Rules().trim());
  EXPECT_NEAR(big.rnjibs(), 6.0, 1e-12);
  EXPECT_NEAR(big.rnspins(), 6.0, 1e-12);
  EXPECT_NEAR(big.flying_headsails_kg(), std::max(big.k1() * 0.0013 / 30 * 150 * 150, 12.0), 1e-9);
}

TEST(SailingTrim, WeightsAndTheirCentre) {
  LightShip light;
  light.mass_kg = 5000;
  light.g = {5.0, 0, -0.2};
  light.lsm0_m = 9.0;
  light.lcb_m = 5.1;
  light.plane = hull::Waterplane::Level(0.1);
  const orc::v1::SailingTrim t = SailingTrimWeights(light, {}, 0, 1.0, 1.8, Rules().trim());
  // Crew 25.8 9^1.4262 = 590.7 kg at x 0.9 + 5.1, 0.45 + 0.36 above the plane.
  const double crew = 25.8 * std::pow(9.0, 1.4262);
  EXPECT_NEAR(t.crew_default_kg(), crew, 1e-9);
  ASSERT_EQ(t.weights_size(), 3);  // light ship, crew, gear (no sails)
  EXPECT_NEAR(t.weights(1).x_m(), 6.0, 1e-12);
  EXPECT_NEAR(t.weights(1).z_m(), 0.1 + 0.81, 1e-12);
  // Gear: min(150, 0.096 crew) + min(275, 33 + 0.75 9^2.1).
  const double gear =
      std::min(150.0, 0.096 * crew) + std::min(275.0, 33 + 0.75 * std::pow(9.0, 2.1));
  EXPECT_NEAR(t.gear_kg(), gear, 1e-9);
  EXPECT_NEAR(t.displacement_kg(), 5000 + crew + gear, 1e-9);
  EXPECT_NEAR(t.lcg_m(), (5000 * 5.0 + crew * 6.0 + gear * 5.1) / t.displacement_kg(), 1e-9);
  EXPECT_NEAR(t.vcg_m(), (5000 * -0.2 + crew * 0.91 + gear * 0.1) / t.displacement_kg(), 1e-9);
}

TEST(ReducedDraft, CircleAndEllipseByHand) {
  // BTR 2 is a circle: a half circle of radius 1 (S = pi / 2) with a plate
  // to depth 2 has the reduced draft sqrt(2^2 - 1^2).
  EXPECT_NEAR(ReducedDraft(units::kPi / 2, 2.0, 2.0), std::sqrt(3.0), 1e-12);
  // A body of BTR 4 without a keel (depth = its own depth) has none: with
  // c = 1, S = pi BTR c^2 / 4 = pi.
  EXPECT_NEAR(ReducedDraft(units::kPi, 1.0, 4.0), 0.0, 1e-12);
  // BTR 4, depth 2.5: xxb = 1, xxr1 = 0.5 (2.5 + sqrt(6.25 + 3)) = 2.7707,
  // xxr2 = sqrt(xxr1^2 - 1.5) = 2.4854, xxy1 = xxr2 - 0.75 / xxr2 = 2.1835.
  const double xxr1 = 0.5 * (2.5 + std::sqrt(6.25 + 3.0));
  const double xxr2 = std::sqrt(xxr1 * xxr1 - 1.5);
  EXPECT_NEAR(ReducedDraft(units::kPi, 2.5, 4.0), xxr2 - 0.75 / xxr2, 1e-12);
  EXPECT_NEAR(ReducedDraft(units::kPi, 2.5, 4.0), 2.1835, 1e-4);
  EXPECT_EQ(ReducedDraft(0, 2.0, 4.0), 0.0);
}

TEST(BulbWing, FunctionsOfEquation4_27) {
  const auto& r = Rules().bulb_wing();
  EXPECT_NEAR(BulbF1(0.5, r), 1.3, 1e-12);
  EXPECT_NEAR(BulbF1(2.0, r), 1.6, 1e-12);
  EXPECT_NEAR(BulbF2(0.1, r), -0.06 * 0.1 / 0.15, 1e-12);
  EXPECT_NEAR(BulbF2(0.25, r), -0.06 + 0.19 * 0.1, 1e-12);
  EXPECT_NEAR(BulbF3(0.25, r), 0.05 * 0.5, 1e-12);
  EXPECT_NEAR(BulbF3(0.7, r), 0.05 + 0.02 * 0.2, 1e-12);
  EXPECT_NEAR(BulbF4(0.825, r), 1.0, 1e-12);
  EXPECT_NEAR(BulbF4(0.3, r), 0.3, 1e-12);
  EXPECT_NEAR(BulbF4(0.5625, r), 0.65, 1e-12);
  EXPECT_NEAR(BulbF4(0.1, r), 0.3, 1e-12);  // held at its ends
  EXPECT_NEAR(BulbF4(1.0, r), 1.0, 1e-12);
}

TEST(InclinedGm, LeastSquaresThroughTheOrigin) {
  // 100 kg moved 2 m on a 5000 kg boat heels it by atan(0.04 / GM): with
  // GM 1 m, 2.2906 deg.
  std::vector<InclineReading> r{
      {100, 2.0, std::atan(0.04)}, {100, -2.0, -std::atan(0.04)}, {200, 2.0, std::atan(0.08)}};
  EXPECT_NEAR(InclinedGm(r, 5000), 1.0, 1e-12);
}

TEST(Rmv, Equation4_32AsRead) {
  // B = 3.2, AMS1 = 1.6: B / sqrt(AMS1) = 2.5298, bracket 1 - 6.25 x
  // 0.4298 = -1.6863; coefficient 5.955e-5 / 3 x 10000 x 10 x bracket kg m.
  const orc::v1::Rmv rmv = RmvTerms(10000, 10, 3.2, 1.6, Rules().stability());
  const double bracket = 1 - 6.25 * (3.2 / std::sqrt(1.6) - 2.1);
  EXPECT_NEAR(rmv.bracket(), bracket, 1e-12);
  EXPECT_NEAR(rmv.bracket(), -1.6863, 1e-4);
  EXPECT_NEAR(rmv.coefficient_nm(), 5.955e-5 / 3 * 10000 * 10 * bracket * units::kGravity, 1e-9);
}

TEST(DefaultRm, Equation4_33ByHand) {
  // BTR 4, VOL 5 m3, IMSL 9.5 m, SA 60 m2, HA 8 m, IMSB 3.3 m, DSPM 5125 kg.
  const double v3 = std::cbrt(5.0);
  // source: eq 4.33's regression coefficients a0-a4 as printed (4.2.3).
  const double ratio =
      -0.00410481856369339 - 0.0000399900056441 * 4 - 0.0001700878169134 * v3 / 9.5 +
      0.00001918314177143 * 60 * 8 / (3.3 * 3.3 * 3.3) + 0.00360273975568493 * 3.3 / v3;
  const double rm1 = 1.05575 * ratio * 5125 * 9.5;  // kg m
  EXPECT_NEAR(DefaultRm1(4, 5, 9.5, 60, 8, 3.3, 5125, Rules().stability()) / units::kGravity, rm1,
              1e-9);
  EXPECT_NEAR(rm1, 149.76, 0.01);  // kg m, the size of a 10 m boat's RM at one degree
}

}  // namespace
}  // namespace orc::lpp
