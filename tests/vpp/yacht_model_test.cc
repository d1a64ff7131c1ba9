// The parts of the yacht model by hand: the righting moment of eq 3.8 with
// RMV (eq 4.32) and the crew (eq 4.30), the residuals of eqs 3.1 and 3.4 from
// the aero and hydro models' own forces, and the runs of 3.4.
#include "lib/vpp/yacht_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "lib/vpp/models.h"
#include "lib/vpp/runs.h"
#include "tests/support/sample_stages.h"

namespace orc::vpp {
namespace {

using orc::testing::SampleBoatStages;
using units::KnotsToMs;
using units::Radians;

// Through the points of the LPP's curve (a spline through them), RMV and
// the crew as the equations write them.
TEST(RightingMoment, CurveRmvAndCrewByHand) {
  const auto& lpp = SampleBoatStages("cr10").lpp;
  const RightingMoment rm(lpp, RightingMoment::Curve::kSailing, "lpp.pb");
  for (const auto& point : lpp.stability().curve()) {
    EXPECT_NEAR(rm.Hull(point.heel_rad()), point.righting_moment_nm(),
                1e-6 * (1 + std::fabs(point.righting_moment_nm())));
  }
  // Eq 4.32: coefficient x SLR x heel [deg], SLR = V [kn] / sqrt(LSM1 [ft]).
  const double lsm1_ft = units::MetresToFeet(lpp.sailing_trim().lengths().lsm1_m());
  const double v = 3.2, heel = Radians(17);
  EXPECT_NEAR(
      rm.Rmv(v, heel),
      lpp.stability().rmv().coefficient_nm() * units::MsToKnots(v) / std::sqrt(lsm1_ft) * 17, 1e-9);
  // Eq 4.30 x position: half to windward at 20 degrees.
  EXPECT_NEAR(rm.Crew(Radians(20), 0.5),
              0.5 * lpp.stability().crew().crew_rm_upright_nm() * std::cos(Radians(20)), 1e-9);
  EXPECT_NEAR(rm.Total(heel, v, -1), rm.Hull(heel) - rm.Rmv(v, heel) + rm.Crew(heel, -1), 1e-9);
}

TEST(RightingMoment, ABadCurveIsAnInputError) {
  orc::v1::Lpp lpp = SampleBoatStages("cr10").lpp;
  lpp.mutable_stability()->mutable_curve()->DeleteSubrange(3, lpp.stability().curve_size() - 3);
  EXPECT_THROW(RightingMoment(lpp, RightingMoment::Curve::kSailing, "lpp.pb").Hull(0), InputError);
  lpp = SampleBoatStages("cr10").lpp;
  EXPECT_THROW(RightingMoment(lpp, RightingMoment::Curve::kBallastToWindward, "lpp.pb").Hull(0),
               InputError);
}

// The residuals are thrust less drag, and the heeling moment about the
// water plus RM4 times the heeling force less the righting moment, from
// the aero and hydro models' own forces at the state.
TEST(YachtModel, ResidualsComposeTheAeroHydroAndRightingMoment) {
  const auto& s = SampleBoatStages("rc12");
  const VppModels models({&s.lpp, &s.rig, &s.boat}, rules::DefaultRules().rules, {});
  const YachtModel& m = models.model(0, 0);
  const solver::Wind wind{KnotsToMs(14), Radians(45)};
  const solver::Motion motion{3.5, Radians(18)};
  const std::vector<double> u = {0.9, 1.8, 0.7};
  const YachtModel::State st = m.Compute(wind, motion, u);
  const solver::Residuals r = m.Evaluate(wind, motion, u);
  EXPECT_DOUBLE_EQ(r.drive_n,
                   st.aero.thrust_n - st.hydro.total_n);  // eq 3.1 (no spinnaker heel limit)
  const RightingMoment rm(s.lpp, RightingMoment::Curve::kSailing, "lpp.pb");
  const double hm =
      st.aero.heeling_moment_nm + s.lpp.draft().rm4_m() * st.aero.heeling_force_n;  // eq 3.5
  EXPECT_NEAR(r.moment_nm, hm - rm.Total(motion.heel_rad, motion.speed_ms, 0.7),
              1e-6);  // eq 3.4, 3.8
  EXPECT_GT(st.aero.thrust_n, 0);
  EXPECT_GT(st.hydro.total_n, 0);
  EXPECT_DOUBLE_EQ(st.hydro.total_n, st.drag_n);
  // The side force the hull carries is the aero heeling force (eq 3.7, 5.54).
  EXPECT_GT(st.hydro.induced.leeway_rad, 0);
}

// Under spinnaker the soft heel limit of 5.2.3 adds drag beyond its onset,
// quadratic in the excess: with the spinnaker's coefficients and with the
// flying headsail's (rc12's A3, SHW/SFL below 0.85, 5.2.5), not with the
// upwind sails nor a headsail set flying (its Code 0).
TEST(YachtModel, SpinnakerHeelLimitIsSoftAndQuadratic) {
  const auto& s = SampleBoatStages("rc12");
  const auto& rules = rules::DefaultRules().rules;
  const VppModels models({&s.lpp, &s.rig, &s.boat}, rules, {});
  auto configuration = [&](orc::v1::ConfigurationKind kind) {
    for (int c = 0; c < s.rig.configurations_size(); ++c) {
      if (s.rig.configurations(c).kind() == kind) return size_t(c);
    }
    return size_t(0);
  };
  const solver::Wind wind{KnotsToMs(16), Radians(110)};
  const std::vector<double> u = {1, 1, 1};
  const double onset = rules.vpp().spinnaker_heel_onset_deg();
  const double weight = s.lpp.sailing_trim().displacement_kg() * units::kGravity;
  for (auto kind : {orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE,
                    orc::v1::CONFIGURATION_KIND_SPINNAKER_AS_FLYING}) {
    const size_t c = configuration(kind);
    ASSERT_GT(c, 0u) << kind;
    const YachtModel& m = models.model(c, 0);
    EXPECT_EQ(m.Compute(wind, {5, Radians(onset - 1)}, u).heel_limit_n, 0);
    EXPECT_NEAR(m.Compute(wind, {5, Radians(onset + 2)}, u).heel_limit_n,
                rules.vpp().spinnaker_heel_drag_per_deg2() * weight * 4, 1e-6);
  }
  const size_t code0 = configuration(orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL);
  ASSERT_GT(code0, 0u);
  for (size_t c : {size_t(0), code0}) {  // the upwind sails, the Code 0
    EXPECT_EQ(models.model(c, 0).Compute(wind, {5, Radians(onset + 2)}, u).heel_limit_n, 0);
  }
}

// rc12's keel root meets the trough of eq 6.46's wave at about 24 degrees
// of heel at 16 kt and 9.3 kt: there tratio reaches its bound of 0 (eqs
// 6.41-6.42) and the keel-root factor stops falling, so the induced drag's
// growth with heel drops (by about a third). HeelKinks reports that heel;
// the slopes 0.05 degrees either side of it differ by more than 20 %, and
// by less than 2 % a degree away from it, where the drag is smooth.
TEST(YachtModel, HeelKinksAreWhereTheKeelRootMeetsTheWave) {
  const auto& s = SampleBoatStages("rc12");
  const VppModels models({&s.lpp, &s.rig, &s.boat}, rules::DefaultRules().rules, {});
  const YachtModel& m = models.model(0, 0);
  const solver::Wind wind{KnotsToMs(16), Radians(90)};
  const double v = KnotsToMs(9.3);
  const std::vector<double> u = {0.95, 0.93, 1};
  const std::vector<double> kinks =
      m.HeelKinks(wind, {v, Radians(23)}, u, Radians(20), Radians(26));
  ASSERT_EQ(kinks.size(), 1u);
  const double kink = kinks[0];
  EXPECT_GT(kink, Radians(22));
  EXPECT_LT(kink, Radians(26));
  auto slope = [&](double heel) {  // of the induced drag, N per radian
    const double h = Radians(0.01);
    return (m.Compute(wind, {v, heel + h}, u).hydro.induced_n -
            m.Compute(wind, {v, heel - h}, u).hydro.induced_n) /
           (2 * h);
  };
  const double below = slope(kink - Radians(0.05)), above = slope(kink + Radians(0.05));
  EXPECT_LT(above, 0.8 * below);
  EXPECT_NEAR(slope(kink - Radians(1.05)), slope(kink - Radians(0.95)), 0.02 * below);
  // None where the window holds no kink.
  EXPECT_TRUE(m.HeelKinks(wind, {v, Radians(10)}, u, Radians(8), Radians(12)).empty());
}

// 3.4: one run for a conventional boat; the canting keel with daggerboards
// and tanks sails keel on the centreline (boards up, tanks empty) and keel
// The crew position's closed-form derivative is the residuals' own: the
// crew enters the moment linearly and not the drive, so a central
// difference of step 1e-3 agrees to rounding (1e-6 of the moment).
TEST(YachtModel, CrewDerivativeIsTheResidualsDifference) {
  const auto& s = SampleBoatStages("rc12");
  const VppModels models({&s.lpp, &s.rig, &s.boat}, rules::DefaultRules().rules, {});
  const YachtModel& m = models.model(0, 0);
  const solver::Wind wind{KnotsToMs(14), Radians(45)};
  for (double heel : {0.0, 12.0, 25.0}) {
    const solver::Motion motion{3.5, Radians(heel)};
    std::vector<double> u = {0.9, 1.8, 0.3};
    solver::Residuals d;
    ASSERT_TRUE(m.ControlDerivative(wind, motion, u, YachtModel::kCrew, &d));
    EXPECT_FALSE(m.ControlDerivative(wind, motion, u, YachtModel::kFlat, &d));
    ASSERT_TRUE(m.ControlDerivative(wind, motion, u, YachtModel::kCrew, &d));
    u[YachtModel::kCrew] = 0.3 + 1e-3;
    const solver::Residuals hi = m.Evaluate(wind, motion, u);
    u[YachtModel::kCrew] = 0.3 - 1e-3;
    const solver::Residuals lo = m.Evaluate(wind, motion, u);
    EXPECT_EQ(hi.drive_n, lo.drive_n);
    EXPECT_EQ(d.drive_n, 0.0);
    EXPECT_NEAR(d.moment_nm, (hi.moment_nm - lo.moment_nm) / 2e-3, 1e-6 * std::fabs(d.moment_nm))
        << heel;
    EXPECT_LT(d.moment_nm, 0);  // to windward rights the boat
  }
}

// The runs of 3.4 for the sample boats: rc12 has one; ck15 (canting keel,
// water ballast, bilgeboards) the four of 3.4.4 in the text's order, the
// boards down with the keel canted (3.4.3), the tank-full runs on the
// heavier trim.
TEST(Runs, OfTheSampleBoats) {
  EXPECT_EQ(RunsOf(SampleBoatStages("rc12").boat, SampleBoatStages("rc12").lpp, "lpp.pb").size(),
            1u);
  const auto& ck = SampleBoatStages("ck15");
  const std::vector<VppRun> runs = RunsOf(ck.boat, ck.lpp, "lpp.pb");
  ASSERT_EQ(runs.size(), 4u);
  using C = RightingMoment::Curve;
  const C curves[] = {C::kSailing, C::kKeelCanted, C::kWaterToWindward, C::kBallastToWindward};
  for (size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(runs[r].hydro.keel_canted, r % 2 == 1) << r;
    EXPECT_EQ(runs[r].hydro.boards_down, r % 2 == 1) << r;
    EXPECT_EQ(runs[r].hydro.water_ballast, r >= 2) << r;
    EXPECT_EQ(runs[r].curve, curves[r]) << r;
  }
  EXPECT_EQ(runs[0].name, "tanks empty, keel on centreline, boards up");
  EXPECT_EQ(runs[3].name, "windward tank full, keel canted, boards down");
  orc::v1::Lpp no_curve = ck.lpp;
  no_curve.mutable_stability()->mutable_movable_ballast()->clear_curve();
  EXPECT_THROW(RunsOf(ck.boat, no_curve, "lpp.pb"), InputError);
  orc::v1::Lpp no_tank = ck.lpp;
  no_tank.mutable_stability()->clear_water_ballast();
  EXPECT_THROW(RunsOf(ck.boat, no_tank, "lpp.pb"), InputError);
}

}  // namespace
}  // namespace orc::vpp
