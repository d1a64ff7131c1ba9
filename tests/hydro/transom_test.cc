#include "lib/hydro/transom.h"

#include <gtest/gtest.h>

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

// Worked separately (Python) from eqs 6.49-6.62 for LSM1 9.45 m, volume
// 9.183 m^3: VLRmult = 2.1 (9.183^(1/3) / 9.45)^1.5 = 0.219060, c_vlr 1,
// separation point 0.30 + (0.115 / 0.219060)^4 = 0.375951. At Fn 0.35:
// a1 = 1.233 ln 0.35 + 1.985 = 0.690569, WH_WLend = a1 VLRmult / 10 LSM1 =
// 0.142956 m; with the edge 0.03 m under water and no overhang,
// WH_stern = 0.142956 + 0.03, WH_aboveWL = WH_stern - 0.02 = 0.152956 m.
TEST(Transom, WaterLevelByHand) {
  const TransomModel t(Geometry(FixtureTransom()), 9840, TransomRules());
  const std::vector<double> levels = t.WaterLevels(0);
  ASSERT_EQ(t.fn_grid().size(), 41u);
  EXPECT_NEAR(t.fn_grid()[14], 0.35, 1e-12);
  EXPECT_NEAR(levels[14], 0.15295618930797455, 1e-12);
  EXPECT_NEAR(levels[12], 0.11360986170725591, 1e-12);  // Fn 0.30
  // Transom separation (a2 >= 1) from Fn 0.40: a3 a4 from there on.
  EXPECT_NEAR(levels[20], 0.2439960031246097, 1e-12);  // Fn 0.50: a4 = 1
}

// The fixture's transom stays wet at Fn 0.35 however far forward the crew
// goes: 15 steps of 0.01 LSM1, each raising the stern by 700 kg x 0.0945 m
// / (9840 kg x 25 m) x 4.67 m = 1.25577 mm.
TEST(Transom, CrewShiftToTheLimit) {
  const TransomModel t(Geometry(FixtureTransom()), 9840, TransomRules());
  EXPECT_NEAR(t.crew_shift_m(), 0.15 * 9.45, 1e-12);
  EXPECT_NEAR(t.rise_m(), 0.018836615853658534, 1e-12);
  EXPECT_NEAR(t.ImmersedArea(0.35), 0.26141523221776886, 1e-12);
  EXPECT_NEAR(t.ImmersedArea(0.20), 0.016930707317073173, 1e-12);  // still water, raised stern
  EXPECT_NEAR(t.ImmersedArea(0.5), 0.4252868970877121, 1e-12);
  EXPECT_NEAR(t.ImmersedArea(0.3625), 0.5 * (0.26141523221776886 + 0.29311349672122344),
              1e-12);  // between 0.35 and 0.375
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
// m^2: Cd = 0.029 x 0.0644033 / 0.175304 = 0.0106541; D = Cd q AMS1c.
TEST(Transom, HoernerBaseDragByHand) {
  const TransomModel t(Geometry(FixtureTransom()), 9840, TransomRules());
  EXPECT_NEAR(t.Drag(1e4, 0.35, 500), 173.34420603176528, 1e-9);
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
