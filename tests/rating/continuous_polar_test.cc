#include "lib/rating/continuous_polar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/rating/rated_polar.h"

namespace orc::rating {
namespace {

using units::Radians;

// A polar of constant speed between two angles: an arc of a circle, whose
// hull is the arc closed by a tacking edge upwind and a gybing edge downwind.
ContinuousPolar Arc(double speed_ms, double from_deg, double to_deg, double knot_step_deg = 2) {
  std::vector<PolarKnot> knots;
  for (double a = from_deg; a < to_deg - 1e-9; a += knot_step_deg)
    knots.push_back({Radians(a), speed_ms});
  knots.push_back({Radians(to_deg), speed_ms});
  return ContinuousPolar(knots, Radians(0.1));
}

// The chord of the sampled arc is inside the arc by at most 1 - cos(step/2).
const double kChord = 1 - std::cos(Radians(0.05));  // 0.1 deg sampling

TEST(ContinuousPolar, ArcGivesTackingAndGybingOptima) {
  const double v = 2.0, beta = 40, gamma = 140;
  ContinuousPolar polar = Arc(v, beta, gamma);
  EXPECT_NEAR(polar.Beat().vmg_ms, v * std::cos(Radians(beta)), 1e-12);
  EXPECT_NEAR(units::Degrees(polar.Beat().twa_rad), beta, 1e-9);
  EXPECT_NEAR(polar.Run().vmg_ms, -v * std::cos(Radians(gamma)), 1e-12);
  EXPECT_NEAR(units::Degrees(polar.Run().twa_rad), gamma, 1e-9);
}

TEST(ContinuousPolar, VmcTacksBelowTheBeatAngleAndGybesAboveTheGybeAngle) {
  const double v = 2.0, beta = 40, gamma = 140;
  ContinuousPolar polar = Arc(v, beta, gamma);
  for (double c : {0.0, 10.0, 25.0, 39.0}) {
    EXPECT_NEAR(polar.Vmc(Radians(c)), v * std::cos(Radians(beta)) / std::cos(Radians(c)), 1e-12)
        << c;
  }
  for (double c : {45.0, 90.0, 120.0, 135.0})
    EXPECT_NEAR(polar.Vmc(Radians(c)), v, v * kChord) << c;
  for (double c : {141.0, 150.0, 165.0, 180.0}) {
    EXPECT_NEAR(polar.Vmc(Radians(c)), v * std::cos(Radians(gamma)) / std::cos(Radians(c)), 1e-12)
        << c;
  }
}

TEST(ContinuousPolar, MeanCourseTimeIsTheExactIntegral) {
  // (1/pi) [tan(beta)/(2v) ... ]: integral of cos(c)/(v cos beta) over [0, beta]
  // is tan(beta)/v, the arc gives (gamma - beta)/v, the gybing part
  // tan(pi - gamma)/v.
  const double v = 2.0, beta = Radians(40), gamma = Radians(140);
  ContinuousPolar polar = Arc(v, 40, 140);
  const double expected =
      (std::tan(beta) / v + (gamma - beta) / v + std::tan(units::kPi - gamma) / v) / units::kPi;
  EXPECT_NEAR(polar.MeanCourseTime(), expected, expected * kChord);
}

TEST(ContinuousPolar, ConvexPolarSailsStraight) {
  // r = 2 + sin^2/2, convex (r^2 + 2 r'^2 - r r'' > 0), fastest reaching:
  // VMC equals speed between the optima, and the spline passes through its
  // knots. Near 180, VMG = 2 - eps^2/2: the run is dead downwind.
  std::vector<PolarKnot> knots;
  for (double a = 30; a <= 180; a += 2) {
    knots.push_back({Radians(a), 2.0 + 0.5 * std::pow(std::sin(Radians(a)), 2)});
  }
  ContinuousPolar polar(knots, Radians(0.1));
  for (const PolarKnot& k : knots) EXPECT_NEAR(polar.Speed(k.twa_rad), k.speed_ms, 1e-12);
  EXPECT_NEAR(polar.Vmc(Radians(90)), 2.5, 1e-6);
  // Dead downwind is on the hull: the run is sailed at 180, but for the
  // natural spline's end (y'' = 0 where r'' = 1), which bulges by 1e-5.
  EXPECT_NEAR(units::Degrees(polar.Run().twa_rad), 180, 0.5);
  EXPECT_NEAR(polar.Run().vmg_ms, 2.0, 1e-4);
}

TEST(ContinuousPolar, BridgesADentBetweenTheOptima) {
  // A dent at 90 deg (slower by 20 %) is crossed on two headings: the VMC
  // there beats the straight-line speed.
  std::vector<PolarKnot> knots;
  for (double a = 40; a <= 140; a += 2) {
    double dent = 0.4 * std::exp(-std::pow((a - 90) / 6, 2));
    knots.push_back({Radians(a), 2.0 - dent});
  }
  ContinuousPolar polar(knots, Radians(0.1));
  EXPECT_LT(polar.Speed(Radians(90)), 1.61);
  EXPECT_GT(polar.Vmc(Radians(90)), 1.9);
}

TEST(ContinuousPolar, RejectsKnotsOutOfOrder) {
  std::vector<PolarKnot> knots = {{Radians(90), 2}, {Radians(60), 2}};
  EXPECT_THROW(ContinuousPolar(knots, Radians(0.1)), InternalError);
}

// A run optimum a hair short of 180 deg (found on a real boat of the shared
// feed: 179.964 deg) once took the 180 deg knot with it, so that the
// DW180 allowance asked the polar outside its range (an internal error).
TEST(PolarOfRatedWind, ARunOptimumJustShortOf180KeepsThePolarTo180) {
  orc::v1::RatedWind w;
  w.set_tws_ms(6);
  for (double a = 40; a <= 178; a += 2) {
    w.add_twa_rad(Radians(a));
    w.add_speed_ms(3 + 0.01 * a);
  }
  for (double a : {179.964, 180.0}) {
    w.add_twa_rad(Radians(a));
    w.add_speed_ms(4.8);
  }
  w.set_beat_twa_rad(Radians(40));
  w.set_beat_speed_ms(3.4);
  w.set_run_twa_rad(Radians(179.964));
  w.set_run_speed_ms(4.8);
  const ContinuousPolar polar = PolarOfRatedWind(w, Radians(0.1));
  EXPECT_NEAR(polar.Speed(units::kPi), 4.8, 1e-9);  // the knot itself
  // A run optimum 0.1 deg or more short of 180 keeps its own knot.
  w.set_twa_rad(70, Radians(179.8));
  w.set_run_twa_rad(Radians(179.8));
  EXPECT_NEAR(PolarOfRatedWind(w, Radians(0.1)).Speed(Radians(179.8)), 4.8, 1e-9);
}

}  // namespace
}  // namespace orc::rating
