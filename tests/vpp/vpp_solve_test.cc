// The velocity prediction of every sample-fleet boat, checked as a designer
// running a VPP would: every converged point balances when its residuals are
// evaluated again at the reported state, speeds and angles are those of
// sailing yachts, and the optimum does not depend on where the search starts.
#include "lib/vpp/vpp_solve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "lib/core/interpolation.h"
#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "lib/vpp/models.h"
#include "tests/support/sample_stages.h"

namespace orc::vpp {
namespace {

using orc::testing::SampleBoatStages;
using units::Degrees;
using units::KnotsToMs;
using units::MsToKnots;
using units::Radians;

const orc::v1::Rules& VppRules() { return rules::DefaultRules().rules; }

VppSolveInputs InputsOf(const orc::testing::SampleStages& s) {
  return {&s.lpp, &s.rig, &s.boat, "lpp.pb", "rig.pb"};
}

// The full polar of a sample boat, solved once per process.
const VppSolveResult& SolvedPolar(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, VppSolveResult> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  return cache.emplace(name, RunVppSolve({}, InputsOf(SampleBoatStages(name)), VppRules()))
      .first->second;
}

// The best polar's speed at an angle (linear between its points).
double BestSpeedAt(const orc::v1::WindPolar& w, double twa) {
  return InterpolateLinear(std::vector<double>(w.twa_rad().begin(), w.twa_rad().end()),
                           std::vector<double>(w.speed_ms().begin(), w.speed_ms().end()), twa);
}

class SamplePolar : public ::testing::TestWithParam<const char*> {};

// The check the issue asks for: the equilibrium tolerance (1e-7 of the
// sails' force and moment at the true wind) holds at every point reported
// converged, evaluated again from the reported speed, heel and controls.
TEST_P(SamplePolar, EveryConvergedPointBalancesWhenEvaluatedAgain) {
  const auto& stages = SampleBoatStages(GetParam());
  const VppSolveResult& result = SolvedPolar(GetParam());
  const VppModels models(InputsOf(stages), VppRules(), {});
  EXPECT_DOUBLE_EQ(models.flat8(), result.flat8);
  long checked = 0;
  for (const auto& wind : result.polar.winds()) {
    for (const auto& cp : wind.configurations()) {
      const size_t c = size_t(cp.configuration());
      for (const auto& p : cp.points()) {
        if (!p.converged()) continue;
        const YachtModel& model = models.model(c, size_t(p.run()));
        const solver::Wind w{wind.tws_ms(), p.twa_rad()};
        const solver::Residuals r =
            model.Evaluate(w, {p.speed_ms(), p.heel_rad()}, models.ControlsOf(c, p));
        SCOPED_TRACE(cp.configuration());
        EXPECT_LE(std::fabs(r.drive_n), 1e-7 * model.ForceScale(w))
            << MsToKnots(wind.tws_ms()) << " kt, " << Degrees(p.twa_rad()) << " deg";
        if (p.heel_rad() > 0) {
          EXPECT_LE(std::fabs(r.moment_nm), 1e-7 * model.MomentScale(w))
              << MsToKnots(wind.tws_ms()) << " kt, " << Degrees(p.twa_rad()) << " deg";
        } else {
          EXPECT_LE(r.moment_nm, 1e-7 * model.MomentScale(w));  // upright, moment to spare
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_EQ(result.summary.not_converged, 0) << result.summary.warnings.front();
  // A balanced point short of the optimiser's tolerance is rare: under 2 %.
  EXPECT_LT(result.summary.not_optimal, 0.02 * double(result.summary.points));
}

// Speeds rise with the wind in light and medium air (before de-powering),
// at every certificate angle and in beat and run VMG.
TEST_P(SamplePolar, SpeedsRiseWithTheWindInLightAndMediumAir) {
  const auto& winds = SolvedPolar(GetParam()).polar.winds();
  for (int i = 1; i < winds.size() && MsToKnots(winds[i].tws_ms()) <= 12.01; ++i) {
    for (double deg : {52.0, 60.0, 75.0, 90.0, 110.0, 120.0, 135.0, 150.0}) {
      EXPECT_GT(BestSpeedAt(winds[i], Radians(deg)), BestSpeedAt(winds[i - 1], Radians(deg)))
          << MsToKnots(winds[i].tws_ms()) << " kt, " << deg << " deg";
    }
    EXPECT_GT(winds[i].beat().vmg_ms(), winds[i - 1].beat().vmg_ms())
        << MsToKnots(winds[i].tws_ms());
    EXPECT_GT(winds[i].run().vmg_ms(), winds[i - 1].run().vmg_ms()) << MsToKnots(winds[i].tws_ms());
  }
}

// Beat angles of a sailing yacht (35 to 50 degrees at the certificate's
// wind speeds), the heel the boat sails at within the limits (rail-under
// drag from 30 degrees holds it within a few degrees of that, 5.2.3's soft
// limit near 21.5 degrees under spinnaker; a slower configuration may heel
// more, overpowered, where it is not the one sailed), and de-powering used
// in a breeze.
//
// A foiler (foil9) beats flying once the wind lets it (3.5.3): it flies
// only at or above the take-off speed of eq 3.18 (near 10 kt of boat
// speed), which it first reaches on a close reach, and flying sheds the
// canoe body's drag, so its VMG-optimal beat is then wider, as real
// foilers sail it: up to 60 degrees, at a speed above the take-off speed.
// Where it does not fly it beats as any yacht.
TEST_P(SamplePolar, AnglesHeelAndTrimAreASailingYachts) {
  const auto& polar = SolvedPolar(GetParam()).polar;
  const auto configs =
      VppModels(InputsOf(SampleBoatStages(GetParam())), VppRules(), {}).SolverConfigurations();
  bool depowered = false;
  for (const auto& wind : polar.winds()) {
    const double tws_kt = MsToKnots(wind.tws_ms());
    double takeoff = 0;  // of the beat's configuration's flying run (0: none)
    for (const auto& run : configs[size_t(wind.beat().configuration())].runs)
      takeoff = std::max(takeoff, run.takeoff_speed_ms);
    const bool flown = takeoff > 0 && wind.beat().speed_ms() >= takeoff;
    if (tws_kt >= 5.9 && tws_kt <= 20.1) {
      EXPECT_GE(Degrees(wind.beat().twa_rad()), 35) << tws_kt;
      EXPECT_LE(Degrees(wind.beat().twa_rad()), flown ? 60 : 50) << tws_kt;
    }
    for (int i = 1; i + 1 < wind.twa_rad_size(); ++i) {
      const int c = wind.configuration(i);
      const auto kind = polar.configurations(c).kind();
      const bool spinnaker = kind == orc::v1::SAIL_SET_KIND_SYMMETRIC_SPINNAKER ||
                             kind == orc::v1::SAIL_SET_KIND_ASYMMETRIC_ON_POLE ||
                             kind == orc::v1::SAIL_SET_KIND_ASYMMETRIC_ON_CENTERLINE;
      for (const auto& p : wind.configurations(c).points()) {
        if (std::fabs(p.twa_rad() - wind.twa_rad(i)) > 1e-9) continue;
        EXPECT_LT(Degrees(p.heel_rad()), spinnaker ? 23.5 : 36.0)
            << tws_kt << " kt, " << Degrees(p.twa_rad());
      }
    }
    for (const auto& cp : wind.configurations()) {
      if (polar.configurations(cp.configuration()).kind() != orc::v1::SAIL_SET_KIND_UPWIND)
        continue;
      for (const auto& p : cp.points()) {
        if (tws_kt >= 19.9 && p.converged() && p.twa_rad() < Radians(60)) {
          depowered |= p.flat() < 0.999 || p.reef() < 0.999;
        }
      }
    }
  }
  EXPECT_TRUE(depowered) << "no flat or reef used upwind in 20 kt";
}

INSTANTIATE_TEST_SUITE_P(SampleFleet, SamplePolar, ::testing::ValuesIn(orc::testing::kSampleBoats));

// A displacement cruiser-racer does not plane: its speed-length ratio stays
// below 1.6 (V in kt over the root of LWL in ft; hull speed is 1.34) up to
// 16 kt of wind.
TEST(SamplePolarCruisers, DisplacementBoatsDoNotPlane) {
  for (const char* name : {"cr10", "cb11"}) {
    const double lwl_ft = units::MetresToFeet(SampleBoatStages(name).lpp.sailing_trim().lwl_m());
    for (const auto& wind : SolvedPolar(name).polar.winds()) {
      if (MsToKnots(wind.tws_ms()) > 16.01) continue;
      for (double v : wind.speed_ms()) EXPECT_LT(MsToKnots(v) / std::sqrt(lwl_ft), 1.6) << name;
    }
  }
}

// The optimum found from a cold start, from a neighbour on either side and
// from the same angle at another wind speed agree to 1e-5 of the speed (0.1
// s/NM is 2e-4 at 500 s/NM), so a certificate does not move with the start.
TEST(SamplePolarStarts, TheOptimumDoesNotDependOnTheStart) {
  const auto& stages = SampleBoatStages("rc12");
  const VppModels models(InputsOf(stages), VppRules(), {});
  const YachtModel& model = models.model(0, 0);  // main + jib upwind
  for (const auto& [tws_kt, twa_deg] : {std::pair{12.0, 52.0}, {20.0, 60.0}, {6.0, 90.0}}) {
    const solver::Wind wind{KnotsToMs(tws_kt), Radians(twa_deg)};
    const solver::Optimum cold = solver::MaximizeSpeed(model, wind);
    ASSERT_TRUE(cold.ok());
    for (const solver::Wind& from : {solver::Wind{wind.tws_ms, wind.twa_rad - Radians(6)},
                                     solver::Wind{wind.tws_ms, wind.twa_rad + Radians(10)},
                                     solver::Wind{KnotsToMs(tws_kt - 2), wind.twa_rad},
                                     solver::Wind{KnotsToMs(tws_kt + 4), wind.twa_rad}}) {
      const solver::Optimum start = solver::MaximizeSpeed(model, from);
      const solver::Optimum warm = solver::MaximizeSpeed(model, wind, &start);
      ASSERT_TRUE(warm.ok());
      EXPECT_NEAR(warm.equilibrium.motion.speed_ms, cold.equilibrium.motion.speed_ms,
                  1e-5 * cold.equilibrium.motion.speed_ms)
          << tws_kt << " kt " << twa_deg << " deg from " << MsToKnots(from.tws_ms) << " kt "
          << Degrees(from.twa_rad) << " deg";
    }
  }
}

// Same inputs, same polar, to the byte.
TEST(SamplePolarDeterminism, SameInputsSameBytes) {
  const auto& stages = SampleBoatStages("cr10");
  VppSolveOptions options;
  options.polar.tws_ms = {KnotsToMs(6), KnotsToMs(16)};
  const std::string a =
      RunVppSolve(options, InputsOf(stages), VppRules()).polar.SerializeAsString();
  const std::string b =
      RunVppSolve(options, InputsOf(stages), VppRules()).polar.SerializeAsString();
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace orc::vpp
