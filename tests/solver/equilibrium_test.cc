#include "lib/solver/equilibrium.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "tests/solver/toy_boat.h"

namespace orc::solver {
namespace {

using testing::ToyBoat;

// The closed form is solved by bisection to 1e-15 rad; the solver's
// tolerance (1e-7 of the scales: 1e-4 N, 6e-3 N m here) bounds its error in
// speed and heel to about 1e-8.
constexpr double kTol = 1e-6;

// Both residuals, re-evaluated at the reported state, within the tolerance
// of EquilibriumOptions.
void ExpectBalancedAtReportedState(const ToyBoat& boat, const Wind& wind,
                                   const std::vector<double>& u, const Equilibrium& e) {
  const Residuals r = boat.Evaluate(wind, e.motion, u);
  EXPECT_LE(std::fabs(r.drive_n), 1e-7 * boat.ForceScale(wind));
  if (e.status == EquilibriumStatus::kBalanced) {
    EXPECT_LE(std::fabs(r.moment_nm), 1e-7 * boat.MomentScale(wind));
  } else {
    EXPECT_EQ(e.status, EquilibriumStatus::kUpright);
    EXPECT_LE(r.moment_nm, 0);
  }
  EXPECT_DOUBLE_EQ(r.drive_n, e.residuals.drive_n);
}

TEST(Equilibrium, MatchesTheClosedFormFromAnyStart) {
  ToyBoat boat;
  for (double tws : {3.0, 6.0, 10.0}) {
    for (Motion guess : {Motion{0.5, 0.0}, Motion{5, 0.3}, Motion{20, 1.1}}) {
      std::vector<double> u{0.8, 1.0};
      Equilibrium e = SolveEquilibrium(boat, {tws, 0.8}, u, guess);
      ASSERT_TRUE(e.ok()) << StatusName(e.status) << " at " << tws;
      EXPECT_NEAR(e.motion.heel_rad, boat.ExactHeel(tws, 0.8, 1.0), kTol) << tws;
      EXPECT_NEAR(e.motion.speed_ms, boat.ExactSpeed(tws, 0.8, 0.8, 1.0), kTol) << tws;
      ExpectBalancedAtReportedState(boat, {tws, 0.8}, u, e);
    }
  }
}

TEST(Equilibrium, LightAirIsUpright) {
  ToyBoat boat;
  std::vector<double> u{1.0, 1.0};
  for (Motion guess : {Motion{1, 0.1}, Motion{0.05, 0.0}, Motion{25, 1.0}}) {
    Equilibrium e = SolveEquilibrium(boat, {1.0, 0.8}, u, guess);
    EXPECT_EQ(e.status, EquilibriumStatus::kUpright);
    EXPECT_EQ(e.motion.heel_rad, 0.0);
    EXPECT_NEAR(e.motion.speed_ms, boat.ExactSpeed(1.0, 0.8, 1.0, 1.0), kTol);
    ExpectBalancedAtReportedState(boat, {1.0, 0.8}, u, e);
  }
}

// With induced drag growing as 1/v^2, thrust equals drag twice: at a
// crawl, where the drive rises with speed (a boat slowed there stops), and
// at the sailing speed. Every start must give the sailing speed.
TEST(Equilibrium, TheFalseLowSpeedRootIsNeverTaken) {
  ToyBoat boat;
  boat.induced = 2e-6;
  const Wind wind{6, 0.8};
  std::vector<double> u{1.0, 1.0};
  const double heel = boat.ExactHeel(6, 1.0, 1.0);
  // Thrust and the side force depend on heel only; the roots in speed of
  // a T = b v^2 + i s^2 / v^2 at that heel, by bisection on each branch.
  const double q = 36, cos2 = std::pow(std::cos(heel), 2);
  const double thrust = boat.a * q * cos2 * boat.Drive(0.8), side = boat.c * q * cos2 / 10;
  auto drive = [&](double v) {
    return thrust - boat.b * v * v - boat.induced * side * side / (v * v);
  };
  const double vmax = std::sqrt(std::sqrt(boat.induced * side * side / boat.b));  // drive's maximum
  ASSERT_GT(drive(vmax), 0);
  double lo = vmax, hi = 30, flo = 0.01, fhi = vmax;
  for (int i = 0; i < 200; ++i) (drive(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  for (int i = 0; i < 200; ++i) (drive(0.5 * (flo + fhi)) > 0 ? fhi : flo) = 0.5 * (flo + fhi);
  ASSERT_LT(flo, 0.5 * lo);  // two distinct roots
  for (Motion guess :
       {Motion{flo, heel}, Motion{0.5 * flo, 0.0}, Motion{1, 0.1}, Motion{lo, heel}}) {
    Equilibrium e = SolveEquilibrium(boat, wind, u, guess);
    ASSERT_TRUE(e.ok()) << StatusName(e.status);
    EXPECT_NEAR(e.motion.speed_ms, lo, kTol) << "from " << guess.speed_ms;
    ExpectBalancedAtReportedState(boat, wind, u, e);
  }
}

// A drag step across the sailing speed leaves no state where thrust equals
// drag: the solver must say so, not report the bracket's end as balanced.
TEST(Equilibrium, ADragStepAcrossTheRootIsNotBalanced) {
  ToyBoat boat;
  const double v = boat.ExactSpeed(6, 0.8, 1.0, 1.0);
  boat.step_speed = v * 0.99;
  boat.step_factor = 1.3;
  std::vector<double> u{1.0, 1.0};
  const Equilibrium e = SolveEquilibrium(boat, {6, 0.8}, u, {1, 0.1});
  EXPECT_EQ(e.status, EquilibriumStatus::kFailed);
  EXPECT_GT(std::fabs(e.residuals.drive_n), 1e-7 * boat.ForceScale({6, 0.8}));
}

// Drag that dips with speed (non-monotonic, as the RR blending zone may
// be): thrust meets drag up to three times. The boat sails at the largest
// root on the stable branch, from any start; the roots are found here by a
// scan of the closed form (the heel does not depend on the speed).
TEST(Equilibrium, ADragDipGivesTheLargestStableRoot) {
  ToyBoat boat;
  const double tws = 6, twa = 0.8;
  const double v0 = boat.ExactSpeed(tws, twa, 1.0, 1.0);
  boat.dip_depth = 0.08;
  boat.dip_speed = 1.04 * v0;
  boat.dip_width = 0.02 * v0;
  const double heel = boat.ExactHeel(tws, 1.0, 1.0);
  const std::vector<double> u{1.0, 1.0};
  auto drive = [&](double v) { return boat.Evaluate({tws, twa}, {v, heel}, u).drive_n; };
  std::vector<double> roots;
  for (double v = 0.5 * v0; v < 1.5 * v0; v += 1e-4 * v0) {
    if ((drive(v) > 0) != (drive(v + 1e-4 * v0) > 0)) {
      double lo = v, hi = v + 1e-4 * v0;
      for (int i = 0; i < 100; ++i)
        ((drive(0.5 * (lo + hi)) > 0) == (drive(lo) > 0) ? lo : hi) = 0.5 * (lo + hi);
      roots.push_back(0.5 * (lo + hi));
    }
  }
  ASSERT_EQ(roots.size(), 3u) << "the dip must make three roots";
  for (Motion guess :
       {Motion{1, 0.1}, Motion{roots[0], heel}, Motion{roots[1], heel}, Motion{20, 0.5}}) {
    const Equilibrium e = SolveEquilibrium(boat, {tws, twa}, u, guess);
    ASSERT_TRUE(e.ok()) << StatusName(e.status) << " from " << guess.speed_ms;
    EXPECT_NEAR(e.motion.speed_ms, roots[2], kTol) << "from " << guess.speed_ms;
    ExpectBalancedAtReportedState(boat, {tws, twa}, u, e);
  }
}

// NaN residuals near the root (a model defect) are never balanced.
TEST(Equilibrium, NaNNearTheRootIsNotBalanced) {
  ToyBoat boat;
  const double v = boat.ExactSpeed(6, 0.8, 1.0, 1.0);
  boat.nan_from = 0.95 * v;
  boat.nan_to = 1.05 * v;
  std::vector<double> u{1.0, 1.0};
  for (Motion guess : {Motion{1, 0.1}, Motion{v, 0.3}}) {
    const Equilibrium e = SolveEquilibrium(boat, {6, 0.8}, u, guess);
    EXPECT_FALSE(e.ok()) << StatusName(e.status) << " at " << e.motion.speed_ms;
  }
}

TEST(Equilibrium, OverpoweredAndNoDriveAreReported) {
  ToyBoat boat;
  boat.k = 2000;  // a dinghy without crew: capsizes in a breeze
  std::vector<double> u{1.0, 0.0};
  EXPECT_EQ(SolveEquilibrium(boat, {15, 0.8}, u, {3, 0.3}).status, EquilibriumStatus::kOverpowered);
  ToyBoat stopped;
  stopped.a = 0;  // no thrust at all
  const EquilibriumOptions options;
  Equilibrium e = SolveEquilibrium(stopped, {5, 0.8}, u, {3, 0.3}, options);
  EXPECT_EQ(e.status, EquilibriumStatus::kNoDrive);
  EXPECT_EQ(e.motion.speed_ms, options.min_speed_ms);
}

// Every kind of ending (balanced, upright, overpowered, no drive, the
// false low-speed root, a dip of the drag): the evaluations reported are
// the model's calls, states it evaluated before being looked up, not
// counted again.
TEST(Equilibrium, TheEvaluationsReportedAreTheModelsCalls) {
  ToyBoat plain, dinghy, stopped, induced, dipped;
  dinghy.k = 2000;
  stopped.a = 0;
  induced.induced = 2e-6;
  const double v0 = plain.ExactSpeed(6, 0.8, 1.0, 1.0);
  dipped.dip_depth = 0.08;
  dipped.dip_speed = 1.04 * v0;
  dipped.dip_width = 0.02 * v0;
  struct Case {
    const ToyBoat* boat;
    double tws, crew;
    Motion guess;
  };
  std::set<EquilibriumStatus> endings;
  for (const Case& k : {Case{&plain, 6, 1, {1, 0.1}}, Case{&plain, 1, 1, {0.5, 0.2}},
                        Case{&dinghy, 15, 0, {3, 0.3}}, Case{&stopped, 5, 0, {3, 0.3}},
                        Case{&induced, 6, 1, {0.01, 0.3}}, Case{&dipped, 6, 1, {20, 0.5}}}) {
    testing::CountedModel counted(*k.boat);
    const std::vector<double> u{1.0, k.crew};
    const Equilibrium e = SolveEquilibrium(counted, {k.tws, 0.8}, u, k.guess);
    endings.insert(e.status);
    EXPECT_EQ(e.evaluations, counted.calls) << StatusName(e.status) << " at TWS " << k.tws;
    EXPECT_DOUBLE_EQ(k.boat->Evaluate({k.tws, 0.8}, e.motion, u).drive_n, e.residuals.drive_n)
        << StatusName(e.status) << " at TWS " << k.tws;
  }
  EXPECT_EQ(endings, (std::set<EquilibriumStatus>{
                         EquilibriumStatus::kBalanced, EquilibriumStatus::kUpright,
                         EquilibriumStatus::kOverpowered, EquilibriumStatus::kNoDrive}));
}

TEST(EquilibriumOptions, ValidityNamesTheConstraint) {
  EquilibriumOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.min_speed_ms = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("min_speed_ms"), std::string::npos);
}

}  // namespace
}  // namespace orc::solver
