// Sail areas and centres of effort (5.2.1, 5.2.2, 5.2.5): the girth formulas
// against shapes whose answers are known, and hand-worked values.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/rig/headsail.h"
#include "lib/rig/mainsail.h"
#include "lib/rig/planform.h"
#include "lib/rules/rules.h"
#include "tests/rig/hand_sails.h"
#include "tests/rig/test_rules.h"

namespace orc::rig {
namespace {

TEST(Planform, TriangleAreaAndCentroid) {
  // A right triangle, base 4 at the foot, height 12: area 24, centroid a
  // third of the way up and a third of the base from the luff.
  const Planform t = {{0, 4}, {12, 0}};
  EXPECT_DOUBLE_EQ(PlanformArea(t), 24);
  const Centroid c = PlanformCentroid(t);
  EXPECT_NEAR(c.s, 4, 1e-12);
  EXPECT_NEAR(c.n, 4.0 / 3, 1e-12);
  // The same triangle cut into girths has the same centroid.
  const Planform cut = {{0, 4}, {3, 3}, {6, 2}, {9, 1}, {12, 0}};
  EXPECT_NEAR(PlanformCentroid(cut).s, 4, 1e-12);
  EXPECT_NEAR(PlanformCentroid(cut).n, 4.0 / 3, 1e-12);
}

TEST(Planform, AreaWithinAStripAlongTheLuff) {
  // Width 4 (1 - s/12): within 1 m of the luff from s = 6 up, the width is
  // above 1 until s = 9, then the triangle's own tip (area 1.5).
  const Planform t = {{0, 4}, {12, 0}};
  EXPECT_NEAR(AreaWithinLuffStrip(t, 6, 1.0), 3 * 1.0 + 1.5, 1e-12);
  EXPECT_NEAR(AreaWithinLuffStrip(t, 0, 10.0), 24, 1e-12);  // wider than the sail
  EXPECT_NEAR(AreaWithinLuffStrip(t, 12, 1.0), 0, 1e-12);
}

TEST(Mainsail, TriangularSailHasItsGirthsAtTheErsHeights) {
  // Girths of a triangle: eq 5.1 puts them at 1/4, 1/2, 3/4 and 7/8 of P,
  // eq 5.2 gives P E / 2, eq 5.3 no roach, eq 5.7 P/3 + 0.024 P.
  const double p = 12, e = 4;
  const MainsailGirths g{0, e / 8, e / 4, e / 2, 3 * e / 4};
  const GirthHeights h = MainsailGirthHeights(p, e, g);
  EXPECT_NEAR(h.mqwh, p / 4, 1e-12);
  EXPECT_NEAR(h.mwh, p / 2, 1e-12);
  EXPECT_NEAR(h.mtwh, 3 * p / 4, 1e-12);
  EXPECT_NEAR(h.muwh, 7 * p / 8, 1e-12);
  EXPECT_NEAR(MainsailGirthArea(p, e, g), p * e / 2, 1e-12);
  EXPECT_NEAR(MainsailMeasuredArea(p, e, g), p * e / 2, 1e-12);
  EXPECT_NEAR(MainsailRoach(p, g, Rules().mainsail()), 0, 1e-12);
  EXPECT_NEAR(MainsailCeh(p, e, g, Rules().mainsail()), p / 3 + 0.024 * p, 1e-12);
}

TEST(Mainsail, HandWorkedRoachedSail) {
  // The sample cr10 mainsail, P 12, E 4.1, against eqs 5.1-5.4 and 5.7
  // worked as printed (tests/rig/hand_sails.h): MWH 6.17083, MQWH 3.11681,
  // MTWH 9.20572, MUWH 10.66110 m, area 29.6074 m^2, upper area 17.745 m^2,
  // roach 0.169426, CEH 4.74207 m. 1e-12: the same arithmetic, the area and
  // centroid summed in another order.
  const double p = 12, e = 4.1;
  const MainsailGirths g{0.15, 0.88, 1.55, 2.55, 3.45};
  const hand::MainsailByHand m = hand::Mainsail(p, e, 0.15, 0.88, 1.55, 2.55, 3.45);
  const GirthHeights h = MainsailGirthHeights(p, e, g);
  EXPECT_NEAR(h.mwh, m.mwh, 1e-12);
  EXPECT_NEAR(h.mqwh, m.mqwh, 1e-12);
  EXPECT_NEAR(h.mtwh, m.mtwh, 1e-12);
  EXPECT_NEAR(h.muwh, m.muwh, 1e-12);
  EXPECT_NEAR(MainsailGirthArea(p, e, g), m.area_m2, 1e-12);
  EXPECT_NEAR(m.upper_area_m2, 17.745, 1e-12);
  EXPECT_NEAR(MainsailUpperArea(p, g), m.upper_area_m2, 1e-12);
  EXPECT_NEAR(MainsailRoach(p, g, Rules().mainsail()), m.roach, 1e-12);
  EXPECT_NEAR(MainsailCeh(p, e, g, Rules().mainsail()), m.ceh_m, 1e-12);
  EXPECT_NEAR(MainsailMeasuredArea(p, e, g), 29.07, 1e-12);
}

TEST(Mainsail, DefaultGirthsGiveTheDocumentedCentreOfEffort) {
  // 5.2.1: "with the present defaults we have CEH = 0.40 P"; the stand-in
  // default girths also give the reference roach 0.2 of eq 5.42. Eq 5.1 is
  // not scale-free (its girth heights move with E^2 / P), so CEH / P moves
  // by a few thousandths over mainsail aspect ratios P/E of 2.5 to 3.5.
  const auto& f = Rules().mainsail().default_girths();
  for (double aspect : {2.5, 2.9, 3.5}) {
    const double e = 4.0, p = aspect * e;
    const MainsailGirths g{f.mhb() * e, f.muw() * e, f.mtw() * e, f.mhw() * e, f.mqw() * e};
    EXPECT_NEAR(MainsailCeh(p, e, g, Rules().mainsail()) / p, 0.40, 0.0025);
    EXPECT_NEAR(MainsailRoach(p, g, Rules().mainsail()), 0.20, 0.005);
  }
}

TEST(Mainsail, MdlLimit) {
  // eq 5.31 with IG 13 m and RM@25 3000 kg m: 0.036 (13 3000 / 25)^0.25.
  // 1e-12 m: the same arithmetic.
  EXPECT_NEAR(MdlMax(13, 3000, Rules().mainsail()), 0.036 * std::pow(13 * 3000 / 25.0, 0.25),
              1e-12);
}

TEST(Headsail, JibAreaAndItsPlanform) {
  // The sample cr10 genoa by eq 5.8, and the planform's trapezoids, which
  // are eq 5.23's sum (HLP coefficient 1 + 0.1 / 0.225 = 1.4444...).
  const HeadsailGirths g{13.2, 5.45, 4.08, 2.74, 1.40, 0.72, 0.05};
  // Eq 5.8 gives 36.1750 m^2, eq 5.23 36.1705 m^2 (tests/rig/hand_sails.h);
  // 1e-12: the same arithmetic.
  EXPECT_NEAR(JibArea(g), hand::HeadsailArea(13.2, 5.45, 4.08, 2.74, 1.40, 0.72, 0.05, 1.445),
              1e-12);
  // source: eq 5.23 prints the HLP coefficient as 1.444444.
  EXPECT_NEAR(FlyingHeadsailArea(g),
              hand::HeadsailArea(13.2, 5.45, 4.08, 2.74, 1.40, 0.72, 0.05, 1.444444), 1e-12);
  EXPECT_NEAR(PlanformArea(HeadsailPlanform(g)), FlyingHeadsailArea(g), 1e-5);
}

TEST(Headsail, CentroidHeightFollowsTheLuffAngle) {
  // A triangular jib: luff 10, HLP 4 with the girths of a triangle whose
  // clew is at 0.1 of the luff. Upright its centroid is the planform's s;
  // a luff leaning by theta lowers the aft part of the sail by n sin(theta).
  // Above HLP the width falls linearly to the head: w(s) = 4 (10 - s) / 9 at
  // the girth levels s = 3.25, 5.5, 7.75, 8.875.
  const HeadsailGirths g{10, 4, 3.0, 2.0, 1.0, 0.5, 0};
  const Centroid c = PlanformCentroid(HeadsailPlanform(g));
  // Triangle (0,0), (10,0), (1,4) in (s, n): centroid (11/3, 4/3).
  EXPECT_NEAR(c.s, 11.0 / 3, 1e-12);
  EXPECT_NEAR(c.n, 4.0 / 3, 1e-12);
  EXPECT_NEAR(HeadsailCentroidHeight(g, 0), 11.0 / 3, 1e-12);
  const double theta = 0.3;
  EXPECT_NEAR(HeadsailCentroidHeight(g, theta),
              11.0 / 3 * std::cos(theta) - 4.0 / 3 * std::sin(theta), 1e-12);
}

TEST(Headsail, LegacyCodeZeroKeepsItsRatioAndTheTransitionArea) {
  const auto& fr = Rules().flying_headsail();
  const HeadsailGirths g = LegacyCodeZeroGirths(18, 17, 9, 5, fr);
  // eq 5.24: 0.5 (18 + 17)(9 + 20)/6 = 84.5833; 0.94 of it.
  EXPECT_NEAR(FlyingHeadsailArea(g), 0.94 * 0.5 * (18 + 17) * (9 + 20) / 6, 1e-4);
  // The text's simplification: HLP = Area / [0.1125 HLU (2.544444 + 4 MFR)],
  // MFR = SHW / SFL (8.23707 m); 1e-12 m: the same sum, regrouped.
  // source: 5.2.5, "TRANSITION 2013-2014 formulas", prints 2.544444.
  EXPECT_NEAR(g.hlp,
              0.94 * 0.5 * (18 + 17) * (9 + 20) / 6 / (0.1125 * 18 * (2.544444 + 4 * 5.0 / 9)),
              1e-12);
  EXPECT_NEAR(g.hhw / g.hlp, 5.0 / 9, 1e-12);
  EXPECT_NEAR(g.hhb, 0.05 * g.hlp, 1e-12);
  EXPECT_DOUBLE_EQ(g.hlu, 18);
}

TEST(Headsail, FlyingDefaultArea) {
  // eq 5.25 with ISP 17.2, TPS 5.4, HHW/HLP 0.5.
  EXPECT_NEAR(FlyingHeadsailDefaultArea(17.2, 5.4, 0.5), 46.44, 1e-12);
}

}  // namespace
}  // namespace orc::rig
