#include "lib/hydro/foils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "tests/hydro/sysser_boat.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroFoilRules& FoilRules() { return rules::DefaultRules().rules.hydro().foils(); }

// The fixture's leeward foil: 1.2 m^2, span 3 m, lifting 20 deg to windward
// of vertical, centre 2.2 m to leeward and 1.0 m down. At CL 0.5, q 1e4 Pa
// and 10 deg of heel (eq 3.9): L = 6000 N along a normal now 10 deg to
// windward, so 6000 sin 10 = 1041.89 N to windward and 6000 cos 10 =
// 5908.85 N up (eqs 3.10-3.11); the centre heeled to (2.2 cos 10 - 1.0 sin
// 10, -2.2 sin 10 - 1.0 cos 10) = (1.99293, -1.36683) m gives the vertical
// force's 1.99293 x 5908.85 = 11775.9 N m righting (the side force's moment
// is FHA's at RM4, eq 3.5, not the foil's); eq 3.13 ARe = 2
// (0.92 x 3)^2 / 1.2 = 12.696, eq 3.12 0.5^2 q 1.2 / (pi 12.696) = 75.215
// N. 1e-9 N: the same arithmetic.
TEST(Foils, ForcesByHand) {
  const auto foils = testing::SysserLikeWithFoil().foils;
  const double heel = units::Radians(10), lift = 0.5 * 1e4 * 1.2;
  const double side = lift * std::sin(units::Radians(20) - heel);
  const double up = lift * std::cos(units::Radians(20) - heel);
  const double y = 2.2 * std::cos(heel) - 1.0 * std::sin(heel);
  const double are = 2 * std::pow(0.92 * 3, 2) / 1.2;
  const FoilForces f = FoilLoads(foils, 0.5, 1e4, heel, FoilRules());
  EXPECT_NEAR(f.side_force_n, side, 1e-9);
  EXPECT_NEAR(f.vertical_force_n, up, 1e-9);
  EXPECT_NEAR(f.roll_moment_nm, y * up, 1e-9);
  EXPECT_NEAR(f.induced_drag_n, 0.5 * 0.5 * 1e4 * 1.2 / (std::numbers::pi * are), 1e-9);
  EXPECT_NEAR(f.roll_moment_nm, 11775.9, 0.05);
}

TEST(Foils, LiftCoefficientCappedAt09) {
  const auto foils = testing::SysserLikeWithFoil().foils;
  const FoilForces f = FoilLoads(foils, 1.5, 1e4, units::Radians(10), FoilRules());
  EXPECT_NEAR(f.vertical_force_n, 0.9 * 1e4 * 1.2 * std::cos(units::Radians(10)), 1e-9);
}

TEST(Foils, FlyingClOfEq319) {
  // At 10 deg of heel the normal is 10 deg from vertical: W / (q 1.2 cos 10).
  const auto foils = testing::SysserLikeWithFoil().foils;
  const double cl = FlyingCl(foils, 9840 * 9.81, 1e5, units::Radians(10));
  EXPECT_NEAR(cl, 9840 * 9.81 / (1e5 * 1.2 * std::cos(units::Radians(10))), 1e-12);
  EXPECT_NEAR(FoilLoads(foils, cl, 1e5, units::Radians(10), FoilRules()).vertical_force_n,
              9840 * 9.81, 1e-6);
  EXPECT_EQ(FlyingCl({}, 1, 1, 0), std::numeric_limits<double>::infinity());
}

TEST(Foils, TakeoffSpeedOfEq318) {
  // W = 9840 x 9.81 N on 1.2 cos 20 deg = 1.12763 m^2 at CL 0.9; 1e-12 m/s:
  // the same arithmetic.
  const auto foils = testing::SysserLikeWithFoil().foils;
  const double a_xfoil = 1.2 * std::cos(units::Radians(20));
  EXPECT_NEAR(TakeoffSpeed(foils, 9840 * 9.81, 1025, FoilRules()),
              std::sqrt(9840 * 9.81 / (0.5 * 1025 * 0.9 * a_xfoil)), 1e-12);
  EXPECT_EQ(TakeoffSpeed({}, 9840 * 9.81, 1025, FoilRules()),
            std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace orc::hydro
