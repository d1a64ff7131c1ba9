// The special runs of 3.4.4 and 3.5 on the sample boats made for them:
// water ballast (wb12), fresh water ballast, DSS and foils.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/hydro/adapter.h"
#include "lib/hydro/foils.h"
#include "lib/hydro/hydro_model.h"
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

// foil9's runs (3.5): semi-foiling with the foil's CL a control, and full
// foiling with none (eq 3.19 fixes it); a DSS boat (dss10) has the
// semi-foiling model only, in its one run.
TEST(Foils, SemiAndFullFoilingRuns) {
  const auto& f9 = SampleBoatStages("foil9");
  const std::vector<VppRun> runs = RunsOf(f9.boat, f9.lpp, "lpp.pb");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].name, "semi-foiling");
  EXPECT_EQ(runs[1].name, "full foiling");
  EXPECT_FALSE(runs[0].hydro.full_foiling);
  EXPECT_TRUE(runs[1].hydro.full_foiling);
  const VppModels m(SpecialInputs(f9), SpecialRules(), {});
  const size_t c = UpwindOf(f9);
  EXPECT_EQ(m.model(c, 0).Controls().size(), 4u);
  EXPECT_EQ(m.model(c, 0).Controls()[YachtModel::kFoilCl].upper, 0.9);
  EXPECT_EQ(m.model(c, 1).Controls().size(), 3u);
  const auto configs = m.SolverConfigurations();
  EXPECT_EQ(configs[c].runs[0].takeoff_speed_ms, 0);
  EXPECT_GT(configs[c].runs[1].takeoff_speed_ms, KnotsToMs(8));
  EXPECT_LT(configs[c].runs[1].takeoff_speed_ms, KnotsToMs(14));

  const auto& d = SampleBoatStages("dss10");
  const std::vector<VppRun> dss = RunsOf(d.boat, d.lpp, "lpp.pb");
  ASSERT_EQ(dss.size(), 1u);
  const VppModels dm(SpecialInputs(d), SpecialRules(), {});
  EXPECT_EQ(dm.model(UpwindOf(d), 0).Controls().size(), 4u);
}

// The DSS (eqs 3.9-3.15): a horizontal board to leeward lifts straight up
// (normal_z 1 upright), its centre half way out along it; its lift rights
// the boat (its roll moment enters RM_total, eq 3.8 with 3.5, while the
// hull it lifts floats at a smaller volume and rights less, 3.5.2) and the
// optimiser uses it more in a breeze than in light air, where its drag
// costs more than its righting gains.
TEST(Dss, ItsLiftRightsTheBoatAndIsUsedInABreeze) {
  const auto& d = SampleBoatStages("dss10");
  const hydro::HydroParameters p = hydro::HydroParametersFrom(d.lpp, d.boat, d.rig, {});
  ASSERT_EQ(p.foils.size(), 1u);
  EXPECT_NEAR(p.foils[0].normal_z, 1, 1e-3);
  EXPECT_NEAR(p.foils[0].centre_y_m, 2.5, 0.05);
  const VppModels m(SpecialInputs(d), SpecialRules(), {});
  const size_t c = UpwindOf(d);
  const YachtModel& y = m.model(c, 0);
  const solver::Wind wind{KnotsToMs(16), Radians(45)};
  const solver::Motion motion{KnotsToMs(7), Radians(15)};
  const YachtModel::State off = y.Compute(wind, motion, std::vector<double>{1, 1, 1, 0});
  const YachtModel::State on = y.Compute(wind, motion, std::vector<double>{1, 1, 1, 0.5});
  EXPECT_GT(on.hydro.foil_roll_moment_nm, 0);
  EXPECT_EQ(off.hydro.buoyancy_fraction, 1);
  EXPECT_LT(on.hydro.buoyancy_fraction, 1);
  const RightingMoment hull(d.lpp, RightingMoment::Curve::kSailing, "lpp.pb", false, true,
                            &SpecialRules().lpp().stability());
  const double hull_loss = hull.Hull(motion.heel_rad) -
                           hull.Hull(motion.heel_rad, on.hydro.buoyancy_fraction) -
                           hull.Rmv(motion.speed_ms, motion.heel_rad) +
                           hull.Rmv(motion.speed_ms, motion.heel_rad, on.hydro.buoyancy_fraction);
  EXPECT_GT(hull_loss, 0);
  // 1e-9: the same sums.
  EXPECT_NEAR(on.righting_moment_nm - off.righting_moment_nm,
              on.hydro.foil_roll_moment_nm - off.hydro.foil_roll_moment_nm - hull_loss,
              1e-9 * on.righting_moment_nm);
  EXPECT_GT(on.hydro.induced_foils_n, 0);
  // Eq 3.15: the hull and keel carry the aero side force less the foil's;
  // heeled 15 deg the board's lift tilts to leeward with the boat, which
  // the keel must then carry too (eqs 3.10-3.11 with the normal rotated by
  // the heel; 1e-9: the same arithmetic).
  const double h = Radians(15), ny = p.foils[0].normal_y, nz = p.foils[0].normal_z;
  EXPECT_LT(on.hydro.foil_side_force_n, 0);
  EXPECT_NEAR(on.hydro.foil_side_force_n / on.hydro.foil_vertical_force_n,
              -(ny * std::cos(h) + nz * std::sin(h)) / (-ny * std::sin(h) + nz * std::cos(h)),
              1e-9);
  auto best_cl = [&](double tws_kt) {
    solver::Optimum o;
    for (double tws = 4; tws <= tws_kt + 1e-9; tws += 2) {
      const solver::Optimum start = o;
      o = solver::MaximizeSpeed(y, {KnotsToMs(tws), Radians(45)}, start.ok() ? &start : nullptr);
    }
    EXPECT_TRUE(o.ok()) << tws_kt;
    return o.controls[YachtModel::kFoilCl];
  };
  EXPECT_GT(best_cl(16), best_cl(4) + 0.3);
}

// foil9's polar: every full-foiling point flies (CL of eq 3.19, at least
// the take-off speed, no canoe-body drag, the foils' roll moment alone
// righting the boat); the boat flies at a wind speed only where a
// semi-foiling point reaches the take-off speed (3.5.3), and it does fly
// in a breeze; eq 3.17 holds at every semi-foiling point re-evaluated.
TEST(Foils, FlyingOnlyAboveTheTakeoffSpeedWithTheVerticalEquilibrium) {
  const auto& f9 = SampleBoatStages("foil9");
  const VppModels m(SpecialInputs(f9), SpecialRules(), {});
  const VppSolveResult r = RunVppSolve({}, SpecialInputs(f9), SpecialRules());
  const double takeoff = m.SolverConfigurations()[0].runs[1].takeoff_speed_ms;
  const double weight = f9.lpp.sailing_trim().displacement_kg() * units::kGravity;
  const double rho = SpecialRules().hydro().viscous().water_density_kgm3();
  const std::vector<hydro::FoilGeometry> foils =
      hydro::HydroParametersFrom(f9.lpp, f9.boat, f9.rig, {}).foils;
  int flying_winds = 0, semi_points = 0;
  for (const auto& w : r.polar.winds()) {
    bool flies = false, reaches = false;
    for (const auto& cp : w.configurations()) {
      const YachtModel& full = m.model(size_t(cp.configuration()), 1);
      const YachtModel& semi = m.model(size_t(cp.configuration()), 0);
      for (const auto& p : cp.points()) {
        if (!p.converged()) continue;
        const solver::Wind wind{w.tws_ms(), p.twa_rad()};
        const solver::Motion motion{p.speed_ms(), p.heel_rad()};
        const std::vector<double> u = m.ControlsOf(size_t(cp.configuration()), p);
        if (p.run() == 1) {
          flies = true;
          EXPECT_TRUE(p.flying());
          EXPECT_GE(p.speed_ms(), takeoff);
          EXPECT_EQ(p.drag().viscous_hull_n(), 0);
          EXPECT_EQ(p.drag().residuary_hull_n(), 0);
          EXPECT_EQ(p.drag().added_waves_n(), 0);
          const YachtModel::State s = full.Compute(wind, motion, u);
          // Eq 3.19 at the reported speed and heel.
          const double q = 0.5 * rho * p.speed_ms() * p.speed_ms();
          EXPECT_NEAR(p.foil_cl(), hydro::FlyingCl(foils, weight, q, p.heel_rad()), 1e-12);
          EXPECT_LE(p.foil_cl(), 0.9);
          EXPECT_EQ(s.hydro.foil_vertical_force_n, weight);
          EXPECT_NEAR(s.righting_moment_nm, s.hydro.foil_roll_moment_nm, 1e-9 * weight);
          // The emerged hull's windage (vpp.flying_hull_windage_factor 1):
          // once more the hull's own.
          const double hull = s.aero.windage[size_t(aero::WindageKind::kHull)].thrust_n;
          EXPECT_NE(s.flying_windage_n, 0);
          EXPECT_NEAR(s.flying_windage_n, hull, 1e-9 * std::fabs(hull));
        } else {
          EXPECT_FALSE(p.flying());
          reaches |= p.speed_ms() >= takeoff;
          const YachtModel::State s = semi.Compute(wind, motion, u);
          // Eq 3.17 re-evaluated: to the volume table's interpolation.
          EXPECT_NEAR(s.hydro.foil_vertical_force_n + s.hydro.hydrostatic_lift_n, weight,
                      1e-6 * weight)
              << units::MsToKnots(w.tws_ms()) << " TWA " << units::Degrees(p.twa_rad());
          ++semi_points;
        }
      }
    }
    if (flies) {
      ++flying_winds;
      EXPECT_TRUE(reaches) << "flies at " << units::MsToKnots(w.tws_ms())
                           << " without semi-foiling to the take-off speed";
    }
  }
  EXPECT_GT(semi_points, 100);
  EXPECT_GE(flying_winds, 3);
  // Light air: no flying.
  for (const auto& cp : r.polar.winds(2).configurations()) {
    for (const auto& p : cp.points()) EXPECT_EQ(p.run(), 0);
  }
}

// Semi-foiling (3.5.2) the foil carries part of the weight and the hull
// floats at the volume of eq 3.17: its RM_phi is the sailing curve moved by
// what lpp's heel table at that volume (heel_volume_table) loses against
// the sailing volume's, linear between the two volume rows around the
// buoyancy fraction; RMV (eq 4.32) has the DSPL, LSM1, B and AMS1 of the
// volume, the crew's moment (eq 4.30) is the crew's. Computed here from lpp.pb's
// rows at 20 degrees, a heel of both the curve (2 degree steps) and the
// heel table (5 degree steps).
TEST(Foils, SemiFoilingHullRightsAtTheVolumeItFloatsAt) {
  const auto& f9 = SampleBoatStages("foil9");
  const VppModels m(SpecialInputs(f9), SpecialRules(), {});
  const YachtModel& semi = m.model(UpwindOf(f9), 0);
  const double heel = Radians(20), speed = KnotsToMs(8);
  const YachtModel::State s =
      semi.Compute({KnotsToMs(14), Radians(60)}, {speed, heel}, std::vector<double>{1, 1, 1, 0.6});
  const double f = s.hydro.buoyancy_fraction;
  ASSERT_GT(f, 0.5);
  ASSERT_LT(f, 0.8);

  const orc::v1::Lpp& lpp = f9.lpp;
  const int nh = lpp.heel_table_size(), h = 4;
  ASSERT_NEAR(lpp.heel_table(h).plane().heel_rad(), heel, 1e-12);
  const double v0 = lpp.volume_table(0).volume_m3();
  int k = 1;
  while (lpp.volume_table(k + 1).volume_m3() / v0 > f) ++k;
  const double fk = lpp.volume_table(k).volume_m3() / v0;
  const double fk1 = lpp.volume_table(k + 1).volume_m3() / v0;
  ASSERT_GE(fk, f);
  const double t = (fk - f) / (fk - fk1);
  auto delta = [&](int row) {
    return lpp.heel_volume_table(row * nh + h).righting_moment_nm() -
           lpp.heel_volume_table(h).righting_moment_nm();
  };
  double curve = 0;
  for (const auto& r : lpp.stability().curve()) {
    if (std::fabs(r.heel_rad() - heel) < 1e-12) curve = r.righting_moment_nm();
  }
  ASSERT_GT(curve, 0);
  const double hull = curve + (1 - t) * delta(k) + t * delta(k + 1);
  // Eq 4.32 at a row, read as stability.h says: coefficient / divisor
  // DSPL LSM1 (1 - beam (B / sqrt(AMS1) - offset)) g, in N m per SLR and
  // degree, SLR on the row's own LSM1.
  const orc::v1::StabilityRules& sr = SpecialRules().lpp().stability();
  auto rmv_at = [&](int row) {
    const auto& a = lpp.volume_table(row);
    const double bracket = 1 - sr.rmv_beam() * (a.b_m() / std::sqrt(a.ams1_m2()) - sr.rmv_offset());
    const double slr =
        units::MsToKnots(speed) / std::sqrt(units::MetresToFeet(a.lengths().lsm1_m()));
    return sr.rmv_coefficient() / sr.rmv_divisor() * a.displacement_kg() * a.lengths().lsm1_m() *
           bracket * units::kGravity * slr * 20;
  };
  const double rmv = (1 - t) * rmv_at(k) + t * rmv_at(k + 1);
  const double crew = lpp.stability().crew().crew_rm_upright_nm() * std::cos(heel);
  // 1e-9: the same sums (the splines pass through their rows).
  EXPECT_NEAR(s.righting_moment_nm - s.hydro.foil_roll_moment_nm, hull - rmv + crew, 1e-9 * curve);
  // The lighter hull rights far less than the full displacement's curve.
  EXPECT_LT(hull, 0.8 * curve);
}

// Flying (3.5.3) the hull is out of the water, lifted (at the least) until
// its canoe body clears it: the appendages' friction is over their wetted
// portion there (3.5.1), and the induced drag's Tmax (eq 3.14) loses the
// canoe draft. foil9's bulb keel stays wet to its root, its foil (root at
// the hull side, 0.35 m above its tip) comes half out; semi-foiling runs
// have no flying conditions.
TEST(Foils, FlyingTheAppendagesWetOnlyBelowTheRaisedWaterplane) {
  const auto& f9 = SampleBoatStages("foil9");
  const hydro::HydroParameters semi = hydro::HydroParametersFrom(f9.lpp, f9.boat, f9.rig, {});
  hydro::HydroRun run;
  run.full_foiling = true;
  const hydro::HydroParameters full = hydro::HydroParametersFrom(f9.lpp, f9.boat, f9.rig, run);
  EXPECT_TRUE(semi.flying.empty());
  ASSERT_EQ(full.flying.size(), full.heel_rad.size());
  size_t keel = 99, foil = 99;
  for (size_t a = 0; a < full.appendages.size(); ++a) {
    if (full.appendages[a].kind == hydro::AppendageKind::kKeel) keel = a;
    if (full.appendages[a].kind == hydro::AppendageKind::kFoil) foil = a;
  }
  ASSERT_LT(keel, full.appendages.size());
  ASSERT_LT(foil, full.appendages.size());
  const auto area = [](const hydro::AppendageCondition& a) {
    double sum = 0;
    for (const hydro::AppendageStrip& s : a.strips) sum += s.area_m2;
    return sum;
  };
  const orc::v1::Appendage& lpp_keel = f9.lpp.appendages(0);
  ASSERT_EQ(lpp_keel.kind(), orc::v1::APPENDAGE_KIND_KEEL);
  ASSERT_EQ(lpp_keel.strips_size(), 5);
  for (size_t h = 0; h < full.heel_rad.size(); ++h) {
    const orc::v1::Hydrostatics& row = f9.lpp.heel_table(int(h));
    const hydro::HullCondition& flying = full.flying[h];
    // 1e-12: the same difference.
    EXPECT_NEAR(flying.max_draft_m, row.tmax_m() - row.tc_m(), 1e-12) << h;
    if (full.heel_rad[h] > Radians(30)) continue;
    // The keel's four lower strips, below the canoe body's lowest point:
    // wet as sailing; the top one, whose root is above it, in part.
    for (int s = 0; s < 4; ++s) {
      EXPECT_EQ(flying.appendages[keel].strips[size_t(s)].area_m2,
                lpp_keel.strips(s).wetted_area_m2())
          << h << " " << s;
    }
    EXPECT_LT(flying.appendages[keel].strips[4].area_m2, lpp_keel.strips(4).wetted_area_m2());
    EXPECT_GT(flying.appendages[keel].strips[4].area_m2, 0.5 * lpp_keel.strips(4).wetted_area_m2());
    if (h == 0) {
      // Upright: the top strip's root and bottom below the sailing
      // waterplane at the keel's middle station, the water lifted by Tc,
      // the strip wet in the share of its height still below it.
      const orc::v1::Plane& plane = f9.lpp.sailing_trim().plane();
      const double x = 0.5 * (lpp_keel.x_forward_m() + lpp_keel.x_aft_m());
      const double water = plane.height_m() + plane.slope() * x - row.tc_m();
      const double top = water - lpp_keel.strips(4).z_top_m();
      const double bottom = water - lpp_keel.strips(4).z_bottom_m();
      ASSERT_LT(top, 0);
      // 1e-12: the same quotient.
      EXPECT_NEAR(flying.appendages[keel].strips[4].area_m2,
                  lpp_keel.strips(4).wetted_area_m2() * bottom / (bottom - top), 1e-12);
    }
    if (full.heel_rad[h] <= Radians(20)) {
      EXPECT_LT(area(flying.appendages[foil]), 0.8 * area(semi.conditions[h].appendages[foil]))
          << h;
    }
  }
  // A flying state's appendage friction against the same with the
  // semi-foiling hull's lowest volume (the model before flying conditions).
  hydro::HydroParameters old = full;
  old.flying.clear();
  const hydro::HydroModel now(full, SpecialRules()), before(old, SpecialRules());
  hydro::HydroState st;
  st.speed_ms = KnotsToMs(16);
  st.heel_rad = Radians(5);
  st.side_force_n = 2000;
  st.drive_force_n = 800;
  st.tws_ms = KnotsToMs(18);
  st.twa_rad = Radians(60);
  const hydro::HydroForces a = now.Evaluate(st), b = before.Evaluate(st);
  ASSERT_TRUE(a.flying);
  EXPECT_LT(a.viscous_appendages_n, b.viscous_appendages_n);
  EXPECT_EQ(a.viscous_canoe_n, 0);
}

// foil9's best polar: where it flies (3.5.3) at an angle up to the beam
// reach it flies there in every stronger wind too (more wind, more speed
// and lift; the polar solver's survey must find the flying run at every
// angle it flies, not stop at one whose neighbour's start lands out of its
// regime), and its beat VMG keeps rising with the wind.
TEST(Foils, OnceFlyingItFliesInStrongerWinds) {
  const auto& f9 = SampleBoatStages("foil9");
  const VppSolveResult r = RunVppSolve({}, SpecialInputs(f9), SpecialRules());
  auto flies = [](const orc::v1::WindPolar& w, int i) {
    for (const auto& p : w.configurations(w.configuration(i)).points()) {
      if (std::fabs(p.twa_rad() - w.twa_rad(i)) < 1e-9) return p.flying();
    }
    return false;
  };
  const auto& winds = r.polar.winds();
  int flown = 0;
  for (int k = 0; k + 1 < winds.size(); ++k) {
    const auto& w = winds[k];
    const auto& next = winds[k + 1];
    for (int i = 0; i < w.twa_rad_size(); ++i) {
      if (w.twa_rad(i) > Radians(90) + 1e-9 || !flies(w, i)) continue;
      ++flown;
      for (int j = 0; j < next.twa_rad_size(); ++j) {
        if (std::fabs(next.twa_rad(j) - w.twa_rad(i)) > 1e-9) continue;
        EXPECT_TRUE(flies(next, j)) << units::MsToKnots(next.tws_ms()) << " kt, "
                                    << units::Degrees(next.twa_rad(j)) << " deg";
      }
    }
    if (units::MsToKnots(w.tws_ms()) >= 15.9) {
      EXPECT_GT(next.beat().vmg_ms(), w.beat().vmg_ms()) << units::MsToKnots(next.tws_ms());
    }
  }
  EXPECT_GT(flown, 50);
}

}  // namespace
}  // namespace orc::vpp
