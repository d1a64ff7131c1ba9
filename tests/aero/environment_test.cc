// The wind profile and wind triangle of 7.1 (eqs 7.1-7.3) and the speeds
// made good of 7.2.
#include "lib/aero/environment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "lib/core/units.h"

namespace orc::aero {
namespace {

using units::kPi;
using units::Radians;

TEST(WindProfile, LogarithmicGradientOfEq71) {
  const WindProfile p;  // z0 = 0.005 m, z_ref = 10 m
  EXPECT_DOUBLE_EQ(p.Factor(10), 1.0);
  // log(5 / 0.005) / log(10 / 0.005) = log 1000 / log 2000.
  EXPECT_NEAR(p.Factor(5), std::log(1000.0) / std::log(2000.0), 1e-15);
  EXPECT_NEAR(p.Factor(20), std::log(4000.0) / std::log(2000.0), 1e-15);
  EXPECT_GT(p.Factor(20), 1.0);
}

TEST(WindProfile, NoWindAtOrBelowTheRoughnessHeight) {
  const WindProfile p;
  EXPECT_EQ(p.Factor(0.005), 0);
  EXPECT_EQ(p.Factor(0.001), 0);
  EXPECT_EQ(p.Factor(-1), 0);
  EXPECT_GT(p.Factor(0.006), 0);
}

TEST(WindTriangle, HandWorkedBeamReach) {
  // V_T 10 at 90 degrees, V_s 5, upright: across 10, along 5.
  const ApparentWind a = WindTriangle(10, kPi / 2, 5, 0, 1);
  EXPECT_NEAR(a.awa_rad, std::atan2(10.0, 5.0), 1e-15);
  EXPECT_NEAR(a.aws_ms, std::sqrt(125.0), 1e-14);
  // Heeled 30 degrees the cross component is 10 cos 30 = 8.660: AWA 60
  // degrees, AWS exactly 10.
  const ApparentWind h = WindTriangle(10, kPi / 2, 5, Radians(30), 1);
  EXPECT_NEAR(h.awa_rad, Radians(60), 1e-14);
  EXPECT_NEAR(h.aws_ms, 10, 1e-13);
  // The profile factor scales the true wind only, not the boat speed.
  const ApparentWind g = WindTriangle(20, kPi / 2, 5, 0, 0.5);
  EXPECT_NEAR(g.awa_rad, a.awa_rad, 1e-15);
  EXPECT_NEAR(g.aws_ms, a.aws_ms, 1e-14);
}

// Upright, the triangle is the vector sum of the true wind and the wind the
// boat's motion makes, done here with complex numbers (x forward, y to
// windward): every angle of the circle, 1e-12 (rounding of a few operations).
TEST(WindTriangle, UprightEqualsVectorAddition) {
  for (double tws : {0.5, 4.0, 12.0}) {
    for (double vs : {0.0, 1.0, 3.5, 9.0}) {
      for (int deg = 0; deg <= 180; deg += 5) {
        const double twa = Radians(deg);
        // The air moves towards the boat from twa; the boat moves forward.
        const std::complex<double> air = -tws * std::polar(1.0, twa);
        const std::complex<double> relative = air - std::complex<double>(vs, 0);
        const ApparentWind a = WindTriangle(tws, twa, vs, 0, 1);
        EXPECT_NEAR(a.aws_ms, std::abs(relative), 1e-12) << tws << " " << vs << " " << deg;
        if (std::abs(relative) > 1e-9) {
          EXPECT_NEAR(a.awa_rad, std::abs(std::arg(-relative)), 1e-12)
              << tws << " " << vs << " " << deg;
        }
      }
    }
  }
}

TEST(WindTriangle, LimitsOfZeroSpeedAndZeroWind) {
  for (int deg = 0; deg <= 180; deg += 10) {
    // No boat speed, upright: the apparent wind is the true wind.
    const ApparentWind still = WindTriangle(7, Radians(deg), 0, 0, 1);
    EXPECT_NEAR(still.awa_rad, Radians(deg), 1e-14);
    EXPECT_NEAR(still.aws_ms, 7, 1e-14);
    // No wind: the boat's own wind, from ahead.
    const ApparentWind calm = WindTriangle(0, Radians(deg), 4, Radians(15), 1);
    EXPECT_EQ(calm.awa_rad, 0);
    EXPECT_NEAR(calm.aws_ms, 4, 1e-15);
  }
  // Dead downwind faster than the wind: the apparent wind comes from ahead.
  const ApparentWind run = WindTriangle(3, kPi, 5, 0, 1);
  EXPECT_NEAR(run.awa_rad, 0, 1e-15);
  EXPECT_NEAR(run.aws_ms, 2, 1e-14);
}

TEST(WindTriangle, ResolvedOnceEvaluatedAtEveryHeight) {
  const TrueWind wind(9, Radians(70), 4, Radians(20));
  for (double factor : {0.0, 0.6, 1.0, 1.2}) {
    const ApparentWind a = wind.At(factor);
    const ApparentWind b = WindTriangle(9, Radians(70), 4, Radians(20), factor);
    EXPECT_EQ(a.awa_rad, b.awa_rad);
    EXPECT_EQ(a.aws_ms, b.aws_ms);
  }
}

TEST(WindTriangle, HeelNarrowsTheApparentWindAngle) {
  double last = 10;
  for (int heel = 0; heel <= 40; heel += 5) {
    const ApparentWind a = WindTriangle(8, Radians(45), 3, Radians(heel), 1);
    EXPECT_LT(a.awa_rad, last);
    last = a.awa_rad;
  }
}

TEST(SailingAngles, VelocityMadeGoodAndOnCourse) {
  EXPECT_NEAR(VelocityMadeGood(6, Radians(45)), 6 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(VelocityMadeGood(8, Radians(150)), 8 * std::cos(Radians(150)), 1e-14);
  EXPECT_LT(VelocityMadeGood(8, Radians(150)), 0);
  EXPECT_NEAR(VelocityMadeOnCourse(7, Radians(60), Radians(60)), 7, 1e-14);
  EXPECT_NEAR(VelocityMadeOnCourse(7, Radians(90), Radians(60)), 7 * std::cos(Radians(30)), 1e-14);
}

}  // namespace
}  // namespace orc::aero
