#include "lib/hydro/hydro_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/hydro/friction.h"
#include "lib/rules/rules.h"
#include "tests/hydro/sysser_boat.h"

namespace orc::hydro {
namespace {

const orc::v1::Rules& AllRules() { return rules::DefaultRules().rules; }

HydroState Upwind() {
  HydroState s;
  s.speed_ms = units::KnotsToMs(6.0);
  s.heel_rad = units::Radians(20);
  s.side_force_n = 3000;
  s.drive_force_n = 900;
  s.tws_ms = units::KnotsToMs(16);
  s.twa_rad = units::Radians(42);
  s.upwind = true;
  return s;
}

double Sum(const HydroForces& f) {
  return f.viscous_canoe_n + f.viscous_appendages_n + f.centreboard_n + f.propeller_n +
         f.transom_n + f.residuary_canoe_n + f.residuary_appendages_n + f.induced_n +
         f.induced_foils_n + f.rail_under_n + f.added_waves_n;
}

TEST(HydroModel, TotalIsTheSumOfItsComponents) {
  const HydroModel m(testing::SysserLike(), AllRules());
  const HydroForces f = m.Evaluate(Upwind());
  EXPECT_DOUBLE_EQ(f.total_n, Sum(f));
  for (double c : {f.viscous_canoe_n, f.viscous_appendages_n, f.propeller_n, f.transom_n,
                   f.residuary_canoe_n, f.residuary_appendages_n, f.induced_n, f.added_waves_n}) {
    EXPECT_GT(c, 0);
  }
  EXPECT_EQ(f.rail_under_n, 0);
  EXPECT_EQ(f.centreboard_n, 0);
  // A 9.8 t yacht beating at 6 kn (Fn 0.32) with 3 kN of side force:
  // between 1 and 3 kN of drag; the canoe body's Rr about 0.4 % of its
  // weight, as the Delft series parent gives at this Fn.
  EXPECT_GT(f.total_n, 1000);
  EXPECT_LT(f.total_n, 3000);
  const double rr_per_weight = f.residuary_canoe_n / (1025 * 9.81 * 9.183);
  EXPECT_GT(rr_per_weight, 0.002);
  EXPECT_LT(rr_per_weight, 0.008);
}

// At a tabulated heel the model uses that condition alone: eq 6.2 by hand at
// 20 deg (wetted area 25.5 m^2, LSM1 9.4875 m).
TEST(HydroModel, CanoeFrictionAtAConditionByHand) {
  const HydroModel m(testing::SysserLike(), AllRules());
  HydroState s = Upwind();
  s.speed_ms = 3.0;
  const auto& vr = AllRules().hydro().viscous();
  const double re = 0.85 * 3.0 * 9.4875 / vr.kinematic_viscosity_m2s();
  const double cf = 0.066 / std::pow(std::log10(re) - 2.03, 2);
  const double q = 0.5 * 1025 * 9.0;
  EXPECT_NEAR(m.Evaluate(s).viscous_canoe_n, q * 25.5 * cf * 1.05, 1e-9);
  // Between conditions the blend is the C1 cubic through them (chord slopes
  // on the 10-degree rows), which reproduces the test yacht's quadratics in
  // heel exactly: at 15 deg, 25.1 + 1.6 (15/40)^2 = 25.325 m^2 and 9.45 +
  // 0.15 (15/40)^2 = 9.47109375 m.
  s.heel_rad = units::Radians(15);
  const double re15 =
      0.85 * 3.0 * (9.45 + 0.15 * std::pow(15.0 / 40, 2)) / vr.kinematic_viscosity_m2s();
  const double cf15 = 0.066 / std::pow(std::log10(re15) - 2.03, 2);
  EXPECT_NEAR(m.Evaluate(s).viscous_canoe_n, q * 25.325 * cf15 * 1.05, 1e-9);
}

TEST(HydroModel, PropellerAndCentreboard) {
  HydroParameters p = testing::SysserLike();
  p.centreboard.ecm_m = 1.2;  // no chords: 2 x 0.6 x 1.2^2 = 1.728 m^2
  const HydroModel m(p, AllRules());
  const HydroForces f = m.Evaluate(Upwind());
  const double q = 0.5 * 1025 * std::pow(Upwind().speed_ms, 2);
  EXPECT_NEAR(f.propeller_n, q * 0.81 * m.pipa_m2(), 1e-9);
  EXPECT_NEAR(m.centreboard_area_m2(), 1.728, 1e-12);
  EXPECT_NEAR(f.centreboard_n, 0.006 * q * 1.728, 1e-9);
}

TEST(HydroModel, RailUnderAboveThirtyDegrees) {
  const HydroModel m(testing::SysserLike(), AllRules());
  HydroState s = Upwind();
  s.heel_rad = units::Radians(30);
  EXPECT_EQ(m.Evaluate(s).rail_under_n, 0);
  HydroState upright = s;
  upright.heel_rad = 0;
  const HydroForces up = m.Evaluate(upright);
  s.heel_rad = units::Radians(35);
  // 0.0004 x upright residuary x (35 - 30)^2.
  EXPECT_NEAR(m.Evaluate(s).rail_under_n,
              0.0004 * (up.residuary_canoe_n + up.residuary_appendages_n) * 25, 1e-9);
}

TEST(HydroModel, MaterialLengthFactorUpwindOnly) {
  HydroParameters p = testing::SysserLike();
  p.material = HullMaterial::kSolid;  // 0.985
  const HydroModel solid(p, AllRules());
  p.material = HullMaterial::kCarbon;
  const HydroModel carbon(p, AllRules());
  HydroState s = Upwind();
  EXPECT_GT(solid.Evaluate(s).residuary_canoe_n, carbon.Evaluate(s).residuary_canoe_n);
  s.upwind = false;
  EXPECT_DOUBLE_EQ(solid.Evaluate(s).residuary_canoe_n, carbon.Evaluate(s).residuary_canoe_n);
}

TEST(HydroModel, CanoeResiduaryBlendsSurfacesAndNetwork) {
  orc::v1::Rules rules = AllRules();
  rules.mutable_hydro()->mutable_rr_network()->set_network_share(0.5);  // the text's 50:50
  const HydroModel m(testing::SysserLike(), rules);
  HydroState s = Upwind();
  s.upwind = false;
  const HydroForces f = m.Evaluate(s);
  EXPECT_DOUBLE_EQ(f.network_share, 0.5);
  EXPECT_NEAR(f.residuary_canoe_n, 0.5 * (f.residuary_surfaces_n + f.residuary_network_n), 1e-9);
  s.speed_ms = 0.80 * std::sqrt(units::kGravity * 9.45);  // beyond the blue line at LVR 4.5
  const HydroForces fast = m.Evaluate(s);
  EXPECT_EQ(fast.network_share, 0.0);
  EXPECT_DOUBLE_EQ(fast.residuary_canoe_n, fast.residuary_surfaces_n);
  // The rules file's stand-in share 0: the surfaces alone at every speed.
  s = Upwind();
  s.upwind = false;
  const HydroForces standin = HydroModel(testing::SysserLike(), AllRules()).Evaluate(s);
  EXPECT_DOUBLE_EQ(standin.residuary_canoe_n, standin.residuary_surfaces_n);
}

// The drag curve rises with speed at every heel, so the solver's drive
// balance has one root.
TEST(HydroModel, DragRisesWithSpeed) {
  const HydroModel m(testing::SysserLike(), AllRules());
  for (double heel : {0.0, 10.0, 25.0}) {
    HydroState s = Upwind();
    s.heel_rad = units::Radians(heel);
    s.side_force_n = 0;
    s.upwind = false;
    double previous = 0;
    for (double v = 0.2; v < 8; v += 0.05) {
      s.speed_ms = v;
      const double d = m.Evaluate(s).total_n;
      EXPECT_GT(d, previous) << "heel " << heel << " V " << v;
      previous = d;
    }
  }
}

TEST(HydroModel, LongKeelRules) {
  HydroParameters p = testing::SysserLike();
  for (HullCondition& c : p.conditions) {
    for (AppendageStrip& s : c.appendages[0].strips) s.chord_m = 6.5;  // > 0.65 LSM1
  }
  const HydroModel m(p, AllRules());
  const HydroForces f = m.Evaluate(Upwind());
  EXPECT_EQ(f.residuary_appendages_n, 0);  // the keel's volume is in the canoe body's
  const HydroModel fin(testing::SysserLike(), AllRules());
  HydroState s = Upwind();
  s.upwind = false;
  EXPECT_GT(m.Evaluate(s).residuary_surfaces_n, fin.Evaluate(s).residuary_surfaces_n);
}

TEST(HydroModel, TrimTabLowersKeelFriction) {
  HydroParameters p = testing::SysserLike();
  p.keel_trim_tab = true;
  const HydroModel tab(p, AllRules());
  // No hull lift with a trim tab (6.5): the appendages carry it all.
  EXPECT_EQ(tab.Evaluate(Upwind()).induced.hull_force_n, 0);
  // Against the same load sharing without the tab, eq 6.15 lowers the keel
  // strips' drag coefficient.
  p.keel_trim_tab = false;
  for (HullCondition& c : p.conditions) c.canoe_lateral_area_m2 = 0;
  const HydroModel plain(p, AllRules());
  EXPECT_EQ(plain.Evaluate(Upwind()).induced.appendage_force_n,
            tab.Evaluate(Upwind()).induced.appendage_force_n);
  EXPECT_LT(tab.Evaluate(Upwind()).viscous_appendages_n,
            plain.Evaluate(Upwind()).viscous_appendages_n);
}

TEST(HydroModel, SideForceCostsAppendageFriction) {
  const HydroModel m(testing::SysserLike(), AllRules());
  HydroState s = Upwind();
  const double loaded = m.Evaluate(s).viscous_appendages_n;
  s.side_force_n = 0;
  EXPECT_LT(m.Evaluate(s).viscous_appendages_n, loaded);  // eq 6.7
  // Heeled, the asymmetric hull lifts at zero leeway and the appendages
  // balance it: induced drag without side force; upright, none.
  EXPECT_GT(m.Evaluate(s).induced_n, 0);
  s.heel_rad = 0;
  EXPECT_EQ(m.Evaluate(s).induced_n, 0);
}

TEST(HydroModel, FoilsLiftTheHull) {
  const HydroModel m(testing::SysserLikeWithFoil(), AllRules());
  HydroState s = Upwind();
  s.speed_ms = 9;
  s.foil_cl = 0;
  const HydroForces none = m.Evaluate(s);
  EXPECT_EQ(none.buoyancy_fraction, 1);
  EXPECT_FALSE(none.flying);
  s.foil_cl = 0.2;
  const HydroForces semi = m.Evaluate(s);
  EXPECT_LT(semi.buoyancy_fraction, 1);
  EXPECT_GT(semi.buoyancy_fraction, 0.5);
  EXPECT_GT(semi.foil_vertical_force_n, 0);
  EXPECT_GT(semi.induced_foils_n, 0);
  EXPECT_LT(semi.viscous_canoe_n, none.viscous_canoe_n);  // less wetted hull
  // Eq 3.17 at the reported state: foil lift plus the hull's buoyancy (rho
  // g times the volume of the condition used) is the weight, to the
  // volume table's interpolation (1e-9 of it: linear between rows).
  const double weight = 9840 * 9.81;
  EXPECT_NEAR(semi.foil_vertical_force_n + semi.hydrostatic_lift_n, weight, 1e-9 * weight);
  EXPECT_NEAR(semi.foil_cl, 0.2, 1e-15);
  // Semi-foiling the hull stays in the water: at CL 0.9 above the take-off
  // speed the lift is held to what leaves the table's smallest volume, and
  // eq 3.17 still holds.
  s.foil_cl = 0.9;
  s.speed_ms = 14.5;  // above the take-off speed
  const HydroForces held = m.Evaluate(s);
  EXPECT_FALSE(held.flying);
  EXPECT_NEAR(held.buoyancy_fraction, 0.5, 1e-12);
  EXPECT_LT(held.foil_cl, 0.9);
  EXPECT_NEAR(held.foil_vertical_force_n + held.hydrostatic_lift_n, weight, 1e-9 * weight);

  // Full foiling (3.5.3): the CL is eq 3.19's whatever the control, the
  // hull is out of the water and drags nothing.
  HydroParameters fp = testing::SysserLikeWithFoil();
  fp.full_foiling = true;
  const HydroModel ff(fp, AllRules());
  s.foil_cl = 0.1;
  const HydroForces flying = ff.Evaluate(s);
  EXPECT_TRUE(flying.flying);
  EXPECT_NEAR(flying.foil_cl, ff.FlyingCl(s.speed_ms, s.heel_rad), 1e-15);
  EXPECT_LT(flying.foil_cl, 0.9);
  EXPECT_EQ(flying.foil_vertical_force_n, weight);
  EXPECT_EQ(flying.hydrostatic_lift_n, 0);
  EXPECT_EQ(flying.viscous_canoe_n, 0);
  EXPECT_EQ(flying.residuary_canoe_n, 0);
  EXPECT_EQ(flying.added_waves_n, 0);
  EXPECT_EQ(flying.transom_n, 0);
  EXPECT_GT(flying.viscous_appendages_n, 0);
  // eq 3.18 inverted with CL 0.9 (3.5.3): the foil's 1.2 m^2 canted 20 deg
  // projects 1.2 cos 20 on the waterplane; 1e-12 m/s: the same arithmetic.
  const double a_xfoil = 1.2 * std::cos(units::Radians(20));
  EXPECT_NEAR(m.takeoff_speed_ms(), std::sqrt(weight / (0.5 * 1025 * 0.9 * a_xfoil)), 1e-12);
  // Below the take-off speed the foils cannot carry the boat: semi-foiling
  // at CL max, the hull in the water (at 0.6 of it they carry 0.36 of the
  // weight; nearer take-off the lift is held as semi-foiling).
  s.heel_rad = 0;
  s.speed_ms = 0.6 * ff.takeoff_speed_ms();
  const HydroForces low = ff.Evaluate(s);
  EXPECT_FALSE(low.flying);
  EXPECT_EQ(low.foil_cl, 0.9);
  EXPECT_GT(low.viscous_canoe_n, 0);
  s.speed_ms = 1.05 * ff.takeoff_speed_ms();
  EXPECT_TRUE(ff.Evaluate(s).flying);
}

TEST(HydroModel, NeverNaN) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (const HydroParameters& p : {testing::SysserLike(), testing::SysserLikeWithFoil()}) {
    const HydroModel m(p, AllRules());
    for (int i = 0; i < 20000; ++i) {
      HydroState s;
      s.speed_ms = 15 * u(rng) * u(rng);
      s.heel_rad = -0.5 + 2.0 * u(rng);
      s.side_force_n = 1e5 * u(rng) * u(rng);
      s.drive_force_n = 1e4 * u(rng);
      s.tws_ms = 25 * u(rng);
      s.twa_rad = -3.2 + 6.4 * u(rng);
      s.upwind = u(rng) < 0.5;
      s.foil_cl = -1 + 3 * u(rng);
      if (i < 50) s.speed_ms = 0;
      ASSERT_EQ(s.Problem(), "");
      const HydroForces f = m.Evaluate(s);
      ASSERT_TRUE(std::isfinite(f.total_n)) << "V " << s.speed_ms << " heel " << s.heel_rad;
      ASSERT_TRUE(std::isfinite(f.induced.leeway_rad));
      ASSERT_GE(f.total_n, 0);
    }
  }
}

TEST(HydroModel, StateProblems) {
  HydroState s = Upwind();
  s.speed_ms = -1;
  EXPECT_NE(s.Problem().find("speed_ms"), std::string::npos);
  s = Upwind();
  s.heel_rad = std::nan("");
  EXPECT_NE(s.Problem().find("heel_rad"), std::string::npos);
}

TEST(HydroModel, RejectsBadParametersWithTheirName) {
  auto message = [](HydroParameters p) {
    try {
      HydroModel m(p, AllRules());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  HydroParameters p = testing::SysserLike();
  p.conditions.pop_back();
  EXPECT_NE(message(p).find("conditions: 4 conditions — expected 5"), std::string::npos)
      << message(p);
  p = testing::SysserLike();
  p.conditions[2].wetted_area_m2 = -1;
  EXPECT_NE(message(p).find("conditions[2].wetted_area_m2: -1"), std::string::npos) << message(p);
  p = testing::SysserLike();
  p.conditions[3].appendages[1].strips.pop_back();
  EXPECT_NE(message(p).find("conditions[3].appendages[1].strips"), std::string::npos) << message(p);
  p = testing::SysserLike();
  p.heel_rad[0] = 0.1;
  EXPECT_NE(message(p).find("heel_rad[0]"), std::string::npos) << message(p);
  p = testing::SysserLike();
  p.propeller.blades = 1;
  EXPECT_NE(message(p).find("propeller.blades"), std::string::npos) << message(p);
  p = testing::SysserLike();
  p.transom.area_m2.pop_back();
  EXPECT_NE(message(p).find("transom.area_m2"), std::string::npos) << message(p);
  EXPECT_EQ(message(testing::SysserLike()), "");
}

}  // namespace
}  // namespace orc::hydro
