// Spinnaker areas, defaults, and the SHAPE and Power functions (5.2.3,
// 5.2.4), with hand-worked values.
#include "lib/rig/spinnaker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"
#include "lib/rules/rules.h"

namespace orc::rig {
namespace {

const orc::v1::SpinnakerRules& KiteRules() {
  return orc::rules::DefaultRules().rules.rig().spinnaker();
}

orc::v1::Rig RigOf(double isp, double j, double spl, double tps, double p = 12, double bas = 1.45) {
  orc::v1::Rig rig;
  rig.set_isp_m(isp);
  rig.set_j_m(j);
  if (spl > 0) rig.set_spl_m(spl);
  if (tps > 0) rig.set_tps_m(tps);
  rig.set_p_m(p);
  rig.set_bas_m(bas);
  return rig;
}

TEST(Spinnaker, AreaOfEq512) { EXPECT_NEAR(SpinnakerArea(12.9, 7.1, 7.0), 75.465, 1e-12); }

TEST(Spinnaker, DefaultSymmetric) {
  // eqs 5.13-5.15: SL 0.95 sqrt(13.4^2 + 3.9^2), SFL 1.8 max(SPL, J), SHW 0.75 SFL.
  const SpinnakerDimensions d =
      DefaultSpinnaker(orc::v1::SPINNAKER_KIND_SYMMETRIC, RigOf(13.4, 3.9, 3.9, 0), KiteRules());
  // 1e-12 m: the same arithmetic; the area of eq 5.12, SL (SFL + 4 SHW) / 6,
  // to 1e-10 m^2.
  const double sl = 0.95 * std::hypot(13.4, 3.9);
  EXPECT_NEAR(d.sl, sl, 1e-12);
  EXPECT_NEAR(d.sfl, 7.02, 1e-12);
  EXPECT_NEAR(d.shw, 5.265, 1e-12);
  EXPECT_NEAR(SpinnakerArea(d.sl, d.sfl, d.shw), sl * (7.02 + 4 * 5.265) / 6, 1e-10);
  // A pole longer than J sets the foot.
  EXPECT_NEAR(
      DefaultSpinnaker(orc::v1::SPINNAKER_KIND_SYMMETRIC, RigOf(13.4, 3.9, 4.5, 0), KiteRules())
          .sfl,
      8.1, 1e-12);
}

TEST(Spinnaker, DefaultAsymmetricTakesTheLongestTack) {
  // eq 5.17: max(1.8 SPL, 1.8 J, 1.6 TPS); here 1.6 x 5.4 = 8.64 > 1.8 x 4.45.
  const SpinnakerDimensions d =
      DefaultSpinnaker(orc::v1::SPINNAKER_KIND_ASYMMETRIC, RigOf(17.2, 4.45, 0, 5.4), KiteRules());
  // SL as eq 5.13 (ISP and J), SHW 0.75 SFL; tolerances as above.
  const double sl = 0.95 * std::hypot(17.2, 4.45);
  EXPECT_NEAR(d.sl, sl, 1e-12);
  EXPECT_NEAR(d.sfl, 8.64, 1e-12);
  EXPECT_NEAR(SpinnakerArea(d.sl, d.sfl, d.shw), sl * (8.64 + 4 * 0.75 * 8.64) / 6, 1e-10);
}

TEST(Spinnaker, FunctionInputsOnPoleAndSprit) {
  const double lsm1 = 8.9;
  const auto pole =
      SpinnakerFunctionsFor(true, 75.465, 62.0, RigOf(13.4, 3.9, 3.9, 0), lsm1, KiteRules());
  EXPECT_NEAR(pole.ispc_m(), 13.4 - 0.16 * 8.9, 1e-12);  // eq 5.21
  EXPECT_DOUBLE_EQ(pole.splc_m(), 3.9);
  EXPECT_DOUBLE_EQ(pole.shape_tack_m(), 3.9);
  EXPECT_NEAR(SpinnakerCeHeight(pole, lsm1, KiteRules()), 0.517 * (13.4 - 1.424) + 1.424, 1e-12);
  const auto sprit = SpinnakerFunctionsFor(false, 140, 97, RigOf(17.2, 4.45, 0, 5.4, 16.6, 0.8),
                                           lsm1, KiteRules());
  EXPECT_DOUBLE_EQ(sprit.ispc_m(), 17.2);
  EXPECT_NEAR(sprit.splc_m(), 0.9 * 5.4, 1e-12);  // eq 5.22: bowsprits count 0.9 TPS
  EXPECT_DOUBLE_EQ(sprit.shape_tack_m(), 5.4);
  EXPECT_NEAR(SpinnakerCeHeight(sprit, lsm1, KiteRules()), 0.517 * 17.2, 1e-12);
  // 2014: ISPc capped at 0.95 (P + BAS) for the Power function only.
  EXPECT_NEAR(sprit.power_ispc_m(), 0.95 * 17.4, 1e-12);
}

TEST(Spinnaker, PowerFunction) {
  const auto& power = KiteRules().power();
  auto f = SpinnakerFunctionsFor(true, 75.465, 62.0, RigOf(13.4, 3.9, 3.9, 0), 8.9, KiteRules());
  // eq 5.22 on the pole boat: ISPc = ISP - 0.16 LSM1 (below 0.95 (P + BAS)),
  // SPLc = SPL, AWAct = 0.5196 AWA^0.1274 above 28 degrees; power 1.02096 at
  // 150 degrees, 1.00530 at 100, 1.17222 with 60 m^2. 1e-12: the same
  // arithmetic.
  const double ispc = 13.4 - 0.16 * 8.9, splc = 3.9;
  const auto by_hand = [&](double awa_deg, double area) {
    const double awact = 0.5196 * std::pow(awa_deg, 0.1274);
    const double fsp = std::min(1 - 1.488 * splc / (area / (ispc * awact)) - 0.17, 0.0);
    return std::min(1 + std::pow(std::abs(fsp), 1.5), 1.28);
  };
  EXPECT_NEAR(PowerFactor(f, power, units::Radians(150)), by_hand(150, 75.465), 1e-12);
  EXPECT_NEAR(PowerFactor(f, power, units::Radians(100)), by_hand(100, 75.465), 1e-12);
  EXPECT_DOUBLE_EQ(PowerFactor(f, power, units::Radians(20)), 1.0);  // AWAct 0.794: f_sp > 0
  f.set_area_m2(60);
  EXPECT_NEAR(PowerFactor(f, power, units::Radians(150)), by_hand(150, 60), 1e-12);
  f.set_area_m2(20);  // a very long pole for the sail: the cap
  EXPECT_DOUBLE_EQ(PowerFactor(f, power, units::Radians(150)), 1.28);
}

TEST(Spinnaker, ShapeFunction) {
  const auto& shape = KiteRules().shape();
  auto sprit =
      SpinnakerFunctionsFor(false, 160, 97, RigOf(17.2, 4.45, 0, 5.4, 16.6, 0.8), 8.9, KiteRules());
  // eqs 5.19-5.21 on the sprit boat: ISPC = ISP, SPLc = 0.9 TPS, head angle
  // atan(2.5 TPS / ISPC); Ref_Area = 1.04625 ISPC SPLc / head angle = 131.43
  // m^2 below the sail's 160 m^2, Shape_factor = 1 - 3 (131.43/160 - 1)^2 =
  // 0.90432 at AWS 4 kt; at 5.5 kt the multiplier is half way from 5 to 6 kt.
  // 1e-12: the same arithmetic.
  const double ref_area = 1.04625 * 17.2 * (0.9 * 5.4) / std::atan(2.5 * 5.4 / 17.2);
  const double shape_factor = 1 - 3 * std::pow(ref_area / 160 - 1, 2);
  EXPECT_NEAR(ShapeFactor(sprit, shape, units::Radians(120), units::KnotsToMs(4)), shape_factor,
              1e-12);
  EXPECT_NEAR(ShapeFactor(sprit, shape, units::Radians(120), units::KnotsToMs(5.5)),
              1 + 0.5 * (shape_factor - 1), 1e-12);
  EXPECT_DOUBLE_EQ(ShapeFactor(sprit, shape, units::Radians(120), units::KnotsToMs(7)), 1.0);
  sprit.set_area_m2(100);  // smaller than the reference area: no reduction
  EXPECT_DOUBLE_EQ(ShapeFactor(sprit, shape, units::Radians(120), units::KnotsToMs(4)), 1.0);
  // A pole boat at 85 degrees uses ISP half way to ISPC; 120 m^2 is far
  // above its reference area, and the factor is held at 0.8.
  const auto pole =
      SpinnakerFunctionsFor(true, 120, 62, RigOf(13.4, 3.9, 3.9, 0), 8.9, KiteRules());
  EXPECT_DOUBLE_EQ(ShapeFactor(pole, shape, units::Radians(85), units::KnotsToMs(4)), 0.8);
}

}  // namespace
}  // namespace orc::rig
