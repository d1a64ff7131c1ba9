#include "lib/hydro/induced.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lib/core/units.h"
#include "lib/rules/rules.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroInducedRules& InducedRules() {
  return rules::DefaultRules().rules.hydro().induced();
}

InducedModel Model(InducedConfiguration c = InducedConfiguration::kConventional,
                   bool hull_lift = true, CanardData canard = {}) {
  return InducedModel(InducedRules(), 1025, c, hull_lift, canard);
}

// The hand computations below use 2 pi where the rules file has the 2-D
// slope 6.283185307 (1e-10 relative less) and otherwise the same
// arithmetic: 1e-9 relative.
constexpr double kInducedRel = 1e-9;

TEST(Induced, RudderAreaRisesSinusoidallyToTwiceAt30Degrees) {
  const InducedModel m = Model();
  EXPECT_EQ(m.RudderAreaFactor(0), 0);
  EXPECT_NEAR(m.RudderAreaFactor(units::Radians(15)), 2 * std::sin(units::kPi / 4), 1e-14);
  EXPECT_NEAR(m.RudderAreaFactor(units::Radians(30)), 2, 1e-12);
  EXPECT_NEAR(m.RudderAreaFactor(units::Radians(45)), 2, 1e-12);
}

TEST(Induced, HelmboldLiftSlope) {
  const InducedModel m = Model();
  // Helmbold: 2 pi AR / (2 + sqrt(AR^2 + 4)).
  EXPECT_NEAR(m.LiftSlope(4), 2 * units::kPi * 4 / (2 + std::sqrt(20.0)), 3.88 * kInducedRel);
  EXPECT_EQ(m.LiftSlope(0), 0);
  // Slender-body limit pi AR / 2 and the 2-D slope 2 pi at large AR.
  EXPECT_NEAR(m.LiftSlope(0.01) / (units::kPi * 0.01 / 2), 1, 0.01);
  EXPECT_NEAR(m.LiftSlope(1e4) / (2 * units::kPi), 1, 0.001);
}

TEST(Induced, WaveEnergyOfEq647) {
  const InducedModel m = Model();
  // 8 kt: 8 (1 - 0.8375 x 1.174^(-0.00248 x 8^3.5)) = 8 (1 - 0.8375 x 0.56208).
  EXPECT_NEAR(m.WaveEnergy(8), 8 * (1 - 0.8375 * std::pow(1.174, -0.00248 * std::pow(8, 3.5))),
              4.23 * kInducedRel);
  // 20 kt: the exponential has died out, the linear law E_w = TWS remains.
  EXPECT_NEAR(m.WaveEnergy(20), 20 * (1 - 0.8375 * std::pow(1.174, -0.00248 * std::pow(20, 3.5))),
              20 * kInducedRel);
  EXPECT_NEAR(m.WaveEnergy(20), 20, 2e-5);
  EXPECT_EQ(m.WaveEnergy(0), 0);
}

InducedInputs Case() {
  InducedInputs in;
  in.q_pa = 1e4;
  in.side_force_n = 3000;
  in.heel_rad = units::Radians(20);
  in.fn = 0.35;
  in.lvr = 4.5;
  in.tws_kt = 12;
  in.drive_side_ratio = 0.2;
  in.lsm1_m = 9.45;
  in.btr = 3.6;
  in.canoe_volume_m3 = 9.183;
  in.canoe_lateral_area_m2 = 5;
  in.canoe_effective_draft_m = 0.8;
  in.effective_draft_m = 1.9;
  in.keel_root_depth_m = 0.5;
  in.max_draft_m = 2.1;
  in.fixed_lift_area_m2 = 1.7;
  in.rudder_lift_area_m2 = 0.7;
  return in;
}

TEST(Induced, KeelRootFreeSurfaceFactorByHand) {
  // LSM1 9.45, Fn 0.3 (fact_Fn 0.5625), LVR 4.5, 8 kt, root 0.3 m deep:
  // h_dyn = -0.087641 x 9.45 x 0.5625 x exp(-0.417 x 4.5) = -0.0713359 m,
  // h_w = 0.25 x 8 x sqrt(2 x 4.23411 / (1025 x 9.81)) = 0.0580403 m,
  // tratio = 2 (0.3 - 0.0713359 +- 0.0290202) / 1.4175 = 0.363570, 0.281681,
  // beff = 0.5 + 0.5 sin(pi tratio) = 0.954702, 0.887012; mean 0.920857.
  InducedInputs in = Case();
  in.fn = 0.3;
  in.tws_kt = 8;
  in.keel_root_depth_m = 0.3;
  const double h_dyn = -0.087641 * 9.45 * 0.5625 * std::exp(-0.417 * 4.5);
  const double energy = 8 * (1 - 0.8375 * std::pow(1.174, -0.00248 * std::pow(8, 3.5)));
  const double h_w = 0.25 * 8 * std::sqrt(2 * energy / (1025 * 9.81));
  auto beff = [&](double wave) {
    return 0.5 + 0.5 * std::sin(units::kPi * 2 * (0.3 + h_dyn + wave) / (0.15 * 9.45));
  };
  const double factor = 0.5 * (beff(h_w / 2) + beff(-h_w / 2));
  EXPECT_NEAR(Model().KeelRootFactor(in), factor, kInducedRel);
  // A single canard halves the loss, twin daggerboards remove it.
  EXPECT_NEAR(Model(InducedConfiguration::kCantingKeelCanard).KeelRootFactor(in),
              1 - (1 - factor) / 2, kInducedRel);
  EXPECT_EQ(Model(InducedConfiguration::kCantingKeelTwinDaggerboards).KeelRootFactor(in), 1.0);
  // A deep root is clear of the waves: full span.
  in.keel_root_depth_m = 2;
  EXPECT_EQ(Model().KeelRootFactor(in), 1.0);
  // A root at the surface in a trough: half the span.
  in.keel_root_depth_m = -1;
  EXPECT_EQ(Model().KeelRootFactor(in), 0.5);
}

TEST(Induced, FunsteadyOnlyForCantingKeels) {
  EXPECT_EQ(Model().Funsteady(20, 5), 1.0);
  const InducedModel canting = Model(InducedConfiguration::kCantingKeel);
  EXPECT_NEAR(canting.Funsteady(20, 5), 1 - (10.0 / 8) * (10.0 / 8) / 200, 1e-15);
  EXPECT_EQ(canting.Funsteady(40, 0.5), 0.9);  // lower bound
}

TEST(Induced, MultiplierOfFigure610) {
  const InducedModel m = Model();
  EXPECT_DOUBLE_EQ(m.Multiplier(0, 0.2), 1.20);
  EXPECT_NEAR(m.Multiplier(units::Radians(7.5), 0.2), 1.12, 1e-9);   // between 5 and 10 deg
  EXPECT_NEAR(m.Multiplier(units::Radians(7.5), 0.35), 1.06, 1e-9);  // half active
  EXPECT_DOUBLE_EQ(m.Multiplier(0, 0.4), 1.0);
  EXPECT_DOUBLE_EQ(m.Multiplier(units::Radians(25), 0.1), 1.0);
}

// 6.5 and 6.5.1 worked as printed for Case() (a conventional yacht): the
// Cl_a lines of the hull and the appendages with Helmbold's slope (2 pi AR
// / (2 + sqrt(AR^2 + 4)), AR = 2 T^2 / A), the rudder's area 2 sin(90 deg
// heel / 30 deg) times its own, the neutral BTR-LVR efficiency (1, a
// stand-in), the leeway where their sum carries the side force, each
// share's DI by eq 6.37 on its span with the image in the hull and the free
// surface (sqrt(2) times the draft: the rules' reading of eq 6.37), the
// appendages' on MHSD times the keel root factor
// (eqs 6.39-6.47; fact_Fn the rules' stand-in, linear between 0.5625 at Fn
// 0.3 and 1 at 0.4), funsteady 1 (conventional), and the multiplier of
// Figure 6.10 (the rules' stand-in: 1.15 at 5 deg, 1 from 20 deg) fully
// active below a drive to side force ratio of 0.3.
struct InducedByHand {
  double leeway_rad, hull_force_n, appendage_force_n, root_factor, hull_drag_n, appendage_drag_n,
      drag_n;
};

double Helmbold(double ar) { return 2 * std::numbers::pi * ar / (2 + std::sqrt(ar * ar + 4)); }

InducedByHand WorkInduced(double heel_deg, double yaw_rad, double multiplier) {
  const double q = 1e4, side = 3000, lsm1 = 9.45, t_canoe = 0.8, canoe_area = 5, mhsd = 1.9;
  const double hull_cla = Helmbold(2 * t_canoe * t_canoe / canoe_area) * canoe_area;
  const double area = 1.7 + 0.7 * 2 * std::sin(std::numbers::pi / 2 * std::min(heel_deg / 30, 1.0));
  const double appendage_cla = Helmbold(2 * mhsd * mhsd / area) * area;
  InducedByHand r;
  r.leeway_rad = (side / q - hull_cla * yaw_rad) / (hull_cla + appendage_cla);
  r.hull_force_n = q * hull_cla * (r.leeway_rad + yaw_rad);
  r.appendage_force_n = side - r.hull_force_n;
  // Keel root 0.5 m deep at Fn 0.35, LVR 4.5, TWS 12 kt.
  const double fact_fn = 0.5625 + (1 - 0.5625) * (0.35 - 0.3) / 0.1;
  const double h_dyn = -0.087641 * lsm1 * fact_fn * std::exp(-0.417 * 4.5);              // eq 6.45
  const double e_w = 12 * (1 - 0.8375 * std::pow(1.174, -0.00248 * std::pow(12, 3.5)));  // 6.47
  const double h_w = 0.25 * 12 * std::sqrt(2 * e_w / (1025 * 9.81));                     // eq 6.46
  const auto beff = [&](double dist) {  // eqs 6.40-6.42
    const double tratio = std::clamp(2 * dist / (0.15 * lsm1), 0.0, 0.5);
    return 0.5 + 0.5 * std::sin(std::numbers::pi * tratio);
  };
  r.root_factor = 0.5 * (beff(0.5 + h_dyn + 0.5 * h_w) + beff(0.5 + h_dyn - 0.5 * h_w));
  const double image = std::numbers::sqrt2;
  r.hull_drag_n = r.hull_force_n * r.hull_force_n /
                  (std::numbers::pi * q * (image * t_canoe) * (image * t_canoe));
  const double span = image * mhsd * r.root_factor;
  r.appendage_drag_n =
      r.appendage_force_n * r.appendage_force_n / (std::numbers::pi * q * span * span);
  r.drag_n = multiplier * (r.hull_drag_n + r.appendage_drag_n);
  return r;
}

// At 20 deg: hull slope(2 x 0.8^2 / 5) x 5 = 2.00245 m^2/rad; appendages
// 1.7 + 0.7 x 2 sin 60 = 2.91244 m^2 at MHSD 1.9, slope(2.47902) x 2.91244 =
// 8.74894; leeway 0.3 / 10.7514 = 0.0279036 rad; hull 558.756 N, appendages
// 2441.244 N; root factor 0.998605; DI = 7.764 + 26.348 N; multiplier 1.
TEST(Induced, LiftLinesAndDragByHand) {
  const InducedResult r = Model().Compute(Case());
  const InducedByHand h = WorkInduced(20, 0, 1.0);
  EXPECT_NEAR(r.leeway_rad, h.leeway_rad, 0.0279 * kInducedRel);
  EXPECT_NEAR(r.hull_force_n, h.hull_force_n, 558 * kInducedRel);
  EXPECT_NEAR(r.appendage_force_n, h.appendage_force_n, 2441 * kInducedRel);
  EXPECT_NEAR(r.root_factor, h.root_factor, kInducedRel);
  EXPECT_NEAR(r.hull_drag_n, h.hull_drag_n, 7.76 * kInducedRel);
  EXPECT_NEAR(r.appendage_drag_n, h.appendage_drag_n, 26.3 * kInducedRel);
  EXPECT_NEAR(r.drag_n, h.drag_n, 34.1 * kInducedRel);
  EXPECT_EQ(r.multiplier, 1.0);
  // The comment's rounded figures, to catch a hand computation gone wrong.
  EXPECT_NEAR(h.leeway_rad, 0.0279036, 1e-7);
  EXPECT_NEAR(h.drag_n, 34.112, 1e-3);
}

TEST(Induced, HullAsymmetryLoadsTheHull) {
  InducedInputs in = Case();
  in.hull_yaw_asymmetry_rad = 0.01;
  const InducedResult r = Model().Compute(in);
  // The hull's line starts at 0.01 rad: leeway (0.3 - 2.00245 x 0.01) /
  // 10.7514 = 0.0260411 rad, hull 721.705 N, DI 35.9007 N.
  const InducedByHand h = WorkInduced(20, 0.01, 1.0);
  EXPECT_NEAR(r.leeway_rad, h.leeway_rad, 0.026 * kInducedRel);
  EXPECT_NEAR(r.hull_force_n, h.hull_force_n, 721 * kInducedRel);
  EXPECT_NEAR(r.drag_n, h.drag_n, 35.9 * kInducedRel);
  EXPECT_GT(r.drag_n, Model().Compute(Case()).drag_n);  // asymmetry costs drag
  // Twin daggerboards: the asymmetry is not used (table of 6.5).
  const InducedModel twin = Model(InducedConfiguration::kCantingKeelTwinDaggerboards);
  EXPECT_EQ(twin.Compute(in).leeway_rad, twin.Compute(Case()).leeway_rad);
}

TEST(Induced, SmallHeelMultiplied) {
  InducedInputs in = Case();
  in.heel_rad = units::Radians(5);  // rudder 2 sin 15 deg of its area, multiplier 1.15
  EXPECT_NEAR(Model().Compute(in).drag_n, WorkInduced(5, 0, 1.15).drag_n, 39.9 * kInducedRel);
}

TEST(Induced, CanardDraftAndNoHullLift) {
  CanardData canard{1.8, units::Radians(10)};
  InducedInputs in = Case();
  in.canard_root_depth_m = 0.5;
  const InducedResult r =
      Model(InducedConfiguration::kCantingKeelCanard, false, canard).Compute(in);
  // Eq 6.38: 0.5 + 1.8 cos(10 - 20 deg) = 2.27267 m, deeper than MHSD 1.9;
  // the 19 % LSM1 cut-off (1.7955 m) then applies to canting keels, and the
  // span's image (sqrt(2)) to the result.
  EXPECT_NEAR(r.effective_draft_m, std::numbers::sqrt2 * 0.19 * 9.45 * r.root_factor * r.funsteady,
              1e-12);
  EXPECT_EQ(r.hull_force_n, 0.0);
  EXPECT_NEAR(r.appendage_force_n, 3000, 1e-9);
}

TEST(Induced, FoilYachtsUseEq314) {
  InducedInputs in = Case();
  in.foils = true;
  // Eq 3.14 with T_eff = 1.31 Tmax (3.5): 3000^2 / (q pi (1.31 x 2.1)^2).
  EXPECT_NEAR(Model().Compute(in).drag_n,
              3000.0 * 3000 / (1e4 * std::numbers::pi * std::pow(1.31 * 2.1, 2)),
              37.85 * kInducedRel);
}

}  // namespace
}  // namespace orc::hydro
