// The special runs of 3.4.4 and 3.5 on the sample boats made for them:
// water ballast (wb12), fresh water ballast, DSS and foils.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/hydro/adapter.h"
#include "lib/rules/rules.h"
#include "lib/solver/optimizer.h"
#include "lib/vpp/models.h"
#include "lib/vpp/runs.h"
#include "lib/vpp/vpp_solve.h"
#include "tests/support/sample_stages.h"

namespace orc::vpp {
namespace {

using orc::testing::SampleBoatStages;
using units::KnotsToMs;
using units::Radians;

const orc::v1::Rules& SpecialRules() { return rules::DefaultRules().rules; }

VppSolveInputs SpecialInputs(const orc::testing::SampleStages& s) {
  return {&s.lpp, &s.rig, &s.boat, "lpp.pb", "rig.pb"};
}

size_t UpwindOf(const orc::testing::SampleStages& s) {
  for (int c = 0; c < s.rig.configurations_size(); ++c) {
    if (s.rig.configurations(c).kind() == orc::v1::CONFIGURATION_KIND_UPWIND) return size_t(c);
  }
  ADD_FAILURE() << "no upwind configuration";
  return 0;
}

// The best speed of one run at a wind (0 when it finds no equilibrium),
// continued from 4 kt in steps of 2 kt as the polar solver does (a cold
// start in a breeze may find no drive).
double RunSpeed(const VppModels& m, size_t c, size_t r, double tws_kt, double twa_deg) {
  solver::Optimum o;
  for (double tws = 4; tws <= tws_kt + 1e-9; tws += 2) {
    const solver::Optimum start = o;
    o = solver::MaximizeSpeed(m.model(c, r), {KnotsToMs(tws), Radians(twa_deg)},
                              start.ok() ? &start : nullptr);
  }
  EXPECT_TRUE(o.ok()) << tws_kt << " kt " << twa_deg << " deg run " << r << ": "
                      << solver::StatusName(o.equilibrium.status) << " " << o.unsailable;
  return o.ok() ? o.equilibrium.motion.speed_ms : 0.0;
}

// wb12's two runs of 3.4.4: the tank-full run sails on lpp's heavier trim
// (its displacement, a larger wetted surface) and the ballasted curve.
TEST(WaterBallast, TheTankFullRunIsTheHeavierBoat) {
  const auto& wb = SampleBoatStages("wb12");
  const std::vector<VppRun> runs = RunsOf(wb.boat, wb.lpp, "lpp.pb");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].name, "tanks empty");
  EXPECT_EQ(runs[1].name, "windward tank full");
  EXPECT_FALSE(runs[0].hydro.water_ballast);
  EXPECT_TRUE(runs[1].hydro.water_ballast);
  EXPECT_EQ(runs[1].curve, RightingMoment::Curve::kWaterToWindward);
  const hydro::HydroParameters dry =
      hydro::HydroParametersFrom(wb.lpp, wb.boat, wb.rig, runs[0].hydro);
  const hydro::HydroParameters full =
      hydro::HydroParametersFrom(wb.lpp, wb.boat, wb.rig, runs[1].hydro);
  const double water = wb.lpp.stability().water_ballast().water_kg();
  EXPECT_NEAR(water, 0.70 * 1025, 1e-9);
  EXPECT_NEAR(full.displacement_kg - dry.displacement_kg, water, 1e-6 * dry.displacement_kg);
  for (size_t h = 0; h < dry.conditions.size(); ++h) {
    EXPECT_GT(full.conditions[h].wetted_area_m2, dry.conditions[h].wetted_area_m2) << h;
    EXPECT_GT(full.conditions[h].canoe_volume_m3, dry.conditions[h].canoe_volume_m3) << h;
  }
  const RightingMoment empty(wb.lpp, runs[0].curve, "lpp.pb");
  const RightingMoment filled(wb.lpp, runs[1].curve, "lpp.pb", true);
  for (double deg : {5.0, 15.0, 25.0}) {
    // The water's moment, about 0.7 t at 2 m, is 10-25 % of the hull's.
    EXPECT_GT(filled.Hull(Radians(deg)), 1.05 * empty.Hull(Radians(deg))) << deg;
  }
}

// What the tanks are for: in a breeze upwind the windward tank full is
// faster (by more than the optimiser's 1e-5), in light air the extra
// weight is slower. Each run is optimised on its own.
TEST(WaterBallast, FasterUpwindInABreezeSlowerInLightAir) {
  const auto& wb = SampleBoatStages("wb12");
  const VppModels m(SpecialInputs(wb), SpecialRules(), {});
  const size_t c = UpwindOf(wb);
  const double breeze_empty = RunSpeed(m, c, 0, 16, 45), breeze_full = RunSpeed(m, c, 1, 16, 45);
  const double light_empty = RunSpeed(m, c, 0, 4, 45), light_full = RunSpeed(m, c, 1, 4, 45);
  ASSERT_GT(breeze_empty * light_empty, 0);
  EXPECT_GT(breeze_full, 1.005 * breeze_empty);
  EXPECT_LT(light_full, light_empty);
}

// The polar takes the best run at every point and names it.
TEST(WaterBallast, ThePolarNamesTheRunOfEveryPoint) {
  const auto& wb = SampleBoatStages("wb12");
  solver::PolarOptions po;
  po.tws_ms = {KnotsToMs(4), KnotsToMs(16)};
  VppSolveOptions o;
  o.polar = po;
  const VppSolveResult r = RunVppSolve(o, SpecialInputs(wb), SpecialRules());
  const size_t c = UpwindOf(wb);
  ASSERT_EQ(r.polar.configurations(int(c)).runs_size(), 2);
  auto run_at = [&](int w, double twa_deg) {
    for (const auto& cp : r.polar.winds(w).configurations()) {
      if (cp.configuration() != int(c)) continue;
      for (const auto& p : cp.points()) {
        if (std::fabs(units::Degrees(p.twa_rad()) - twa_deg) < 1e-6) return p.run();
      }
    }
    return -1;
  };
  EXPECT_EQ(run_at(0, 46), 0);
  EXPECT_EQ(run_at(1, 46), 1);
}

// fw11's fresh water ballast (3.4.4, 2016): never emptied, so both runs
// carry its weight (0.35 m^3 of fresh water); one shifts it to windward,
// the other keeps it on the centreline, where it gives no moment upright.
TEST(FreshWaterBallast, TheWaterIsAlwaysAboard) {
  const auto& fw = SampleBoatStages("fw11");
  const std::vector<VppRun> runs = RunsOf(fw.boat, fw.lpp, "lpp.pb");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].name, "fresh water on centreline");
  EXPECT_EQ(runs[1].name, "fresh water to windward");
  const double dry = fw.lpp.sailing_trim_weights().displacement_kg();
  EXPECT_NEAR(fw.lpp.stability().water_ballast().water_kg(), 350, 1e-9);
  for (const VppRun& r : runs) {
    EXPECT_TRUE(r.hydro.water_ballast) << r.name;
    const hydro::HydroParameters p = hydro::HydroParametersFrom(fw.lpp, fw.boat, fw.rig, r.hydro);
    EXPECT_NEAR(p.displacement_kg, dry + 350, 1e-6 * dry) << r.name;
  }
  const RightingMoment centre(fw.lpp, runs[0].curve, "lpp.pb", true);
  const RightingMoment windward(fw.lpp, runs[1].curve, "lpp.pb", true);
  // Upright: nothing on the centreline, the water's moment (350 kg at
  // about 0.9 CARM, 1.5-2 m) to windward.
  EXPECT_NEAR(centre.Hull(0), 0, 1e-3 * windward.Hull(0));
  EXPECT_GT(windward.Hull(0), 350 * 9.81 * 1.2);
  for (double deg : {10.0, 20.0, 30.0}) {
    EXPECT_GT(windward.Hull(Radians(deg)), centre.Hull(Radians(deg))) << deg;
  }
}

// Which side the water goes is decided by speed: to windward upwind in a
// breeze; downwind in light air, where the boat sails nearly upright, the
// centreline is at least as fast (the weight is aboard either way).
TEST(FreshWaterBallast, ToWindwardUpwindOnTheCentrelineDownwind) {
  const auto& fw = SampleBoatStages("fw11");
  const VppModels m(SpecialInputs(fw), SpecialRules(), {});
  const size_t c = UpwindOf(fw);
  EXPECT_GT(RunSpeed(m, c, 1, 16, 45), 1.005 * RunSpeed(m, c, 0, 16, 45));
  size_t spinnaker = 0;
  for (int k = 0; k < fw.rig.configurations_size(); ++k) {
    if (fw.rig.configurations(k).kind() == orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE)
      spinnaker = size_t(k);
  }
  ASSERT_NE(spinnaker, c);
  // 1e-5: the optimiser's relative tolerance on the speed.
  EXPECT_GE(RunSpeed(m, spinnaker, 0, 6, 150), (1 - 1e-5) * RunSpeed(m, spinnaker, 1, 6, 150));
}

}  // namespace
}  // namespace orc::vpp
