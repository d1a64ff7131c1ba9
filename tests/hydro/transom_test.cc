#include "lib/hydro/transom.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lib/rules/rules.h"
#include "tests/hydro/sysser_boat.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroTransomRules& TransomRules() {
  return rules::DefaultRules().rules.hydro().transom();
}

TransomGeometry Geometry(const TransomData& t) { return {t, 9.45, 9.183}; }
TransomData FixtureTransom() { return testing::SysserLike().transom; }

// Eqs 6.49-6.62 worked as printed for LSM1 9.45 m, volume 9.183 m^3, as the
// reference the transom tests compare against: VLRmult = 2.1 (9.183^(1/3) /
// 9.45)^1.5 = 0.219060 (eq 6.50), c_vlr = min(VLRmult / 0.15, 1) = 1 (eq
// 6.52), the separation point 0.30 + (0.115 / VLRmult)^4 = 0.375951 (eq
// 6.55). Below Fn 0.2, where a2 of eq 6.54 is zero and eq 6.51 passes zero,
// there is no wave (the library's reading of the fit's range).
constexpr double kLsm1 = 9.45, kVolume = 9.183;
const double kVlrMult = 2.1 * std::pow(std::cbrt(kVolume) / kLsm1, 1.5);
const double kSeparation = 0.30 + std::pow(0.115 / kVlrMult, 4);

double WhWlEnd(double fn) {  // eqs 6.49, 6.51
  if (fn <= 0.2) return 0;
  return std::max(1.233 * std::log(fn) + 1.985, 0.0) * kVlrMult / 10 * kLsm1 *
         std::min(kVlrMult / 0.15, 1.0);
}

double A2(double fn) {  // eq 6.54, without its cap at 1
  return fn > 0.2 ? 56 * std::pow(fn - 0.2, 1.75) * kSeparation : 0;
}

// WH_aboveWL of eq 6.62 at grid point k (Fn 0.025 k) for an edge z_tran, an
// overhang and the profile height H_Tprof: eq 6.59 with the standard
// overhang 0.15 LSM1 of the equation, WH_std by eq 6.53 until a2 reaches 1
// at grid point i, then eqs 6.56-6.58 (a3 (1.1 - Fn) / 0.975, a4 0.25, 0.5,
// 0.75, 1 from i on).
double WaterLevelByHand(int k, double z_tran, double overhang, double h_tprof) {
  const double fn = 0.025 * k;
  int i = 0;
  while (A2(0.025 * i) < 1) ++i;
  double wh_std = 0;
  if (k >= i) {
    const double a4[] = {0.25, 0.5, 0.75, 1};
    wh_std = WhWlEnd(fn) * (1.1 - fn) / 0.975 * a4[std::min(k - i, 3)];
  } else if (A2(fn) > 0) {
    wh_std = WhWlEnd(fn) * (1 - 1 / A2(fn));
  }
  const double standard = 0.15 * kLsm1;
  const double dwh = WhWlEnd(fn) - wh_std;  // eq 6.60
  const double wh_stern = dwh * (standard - overhang) / standard + wh_std - std::min(z_tran, 0.0);
  return wh_stern + h_tprof;
}

// The fixture's transom area below a height (its table, linearly).
double FixtureAreaBelow(double h) {
  const double z[] = {-0.03, 0.0, 0.1, 0.3}, a[] = {0.0, 0.024, 0.20, 0.56};
  if (h <= z[0]) return 0;
  for (int j = 1; j < 4; ++j) {
    if (h <= z[j]) return a[j - 1] + (a[j] - a[j - 1]) * (h - z[j - 1]) / (z[j] - z[j - 1]);
  }
  return a[3];
}

// The fixture: edge 0.03 m under water, profile 0.02 m, no overhang, where
// eq 6.59 gives WH_WLend + 0.03 whatever WH_std is; at Fn 0.35, a1 =
// 0.690569, WH_WLend = 0.142956 m, WH_aboveWL = 0.152956 m. 1e-12 m: the
// same arithmetic.
TEST(Transom, WaterLevelByHand) {
  const TransomModel t(Geometry(FixtureTransom()), 9840, TransomRules());
  const std::vector<double> levels = t.WaterLevels(0);
  ASSERT_EQ(t.fn_grid().size(), 41u);
  EXPECT_NEAR(t.fn_grid()[14], 0.35, 1e-12);
  for (int k : {12, 14, 16, 20}) {  // Fn 0.30, 0.35, 0.40, 0.50
    EXPECT_NEAR(levels[k], WaterLevelByHand(k, -0.03, 0, -0.02), 1e-12) << "Fn " << 0.025 * k;
  }
  EXPECT_NEAR(levels[14], 0.152956, 1e-6);
}

// Half the standard overhang brings WH_std in: eq 6.53 at Fn 0.35 (a2
// 0.761), a2 reaches 1 at Fn 0.40 (i = 16), so a4 = 0.25 there and 1 from
// Fn 0.475.
TEST(Transom, WaterLevelBehindAnOverhangByHand) {
  TransomData d = FixtureTransom();
  d.overhang_m = 0.075 * kLsm1;
  const TransomModel t(Geometry(d), 9840, TransomRules());
  const std::vector<double> levels = t.WaterLevels(0);
  for (int k : {10, 14, 15, 16, 17, 18, 19, 20, 30}) {
    EXPECT_NEAR(levels[k], WaterLevelByHand(k, -0.03, 0.075 * kLsm1, -0.02), 1e-12)
        << "Fn " << 0.025 * k;
  }
}

// The fixture's transom stays wet at Fn 0.35 however far forward the crew
// goes: 15 steps of 0.01 LSM1, each raising the stern by 700 kg x 0.0945 m
// / (9840 kg x 25 m) x 4.67 m = 1.25577 mm, 18.8366 mm in all. In the
// transom's own heights (which rise with it) the water stands at WH_stern +
// H_Tprof, WH_stern taken with the raised edge z_tran = -0.03 m + rise (eq
// 6.59's min(z_tran, 0)); the area is the fixture's below it. 1e-12: the
// same arithmetic.
TEST(Transom, CrewShiftToTheLimit) {
  const TransomModel t(Geometry(FixtureTransom()), 9840, TransomRules());
  EXPECT_NEAR(t.crew_shift_m(), 0.15 * 9.45, 1e-12);
  const double rise = 15 * 700 * 0.0945 / (9840 * 25) * 4.67;
  EXPECT_NEAR(t.rise_m(), rise, 1e-12);
  const auto area = [&](int k) {
    return FixtureAreaBelow(WaterLevelByHand(k, -0.03 + rise, 0, -0.02));
  };
  EXPECT_NEAR(t.ImmersedArea(0.35), area(14), 1e-12);
  EXPECT_NEAR(t.ImmersedArea(0.20), area(8), 1e-12);  // still water, raised stern
  EXPECT_NEAR(t.ImmersedArea(0.5), area(20), 1e-12);
  EXPECT_NEAR(t.ImmersedArea(0.3625), 0.5 * (area(14) + area(15)), 1e-12);  // between grid points
}

// Immersed 0.06 m behind a standard-length overhang: WH_std at Fn 0.35 is
// -0.0447 m, so the edge runs dry once raised by 0.0153 m: 13 steps.
TEST(Transom, CrewShiftStopsWhenDry) {
  TransomData d = FixtureTransom();
  d.lower_edge_height_m = -0.06;
  d.profile_height_m = -0.06;
  d.overhang_m = 0.15 * 9.45;
  d.area_height_m = {-0.06, 0.0, 0.2};
  d.area_m2 = {0, 0.05, 0.3};
  const TransomModel t(Geometry(d), 9840, TransomRules());
  EXPECT_NEAR(t.crew_shift_m(), 13 * 0.0945, 1e-12);
  EXPECT_EQ(t.ImmersedArea(0.35), 0.0);
  EXPECT_EQ(t.Drag(1e4, 0.35, 500), 0.0);
}

TEST(Transom, RaisedEdgeLengthensTheOverhang) {
  TransomData d = FixtureTransom();
  d.lower_edge_height_m = 0.01;
  d.profile_height_m = 0.01;
  d.overhang_m = 0.3;
  d.area_height_m = {0.01, 0.1, 0.3};
  d.area_m2 = {0, 0.1, 0.4};
  const TransomModel fixed(Geometry(d), 9840, TransomRules());
  d.overhang_per_rise = 5;
  const TransomModel growing(Geometry(d), 9840, TransomRules());
  EXPECT_GT(fixed.ImmersedArea(0.35), 0);
  EXPECT_LT(growing.ImmersedArea(0.35), fixed.ImmersedArea(0.35));
}

// ERRATA eq 6.63: Cd = 0.029 (A_Tr / AMS1c)^1.5 / sqrt(Cd_hull), Cd_hull =
// Rf / (q AMS1c). q 1e4 Pa, Rf 500 N: Cd_hull = 0.0307314; A_Tr 0.261415
// m^2 (the crew-shifted area at Fn 0.35 above): Cd = 0.029 x 0.0644033 /
// 0.175304 = 0.0106541; D = Cd q AMS1c = 173.344 N. 1e-9 N: the same
// arithmetic.
TEST(Transom, HoernerBaseDragByHand) {
  const TransomModel t(Geometry(FixtureTransom()), 9840, TransomRules());
  const double rise = 15 * 700 * 0.0945 / (9840 * 25) * 4.67;
  const double area = FixtureAreaBelow(WaterLevelByHand(14, -0.03 + rise, 0, -0.02));
  const double q = 1e4, ams1 = 1.627, cd_hull = 500 / (q * ams1);
  EXPECT_NEAR(t.Drag(q, 0.35, 500),
              0.029 * std::pow(area / ams1, 1.5) / std::sqrt(cd_hull) * q * ams1, 1e-9);
  // More friction means a thicker boundary layer and less base drag.
  EXPECT_LT(t.Drag(1e4, 0.35, 1000), t.Drag(1e4, 0.35, 500));
}

TEST(Transom, NoTransomNoDrag) {
  const TransomModel none;
  EXPECT_EQ(none.ImmersedArea(0.4), 0.0);
  EXPECT_EQ(none.Drag(1e4, 0.4, 500), 0.0);
}

}  // namespace
}  // namespace orc::hydro
