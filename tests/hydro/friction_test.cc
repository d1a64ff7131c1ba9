#include "lib/hydro/friction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/rules/rules.h"
#include "tests/hydro/test_rules.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroAppendageViscousRules& App() { return Hydro().appendage_viscous(); }

// Hand-worked values are given to 1e-9 relative: they are the same
// arithmetic, so only rounding separates them.
constexpr double kFrictionExact = 1e-9;

TEST(CanoeFriction, HughesLineByHand) {
  // 6.1.1 at V 3 m/s, LSM1 9.45 m: Re = 0.85 x 3 x 9.45 / nu = 2.02788e7 with
  // the stand-in nu 1.18831e-6 m^2/s, log10 Re = 7.30704, Cf = 0.066 /
  // (7.30704 - 2.03)^2 = 0.00237008.
  const double re = 0.85 * 3 * 9.45 / Hydro().viscous().kinematic_viscosity_m2s();
  EXPECT_NEAR(re, 2.02788e7, 50);
  EXPECT_NEAR(CanoeFrictionCoefficient(re, Hydro().viscous()),
              0.066 / std::pow(std::log10(re) - 2.03, 2), 0.00237 * kFrictionExact);
}

TEST(AppendageFriction, ValueByHand) {
  // Eq 6.3 (ERRATA reading) at Rn = 3 m/s x 1 m / nu = 2.52459e6, x = log10
  // Rn = 6.40219: 0.2539752 - 0.1363492 x + 0.0278513 x^2 - 0.0025252 x^3 +
  // 0.0000853 x^4 = 0.00327165.
  const double rn = 3.0 * 1.0 / Hydro().viscous().kinematic_viscosity_m2s();
  const double x = std::log10(rn);
  // source: eq 6.3, its coefficients as printed.
  const double cf0 = 0.2539752 - 0.1363492 * x + 0.0278513 * x * x - 0.0025252 * std::pow(x, 3) +
                     0.0000853 * std::pow(x, 4);
  EXPECT_NEAR(AppendageFrictionCoefficient(rn, App()), cf0, 0.00327 * kFrictionExact);
  EXPECT_NEAR(cf0, 0.00327165, 1e-8);
}

// ERRATA: eq 6.3 read with 0.0278513 (log Rn)^2 must stay close to the
// ITTC-57 line 0.075 / (log10 Rn - 2)^2. It is a line with some laminar
// flow: at most 30 % below ITTC at Rn 1e5-1e6, within 5 % from Rn 1e7 on.
TEST(AppendageFriction, FollowsIttc57From1e5To1e8) {
  for (double e = 5; e <= 8.0001; e += 0.05) {
    const double rn = std::pow(10, e);
    const double ittc = 0.075 / ((e - 2) * (e - 2));
    const double ratio = AppendageFrictionCoefficient(rn, App()) / ittc;
    EXPECT_GT(ratio, 0.70) << "Rn 1e" << e;
    EXPECT_LT(ratio, 1.05) << "Rn 1e" << e;
    if (e >= 7) {
      EXPECT_NEAR(ratio, 1, 0.05) << "Rn 1e" << e;
    }
  }
}

TEST(AppendageFriction, PrintedReadingIsNotAFrictionLine) {
  // The text as printed, (0.0278513 log Rn)^2, goes negative at Rn 1e6: the
  // ERRATA reading is the only usable one.
  const double x = 6;
  // source: eq 6.3, its coefficients as printed.
  const double printed = 0.0000853 * std::pow(x, 4) - 0.0025252 * std::pow(x, 3) +
                         std::pow(0.0278513 * x, 2) - 0.1363492 * x + 0.2539752;
  EXPECT_LT(printed, 0);
  EXPECT_GT(AppendageFrictionCoefficient(1e6, App()), 0);
}

TEST(FormFactors, FinWithCap) {
  EXPECT_NEAR(FinFormFactor(0.10, App()), 0.178, kFrictionExact);  // 1.75 x 0.1 + 30 x 0.1^4
  // Eq 6.4 at the 18 % cap: 1.75 x 0.18 + 30 x 0.18^4 = 0.3464928.
  const double at_cap = 1.75 * 0.18 + 30 * std::pow(0.18, 4);
  EXPECT_NEAR(FinFormFactor(0.18, App()), at_cap, kFrictionExact);
  EXPECT_NEAR(FinFormFactor(0.30, App()), at_cap, kFrictionExact);  // capped at 18 %
  EXPECT_EQ(FinFormFactor(0.0, App()), 0.0);
}

TEST(FormFactors, BulbWithCap) {
  // Eq 6.6, -13.1753 t^3 + 9.3842 t^2 - 0.7581 t + 0.1442: 0.2625456 at t =
  // 0.2, 0.3353234 at the 25 % cap.
  const auto kfb = [](double t) {
    return -13.1753 * std::pow(t, 3) + 9.3842 * t * t - 0.7581 * t + 0.1442;
  };
  EXPECT_NEAR(BulbFormFactor(0.20, App()), kfb(0.20), kFrictionExact);
  EXPECT_NEAR(BulbFormFactor(0.40, App()), kfb(0.25), kFrictionExact);  // capped at 25 %
}

TEST(LiftDrag, IncrementAndCap) {
  EXPECT_NEAR(LiftDragIncrement(0.3, App()), 0.0016 * 0.3 + 0.0032 * 0.09, kFrictionExact);
  // Eq 6.7 costs drag whichever side the lift is on: |CL|.
  EXPECT_NEAR(LiftDragIncrement(-0.3, App()), 0.0016 * 0.3 + 0.0032 * 0.09, kFrictionExact);
  // Capped at CL 0.5: 0.0008 + 0.0008, about 20 % of a keel's cf (1 + k).
  EXPECT_NEAR(LiftDragIncrement(1.2, App()), 0.0016, kFrictionExact);
}

TEST(TrimTab, ReductionByHand) {
  // F 2000 N, q 1e4 Pa, A 1.5 m2: CL = 0.75 x 2000 / 15000 = 0.1,
  // CD - 0.0034 = 0.0097 x 0.01 + 0.00029 x 0.1 = 1.26e-4, x 0.33.
  EXPECT_NEAR(TrimTabReduction(2000, 1e4, 1.5, App()), 4.158e-5, 4.158e-5 * kFrictionExact);
  EXPECT_EQ(TrimTabReduction(2000, 0, 1.5, App()), 0);
}

TEST(Centreboard, AreaWithAndWithoutChords) {
  CentreboardData b;
  b.ecm_m = 1.2;
  EXPECT_NEAR(CentreboardArea(b, App()), 2 * 0.6 * 1.44, kFrictionExact);  // eq 6.12
  b.cbtc_m = 0.5;
  b.cbmc_m = 0.6;
  b.cbrc_m = 0.7;
  EXPECT_NEAR(CentreboardArea(b, App()), 2 * 1.2 * (0.5 + 1.2 + 0.7) / 4,
              kFrictionExact);  // eq 6.11
}

}  // namespace
}  // namespace orc::hydro
