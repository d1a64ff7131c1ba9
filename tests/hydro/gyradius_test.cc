#include "lib/hydro/gyradius.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/rules/rules.h"
#include "tests/hydro/sysser_boat.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroGyradiusRules& GyradiusRules() {
  return rules::DefaultRules().rules.hydro().gyradius();
}

GyradiusTerms Of(const GyradiusInputs& in) {
  return Gyradius(in, 9.45, 10.05, 9840, 0.3194, 1025, GyradiusRules());
}

constexpr double kGyradiusExact = 1e-12;

// Eqs 6.75-6.77: LSMH = 0.3194 (2 x 9.45 + 10.05) = 9.24663 m, KYY = 0.222
// (10.05 + 9.24663) / 2 = 2.141926 m, KYY / LSMH = 0.231644; the fixture's
// unmeasured rig has 2 spreader sets: + 0.002 x (6 - 2) (item 3).
TEST(Gyradius, BaseAndRigCount) {
  const GyradiusTerms t = Of(testing::SysserLike().gyradius);
  const double lsmh = 0.3194 * (2 * 9.45 + 10.05), kyy = 0.222 * (10.05 + lsmh) / 2;
  EXPECT_NEAR(t.lsmh_m, lsmh, kGyradiusExact);
  EXPECT_NEAR(t.kyy_m, kyy, kGyradiusExact);
  EXPECT_NEAR(t.base, kyy / lsmh, kGyradiusExact);
  EXPECT_EQ(t.mast, 0.0);  // the default rig: no adjustment
  EXPECT_NEAR(t.rig_count, 0.008, kGyradiusExact);
  EXPECT_NEAR(t.gyr, kyy / lsmh + 0.008, kGyradiusExact);
}

// Items 1-2: a measured 220 kg rig at 7.0 m above the sheer against the
// default 180 kg at 6.5 m (HBI 1.2 m): m h^2 grows by 220 x 8.2^2 - 180 x
// 7.7^2 = 4120.6 kg m^2, KYY to sqrt(2.141926^2 + 4120.6 / 9840) = 2.237545,
// half of (2.237545 - 2.141926) / 9.24663. No rig count once measured.
TEST(Gyradius, MeasuredMast) {
  GyradiusInputs in = testing::SysserLike().gyradius;
  in.mast_measured = true;
  in.mast_rigging_kg = 220;
  in.mast_rigging_vcg_m = 7.0;
  const GyradiusTerms t = Of(in);
  const double lsmh = 0.3194 * (2 * 9.45 + 10.05), kyy = 0.222 * (10.05 + lsmh) / 2;
  const double kyy_measured = std::sqrt(kyy * kyy + (220 * 8.2 * 8.2 - 180 * 7.7 * 7.7) / 9840);
  EXPECT_NEAR(t.mast, 0.5 * (kyy_measured - kyy) / lsmh, kGyradiusExact);
  EXPECT_EQ(t.rig_count, 0.0);
  // A lighter (carbon) rig lowers the gyradius.
  in.mast_rigging_kg = 120;
  EXPECT_LT(Of(in).mast, 0);
}

TEST(Gyradius, ItemsFourToNine) {
  GyradiusInputs in = testing::SysserLike().gyradius;
  in.spreader_sets = 3;
  in.inner_forestays = 1;
  in.running_backstay_pairs = 3;  // total 7: no increase, never negative
  in.mizzen = true;
  in.carbon_rudder = true;
  in.light_lifelines = true;
  const GyradiusTerms t = Of(in);
  EXPECT_EQ(t.rig_count, 0.0);
  EXPECT_DOUBLE_EQ(t.mizzen, 0.002);
  EXPECT_DOUBLE_EQ(t.carbon_rudder, -0.003);
  EXPECT_DOUBLE_EQ(t.lifelines, -0.005);
  EXPECT_NEAR(t.gyr, t.base + 0.002 - 0.003 - 0.005, kGyradiusExact);
}

// Item 8: (C/R_ADJ + FWD_ADJ) times (0.6763 L + 19.6926 - SA/VOL) / (0.2263 L
// + 2.6926) held in [0, 1], SA/VOL = SA / (9840 / 1025)^(2/3).
TEST(Gyradius, AccommodationFadesWithSailAreaVolume) {
  GyradiusInputs in = testing::SysserLike().gyradius;
  in.forward_accommodation = true;
  in.cruiser_racer_appendix1 = true;
  in.sail_area_m2 = 70;  // SA/VOL 15.50: full 0.004 + 0.006
  EXPECT_NEAR(Of(in).accommodation, 0.01, kGyradiusExact);
  in.sail_area_m2 = 110;  // 24.35: (25.946 - 24.353) / 4.785 = 0.333
  const double lsmh = 0.3194 * (2 * 9.45 + 10.05);
  const double sa_vol = 110 / std::pow(9840 / 1025.0, 2.0 / 3);
  EXPECT_NEAR(Of(in).accommodation,
              0.01 * (0.6763 * lsmh + 19.6926 - sa_vol) / (0.2263 * lsmh + 2.6926), kGyradiusExact);
  in.sail_area_m2 = 140;  // 30.99: none
  EXPECT_EQ(Of(in).accommodation, 0.0);
}

TEST(Gyradius, AnchorAllowanceForCruiserRacers) {
  GyradiusInputs in = testing::SysserLike().gyradius;
  in.anchor_chain_kg = 40;
  in.anchor_chain_x_m = 1.0;      // forward 30 % of LOA 11.5 m
  EXPECT_EQ(Of(in).anchor, 0.0);  // not a Cruiser/Racer
  in.cruiser_racer_division = true;
  // 40 kg 5.23 - 1.0 = 4.23 m forward of the centre of gravity: KYY to
  // sqrt(2.141926^2 + 40 x 4.23^2 / 9840) over LSMH, 0.00182901 (the text
  // gives no formula; the pitch inertia it describes, as for items 1-2).
  const double lsmh = 0.3194 * (2 * 9.45 + 10.05), kyy = 0.222 * (10.05 + lsmh) / 2;
  EXPECT_NEAR(Of(in).anchor, (std::sqrt(kyy * kyy + 40 * 4.23 * 4.23 / 9840) - kyy) / lsmh,
              kGyradiusExact);
  in.anchor_chain_kg = 400;
  in.anchor_chain_x_m = 0;
  EXPECT_DOUBLE_EQ(Of(in).anchor, 0.013);  // capped (0.0265 uncapped)
  in.anchor_chain_x_m = 4;                 // aft of 0.3 LOA: no allowance
  EXPECT_EQ(Of(in).anchor, 0.0);
}

}  // namespace
}  // namespace orc::hydro
