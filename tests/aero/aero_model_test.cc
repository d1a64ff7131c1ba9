// The aerodynamic force model of one configuration: hand-worked
// evaluations, the resolution into thrust and heeling force (eqs
// 5.49-5.56), the apparent wind at the centre of effort (7.1), limits and
// bad input.
#include "lib/aero/aero_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/aero/sail_set.h"
#include "lib/core/error.h"
#include "lib/core/units.h"
#include "tests/aero/test_configurations.h"

namespace orc::aero {
namespace {

using testing::Rules;
using testing::SingleSail;
using units::kPi;
using units::Radians;

AeroState State(double tws, double twa_deg, double vs, double heel_deg, double flat, double reef) {
  return {tws, Radians(twa_deg), vs, Radians(heel_deg), flat, reef};
}

// Beam reach, V_T 8 m/s, no speed, upright, full sail. By hand: the CE is
// 6 m up, where the wind is 8 log(1200)/log(2000) = 7.46235 m/s from 90
// degrees; eff_span_corr = 1.1 + 0.5 (0.68 + 0.31 x 0.9 - 1.1) = 1.0295,
// kheff(90) = 0.8, b + HBI = 11 + 1: heff = 9.8832 m; CE = 0.01 + 20 /
// (pi heff^2) = 0.0751756; CD = 0.05 + CE 1.2^2 x 1.06 (f_cdmult at flat 1)
// = 0.164748; thrust = CL q A, heeling force = CD q A (at 90 degrees),
// moment arm 6 m. Tolerance 1e-9 relative: the CE height converges to 1e-9 m.
TEST(AeroModel, HandWorkedBeamReach) {
  const AeroModel model(SingleSail(), Rules());
  const AeroForces f = model.Evaluate(State(8, 90, 0, 0, 1, 2));
  const SailForces& s = f.sails;
  EXPECT_NEAR(s.wind_height_m, 6, 1e-9);
  EXPECT_NEAR(s.zce_m, 5, 1e-12);
  EXPECT_NEAR(s.awa_rad, kPi / 2, 1e-12);
  const double aws = 8 * std::log(1200.0) / std::log(2000.0);
  const double efficiency = 0.01 + 20 / (kPi * 9.8832 * 9.8832);
  const double cd = 0.05 + efficiency * 1.2 * 1.2 * 1.06;
  const double q_a = 0.5 * 1.225 * aws * aws * 20;  // rho: the aero.air_density_kgm3 stand-in
  EXPECT_NEAR(s.aws_ms, aws, 1e-9);
  EXPECT_NEAR(s.heff_m, 9.8832, 1e-12);
  EXPECT_NEAR(s.efficiency, efficiency, 1e-12);
  EXPECT_DOUBLE_EQ(s.fcdmult, 1.06);
  EXPECT_NEAR(s.cl, 1.2, 1e-15);
  EXPECT_NEAR(s.cd, cd, 1e-12);
  EXPECT_NEAR(f.thrust_n, 1.2 * q_a, 818.6 * 1e-9);
  EXPECT_NEAR(f.heeling_force_n, cd * q_a, 112.4 * 1e-9);
  EXPECT_NEAR(f.heeling_moment_nm, 6 * cd * q_a, 674.3 * 1e-9);
}

// Close reach, V_T 8 at 60 degrees, V_s 3, heeled 20: the CE (still 6 m
// along the mast, one sail) is 6 cos 20 = 5.63816 m above the water, where
// V_T = 7.28851 (eq 7.1); the triangle with the cross component x cos 20
// (eqs 7.2-7.3) gives AWA 41.9445 degrees and AWS 9.00579; kheff there
// 0.993541 (the monotone cubic between the stand-in's 1.028 at 40 and 0.948
// at 45 degrees, each point's slope the harmonic mean of its chords, to 1.133
// at 35 and 0.899 at 50), heff 12.2742 (eqs 5.42-5.45), then eqs 5.46-5.52
// and 5.56 as in the beam reach. Tolerance 1e-9 relative: the CE height
// converges to 1e-9 m.
TEST(AeroModel, HandWorkedHeeledCloseReach) {
  const AeroModel model(SingleSail(), Rules());
  const AeroForces f = model.Evaluate(State(8, 60, 3, 20, 1, 2));
  const double height = 6 * std::cos(Radians(20));
  const double factor = std::log(height / 0.005) / std::log(10 / 0.005);
  const double along = factor * 8 * std::cos(Radians(60)) + 3;
  const double across = factor * 8 * std::sin(Radians(60)) * std::cos(Radians(20));
  const double awa = std::atan2(across, along), aws = std::hypot(across, along);
  const double awa_deg = awa * 180 / kPi;
  const double c35 = (1.028 - 1.133) / 5, c40 = (0.948 - 1.028) / 5, c45 = (0.899 - 0.948) / 5;
  const double m40 = 2 / (1 / c35 + 1 / c40), m45 = 2 / (1 / c40 + 1 / c45);
  const double t = (awa_deg - 40) / 5;
  const double kheff = ((2 * t - 3) * t * t + 1) * 1.028 + ((t - 2) * t + 1) * t * 5 * m40 +
                       (3 - 2 * t) * t * t * 0.948 + (t - 1) * t * t * 5 * m45;
  const double heff = (1.1 + 0.5 * (0.68 + 0.31 * 0.9 - 1.1)) * kheff * 12;
  const double efficiency = 0.01 + 20 / (kPi * heff * heff);
  const double cl = 1.2, cd = 0.05 + efficiency * cl * cl * 1.06;
  const double q_a = 0.5 * 1.225 * aws * aws * 20;
  const double heeling = (cl * std::cos(awa) + cd * std::sin(awa)) * q_a;
  EXPECT_NEAR(f.sails.wind_height_m, height, 1e-9);
  EXPECT_NEAR(f.sails.awa_rad, awa, 1e-9);
  EXPECT_NEAR(f.sails.aws_ms, aws, 9.0 * 1e-9);
  EXPECT_NEAR(f.sails.heff_m, heff, 12.3 * 1e-9);
  EXPECT_NEAR(f.thrust_n, (cl * std::sin(awa) - cd * std::cos(awa)) * q_a, 701.3 * 1e-9);
  EXPECT_NEAR(f.heeling_force_n, heeling, 972.7 * 1e-9);
  EXPECT_NEAR(f.heeling_moment_nm, 6 * heeling, 5836.0 * 1e-9);
  // The comment's rounded figures, to catch a hand computation gone wrong.
  EXPECT_NEAR(awa_deg, 41.9445, 1e-4);
  EXPECT_NEAR(heff, 12.2742, 1e-4);
}

// A main and genoa with the real tables of Tables 5.2 and 5.5 (low sets).
AeroConfiguration MainAndGenoa() {
  const auto& rig = Rules().rig();
  auto curve = [](const orc::v1::CoefficientTable& t) {
    SailCurve c;
    for (double a : t.awa_deg()) c.awa_rad.push_back(Radians(a));
    c.cl.assign(t.cl().begin(), t.cl().end());
    c.cd.assign(t.cd().begin(), t.cd().end());
    c.kp = t.kp();
    return c;
  };
  AeroConfiguration c;
  c.name = "main + genoa";
  Sail main;
  main.role = SailRole::kMainsail;
  main.area_m2 = 29.5;
  main.datum_m = 1.45;
  main.ce_height_m = 4.74;
  main.coefficients = curve(rig.mainsail().low());
  main.blanketing = Blanketing::kMainsail;
  Sail jib;
  jib.role = SailRole::kJib;
  jib.area_m2 = 36.2;
  jib.ce_height_m = 4.15;
  jib.coefficients = curve(rig.jib().low());
  jib.blanketing = Blanketing::kJib;
  jib.blanketing_factor = 0.3;
  c.sails = {main, jib};
  c.reference_area_m2 = 65.7;
  c.depowering = Depowering::kJibRed;
  c.flat_min = 0.53;
  c.rig = {12, 1.45, 13, 0.885};
  c.effective_height = {0, 0.17, 1.4, 14.3};
  return c;
}

// Eqs 5.49-5.52 rotate (lift, drag) into (thrust, heeling force): the force
// keeps its magnitude q A_ref |(CL, CD)| and its angle; upright and without
// speed the AWA is the TWA. Every degree, both schemes' full and reduced
// sails; tolerance 1e-12 relative (a rotation in double precision).
TEST(AeroModel, ResolutionKeepsTheForceAtEveryAngle) {
  const AeroModel model(MainAndGenoa(), Rules());
  const double rho = model.constants().air_density_kgm3;
  for (double red : {2.0, 1.3, 0.7}) {
    for (double flat : {1.0, 0.7}) {
      for (int deg = 0; deg <= 180; ++deg) {
        const AeroForces f = model.Evaluate(State(6, deg, 0, 0, flat, red));
        const SailForces& s = f.sails;
        EXPECT_NEAR(s.awa_rad, Radians(deg), 1e-12);
        const double q_area = 0.5 * rho * s.aws_ms * s.aws_ms * 65.7;
        const double force = std::hypot(s.thrust_n, s.heeling_force_n);
        EXPECT_NEAR(force, q_area * std::hypot(s.cl, s.cd), 1e-12 * force + 1e-12) << deg;
        // Lift across the apparent wind, drag along it.
        const double lift =
            s.thrust_n * std::sin(s.awa_rad) + s.heeling_force_n * std::cos(s.awa_rad);
        const double drag =
            -s.thrust_n * std::cos(s.awa_rad) + s.heeling_force_n * std::sin(s.awa_rad);
        EXPECT_NEAR(lift, q_area * s.cl, 1e-12 * force + 1e-12) << deg;
        EXPECT_NEAR(drag, q_area * s.cd, 1e-12 * force + 1e-12) << deg;
        EXPECT_NEAR(s.heeling_moment_nm, s.heeling_force_n * (0.885 + s.zce_m), 1e-9 * force);
      }
    }
  }
}

TEST(AeroModel, ApparentWindIsTakenAtTheCentreOfEffort) {
  const AeroModel model(MainAndGenoa(), Rules());
  for (double heel : {0.0, 12.0, 28.0}) {
    for (double twa : {35.0, 50.0, 90.0, 140.0}) {
      const AeroForces f = model.Evaluate(State(7, twa, 3, heel, 0.8, 1.6));
      // The consistent height (7.1 at eq 5.39): to the iteration's 1e-9 m.
      EXPECT_NEAR(f.sails.wind_height_m, (0.885 + f.sails.zce_m) * std::cos(Radians(heel)), 2e-9);
      // And the wind there is the triangle of eqs 7.1-7.3.
      const ApparentWind w = WindTriangle(7, Radians(twa), 3, Radians(heel),
                                          model.constants().wind.Factor(f.sails.wind_height_m));
      EXPECT_NEAR(f.sails.awa_rad, w.awa_rad, 1e-12);
      EXPECT_NEAR(f.sails.aws_ms, w.aws_ms, 1e-12);
    }
  }
}

TEST(AeroModel, TwistLowersTheCentreOfEffortByEq540) {
  const AeroModel model(MainAndGenoa(), Rules());
  // Without wind the AWA (0) and so the weights of eq 5.39 do not move with
  // the height: only the twist changes Z_CE.
  const AeroForces full = model.Evaluate(State(0, 40, 4, 0, 1, 2));
  const AeroForces flat = model.Evaluate(State(0, 40, 4, 0, 0.6, 2));
  const double expected = TwistFactor(0.6, 13.0 / 13.45, 1.4, model.constants().twist);
  EXPECT_NEAR(flat.sails.zce_m / full.sails.zce_m, expected, 1e-12);
}

// Flattening and reducing the sails (5.1.3) never raise the sails' heeling
// moment: a close-hauled state, every 0.05 of RED and flat.
TEST(AeroModel, DepoweringLowersTheHeelingMoment) {
  const AeroModel model(MainAndGenoa(), Rules());
  double last_red = 1e12;
  for (int k = 40; k >= 1; --k) {
    const AeroForces f = model.Evaluate(State(8, 42, 3, 18, 1, k * 0.05));
    EXPECT_LT(f.sails.heeling_moment_nm, last_red) << "RED " << k * 0.05;
    last_red = f.sails.heeling_moment_nm;
  }
  double last_flat = 1e12;
  for (int k = 20; k >= 2; --k) {
    const AeroForces f = model.Evaluate(State(8, 42, 3, 18, k * 0.05, 2));
    EXPECT_LT(f.sails.heeling_moment_nm, last_flat) << "flat " << k * 0.05;
    last_flat = f.sails.heeling_moment_nm;
  }
}

// Eq 5.10 on the reduced overlap: a roller-furling jib with constant
// coefficients (CL 1.4, CD0 0.03, dcd0_max 0.006), full LPG/J 1.5, beside
// the single mainsail; A_ref 50.
TEST(AeroModel, RollerFurlingDragGrowsAsTheJibIsReduced) {
  AeroConfiguration c = SingleSail();
  Sail jib = c.sails[0];
  jib.role = SailRole::kJib;
  jib.area_m2 = 30;
  jib.datum_m = 0;
  jib.coefficients = {{0.0}, {1.4}, {0.03}, 0.016};
  jib.blanketing = Blanketing::kNone;
  jib.roller_furling = RollerFurlingDrag{{0.0}, {0.006}, 1.5, 0.6};
  c.sails.push_back(jib);
  c.reference_area_m2 = 50;
  c.effective_height.overlap = 1.5;
  const AeroModel model(c, Rules());
  // RED 2: full overlap, no change: (0.05 x 20 + 0.03 x 30) / 50.
  EXPECT_NEAR(model.Evaluate(State(6, 60, 2, 0, 1, 2)).sails.cd0_max, 1.9 / 50, 1e-15);
  // RED 1.5: LPG/J 1.2, jib area 24, Delta Cd0 = 0.006 x 0.3 / 0.6 = 0.003.
  EXPECT_NEAR(model.Evaluate(State(6, 60, 2, 0, 1, 1.5)).sails.cd0_max,
              (0.05 * 20 + 0.033 * 24) / 50, 1e-15);
  // RED 0.5: rfm 0.5 on the minimum jib, LPG/J 0.45: Delta 0.006 x 1.05 / 0.6.
  EXPECT_NEAR(model.Evaluate(State(6, 60, 2, 0, 1, 0.5)).sails.cd0_max,
              (0.05 * 5 + (0.03 + 0.0105) * 18 * 0.25) / 50, 1e-15);
}

// The mast beside the sail (Table 5.12: HBI + EHM rfm / 2, area x rfm, Cd
// 0.4 head-on and 0.6 abeam) of SingleSail's rig.
WindageElement MastBesideSingleSail() {
  WindageElement mast;
  mast.kind = WindageKind::kMastSail;
  mast.cd_front = 0.4;
  mast.area_front_m2 = 1.2;
  mast.cd_side = 0.6;
  mast.area_side_m2 = 1.8;
  mast.reef_share = ReefShare::kRfm;
  mast.zce_m = 1;
  mast.zce_rfm_m = 6;
  return mast;
}

// MastBesideSingleSail heeled 25 degrees at rfm 0.8: 5.8 m along the mast,
// the wind taken 5.8 cos 25 above the water, abeam.
TEST(AeroModel, MastWindageHandWorked) {
  AeroConfiguration c = SingleSail();
  c.windage = {MastBesideSingleSail()};
  const AeroModel model(c, Rules());
  const AeroForces f = model.Evaluate(State(8, 90, 0, 25, 1, 0.8));
  const WindageForces& w = f.windage[size_t(WindageKind::kMastSail)];
  const double v =
      8 * model.constants().wind.Factor(5.8 * std::cos(Radians(25))) * std::cos(Radians(25));
  const double drag = 0.5 * 1.225 * v * v * 0.8 * 0.6 * 1.8;
  EXPECT_NEAR(w.drag_n, drag, 1e-12 * drag);
  EXPECT_NEAR(w.heeling_force_n, drag, 1e-12 * drag);
  EXPECT_NEAR(w.thrust_n, 0, 1e-12 * drag);
  EXPECT_NEAR(w.heeling_moment_nm, drag * 5.8, 1e-12 * drag);
  EXPECT_NEAR(f.heeling_moment_nm, f.sails.heeling_moment_nm + drag * 5.8, 1e-9);
}

// The bare mast above the mainsail (Table 5.12: its areas x (1 - rfm)) is
// hidden at full mainsail (RED 2, rfm 1): the forces are those of the rig
// without it, to the bit, its own are zero, and the mast beside the sail
// (x rfm) still has its drag. With the mainsail reduced (RED 0.8, rfm 0.8)
// the bare mast adds drag: thrust down, heeling moment up (AWA about 40
// degrees).
TEST(AeroModel, HiddenWindageAddsNothing) {
  AeroConfiguration without = SingleSail();
  without.windage = {MastBesideSingleSail()};
  AeroConfiguration with = without;
  WindageElement bare = MastBesideSingleSail();
  bare.kind = WindageKind::kMastBare;
  bare.reef_share = ReefShare::kOneMinusRfm;
  bare.zce_m = 7;
  bare.zce_rfm_m = 3;
  with.windage.push_back(bare);
  const AeroModel a(with, Rules()), b(without, Rules());

  const AeroForces full = a.Evaluate(State(8, 60, 3, 20, 1, 2));
  const AeroForces full_without = b.Evaluate(State(8, 60, 3, 20, 1, 2));
  EXPECT_EQ(full.thrust_n, full_without.thrust_n);
  EXPECT_EQ(full.heeling_force_n, full_without.heeling_force_n);
  EXPECT_EQ(full.heeling_moment_nm, full_without.heeling_moment_nm);
  const WindageForces& hidden = full.windage[size_t(WindageKind::kMastBare)];
  EXPECT_EQ(hidden.drag_n, 0);
  EXPECT_EQ(hidden.thrust_n, 0);
  EXPECT_EQ(hidden.heeling_force_n, 0);
  EXPECT_EQ(hidden.heeling_moment_nm, 0);
  EXPECT_GT(full.windage[size_t(WindageKind::kMastSail)].drag_n, 0);

  const AeroForces reduced = a.Evaluate(State(8, 60, 3, 20, 1, 0.8));
  const AeroForces reduced_without = b.Evaluate(State(8, 60, 3, 20, 1, 0.8));
  EXPECT_GT(reduced.windage[size_t(WindageKind::kMastBare)].drag_n, 0);
  EXPECT_LT(reduced.thrust_n, reduced_without.thrust_n);
  EXPECT_GT(reduced.heeling_moment_nm, reduced_without.heeling_moment_nm);
}

// A jib whose lift jumps where the apparent wind crosses an angle that the
// heights of the sail plan straddle: the centre of effort's height then has
// no consistent value, the secant stalls, and Brent's method brackets the
// jump. The result stays finite and within the sails' heights.
TEST(AeroModel, InconsistentCentreOfEffortIsBracketed) {
  AeroConfiguration c = SingleSail();  // mainsail 6 m above the water
  Sail jib = c.sails[0];
  jib.role = SailRole::kJib;
  jib.datum_m = 0;
  jib.ce_height_m = 1.5;  // 2.5 m above the water
  jib.blanketing = Blanketing::kNone;
  const double low = WindTriangle(8, Radians(60), 4, 0, WindProfile().Factor(2.5)).awa_rad;
  const double high = WindTriangle(8, Radians(60), 4, 0, WindProfile().Factor(6)).awa_rad;
  const double jump = 0.5 * (low + high);
  jib.coefficients = {
      {0.0, jump, jump + 1e-9, 3.0}, {0.01, 0.01, 3, 3}, {0.05, 0.05, 0.05, 0.05}, 0.01};
  c.sails.push_back(jib);
  c.reference_area_m2 = 40;
  const AeroModel model(c, Rules());
  const AeroForces f = model.Evaluate(State(8, 60, 4, 0, 1, 2));
  EXPECT_GT(f.wind_evaluations, 13);  // the secant's steps spent
  EXPECT_GE(f.sails.wind_height_m, 2.5 - 1e-12);
  EXPECT_LE(f.sails.wind_height_m, 6 + 1e-12);
  EXPECT_NEAR(f.sails.awa_rad, jump, 1e-6);
  EXPECT_TRUE(std::isfinite(f.thrust_n) && std::isfinite(f.heeling_moment_nm));
}

TEST(AeroModel, NoWindNoSpeedNoForce) {
  const AeroModel model(MainAndGenoa(), Rules());
  const AeroForces f = model.Evaluate(State(0, 90, 0, 10, 1, 2));
  EXPECT_EQ(f.thrust_n, 0);
  EXPECT_EQ(f.heeling_force_n, 0);
  EXPECT_EQ(f.heeling_moment_nm, 0);
}

TEST(AeroModel, LimitsOfTheTwoSchemes) {
  const AeroModel jib(MainAndGenoa(), Rules());
  const TrimLimits l = jib.Limits(0.9);
  EXPECT_NEAR(l.flat_min, 0.53 * 0.9, 1e-15);  // Flat_MIN = 0.53 Flat_8
  EXPECT_EQ(l.flat_max, 1);
  EXPECT_EQ(l.reef_min, 0);
  EXPECT_EQ(l.reef_max, 2);
  AeroConfiguration c = MainAndGenoa();
  c.depowering = Depowering::kReef;
  c.min_reef = 0.85;
  const TrimLimits r = AeroModel(c, Rules()).Limits(0.9);
  EXPECT_EQ(r.flat_min, 0.53);  // flatmin = 0.53, not scaled
  EXPECT_EQ(r.reef_min, 0.85);
  EXPECT_EQ(r.reef_max, 1);
}

TEST(AeroModel, StateOutsideItsRangeIsAnInternalError) {
  const AeroModel model(SingleSail(), Rules());
  EXPECT_THROW(model.Evaluate(State(8, 190, 0, 0, 1, 2)), InternalError);
  EXPECT_THROW(model.Evaluate(State(8, 90, -1, 0, 1, 2)), InternalError);
  EXPECT_THROW(model.Evaluate(State(8, 90, 0, 95, 1, 2)), InternalError);
  EXPECT_THROW(model.Evaluate(State(8, 90, 0, 0, 1.2, 2)), InternalError);
  EXPECT_THROW(model.Evaluate(State(8, 90, 0, 0, 1, 2.5)), InternalError);
  EXPECT_THROW(model.Evaluate(State(std::nan(""), 90, 0, 0, 1, 2)), InternalError);
  EXPECT_NO_THROW(model.Evaluate(State(8, 90, 0, 0, 1, 0)));
}

TEST(AeroModel, BadConfigurationIsAnInputErrorNamingTheField) {
  AeroConfiguration c = SingleSail();
  c.sails[0].coefficients.awa_rad = {0.5, 0.2};
  c.sails[0].coefficients.cl = {1, 1};
  c.sails[0].coefficients.cd = {0.1, 0.1};
  try {
    AeroModel model(c, Rules(), "rig.pb: configurations[0]");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("rig.pb: configurations[0].sails[0].coefficients.awa_rad[1]"),
        std::string::npos)
        << e.what();
  }
  c = SingleSail();
  c.reference_area_m2 = 0;
  EXPECT_THROW(AeroModel(c, Rules()), InputError);
  c = SingleSail();
  c.sails.clear();
  EXPECT_THROW(AeroModel(c, Rules()), InputError);
  c = SingleSail();
  c.depowering = Depowering::kReef;  // a reef scheme needs its minimum reef
  EXPECT_THROW(AeroModel(c, Rules()), InputError);
}

}  // namespace
}  // namespace orc::aero
