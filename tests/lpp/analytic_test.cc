// The LPP's hull computations on hulls with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/lpp/beam_depth.h"
#include "lib/lpp/bulb_wing.h"
#include "lib/lpp/draft.h"
#include "lib/lpp/freeboards.h"
#include "lib/lpp/hydrostatics.h"
#include "lib/lpp/lengths.h"
#include "lib/lpp/stability.h"
#include "lib/lpp/strips.h"
#include "lib/lpp/transom.h"
#include "lib/rules/rules.h"
#include "tests/hull/analytic_hulls.h"
#include "tests/lpp/test_rules.h"

namespace orc::lpp {
namespace {

using hull::Waterplane;
using orc::testing::BoxSpec;
using orc::testing::WigleySpec;

HullModel Model(const orc::v1::Hull& hull) {
  std::vector<std::string> warnings;
  return HullModel(hull::BuildGeometry(hull, Rules().stripping(), "test.off", &warnings), 96);
}

// A deep box, so that the wall-sided formula holds to 33 deg (bilge
// emergence at tan(phi) = 2T/B) and the deck stays dry to 53 deg.
BoxSpec DeepBox() {
  BoxSpec b;
  b.beam = 3.0;
  b.draft = 1.0;
  b.depth = 3.0;
  return b;
}

TEST(BoxStability, RightingArmAgainstTheWallSidedFormula) {
  const BoxSpec b = DeepBox();
  const HullModel model = Model(orc::testing::BoxHull(b));
  const double volume = b.length * b.beam * b.draft;
  Loading load{volume, {0.5 * b.length, 0, 0.0}, 1025};
  // GM = KB + BM - KG = T/2 + B^2 / (12 T) - T = 0.25 m.
  const double bm = b.beam * b.beam / (12 * b.draft), gm = 0.5 * b.draft + bm - b.draft;
  EXPECT_NEAR(MetacentreZ(model, Waterplane::Level(0), volume), -0.5 * b.draft + bm, 1e-7);
  // Within 1 % (the tolerance); the sections are exact polygons, so
  // the agreement is much closer.
  for (double deg : {5.0, 10.0, 20.0, 30.0}) {
    const double phi = units::Radians(deg);
    const double exact = std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi));
    const double gz = RightingArmAt(model, Waterplane::Level(0), load, phi);
    EXPECT_NEAR(gz, exact, 0.01 * exact) << deg << " deg";
    EXPECT_NEAR(gz, exact, 1e-6) << deg << " deg";
  }
}

TEST(BoxStability, LimitOfPositiveStability) {
  // A box as deep above the water as below, G at its centre, is the same
  // shape capsized: stable both ways, so its righting arm vanishes at 90 deg.
  BoxSpec b = DeepBox();
  b.depth = 2 * b.draft;
  const HullModel model = Model(orc::testing::BoxHull(b));
  Loading load{b.length * b.beam * b.draft, {0.5 * b.length, 0, 0.0}, 1025};
  std::vector<double> heels;
  for (int d = 0; d <= 180; d += 10) heels.push_back(units::Radians(d));
  std::vector<std::string> warnings;
  const auto curve = RightingArmCurve(model, Waterplane::Level(0), load, heels, &warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_NEAR(curve.front().gz_m(), 0, 1e-9);
  EXPECT_NEAR(curve[9].gz_m(), 0, 1e-6);  // 90 deg
  EXPECT_NEAR(LimitOfPositiveStability(model, Waterplane::Level(0), load, curve),
              units::Radians(90), 1e-4);
  // The deep box with G on the waterline is unstable capsized (KG 2 m from
  // the deck against KB + BM = 1.25 m): it never loses its righting arm.
  const BoxSpec deep = DeepBox();
  const HullModel deep_model = Model(orc::testing::BoxHull(deep));
  Loading deep_load{deep.length * deep.beam * deep.draft, {0.5 * deep.length, 0, 0.0}, 1025};
  const auto deep_curve =
      RightingArmCurve(deep_model, Waterplane::Level(0), deep_load, heels, &warnings);
  for (size_t i = 1; i + 1 < deep_curve.size(); ++i) EXPECT_GT(deep_curve[i].gz_m(), 0);
  EXPECT_NEAR(LimitOfPositiveStability(deep_model, Waterplane::Level(0), deep_load, deep_curve),
              units::kPi, 1e-12);
}

TEST(BoxTrim, FreeTrimPutsBuoyancyUnderGravity) {
  const BoxSpec b = DeepBox();
  const HullModel model = Model(orc::testing::BoxHull(b));
  const double volume = b.length * b.beam * b.draft, zg = 0.4, xg = 0.5 * b.length + 0.3;
  const Equilibrium eq = SolveFreeTrim(model, Waterplane::Level(0), volume, {xg, 0, zg});
  ASSERT_TRUE(eq.converged);
  // By hand, a box trimmed by slope s: x_B = L/2 + s L^2 / (12 T),
  // z_B = -T/2 + s^2 L^2 / (24 T), and x_B - x_G = -s (z_B - z_G).
  auto residual = [&](double s) {
    const double L = b.length, T = b.draft;
    const double xb = 0.5 * L + s * L * L / (12 * T), zb = -0.5 * T + s * s * L * L / (24 * T);
    return xb - xg + s * (zb - zg);
  };
  double lo = 0, hi = 0.2;
  for (int i = 0; i < 100; ++i) (residual(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  EXPECT_NEAR(eq.flotation.plane.slope, 0.5 * (lo + hi), 1e-7);
  EXPECT_NEAR(eq.flotation.volume, volume, 1e-8);
}

TEST(BoxTrim, SolveFindsOneEquilibriumFromNearAndFarStarts) {
  // The Wigley hull heeled 30 deg: started upright, from the plane turned
  // about its waterplane's centre, or from a plane 5 cm high and trimmed,
  // the free-trim solve ends at one equilibrium, within the solve's
  // tolerances: volume 1e-10 relative, the trim residual 1e-7 m, which over
  // its derivative in slope (some 0.3 m here) leaves the slope free by
  // about 3e-7 and the height by that over half the length.
  WigleySpec w;
  const HullModel model = Model(orc::testing::WigleyHull(w));
  const Flotation upright = Float(model, Waterplane::Level(0));
  const hull::Point3 g{upright.centre.x + 0.2, 0, 0.1};
  const double phi = units::Radians(30);
  Waterplane far{phi, 0.02, 0.05};
  std::vector<Equilibrium> solved;
  for (const Waterplane& start : {Waterplane{phi, 0, 0}, TurnedTo(upright, phi), far}) {
    solved.push_back(SolveFreeTrim(model, start, upright.volume, g));
    ASSERT_TRUE(solved.back().converged);
  }
  for (const Equilibrium& eq : solved) {
    EXPECT_NEAR(eq.flotation.volume, upright.volume, 1e-9 * upright.volume);
    EXPECT_NEAR(eq.flotation.plane.height_m, solved[0].flotation.plane.height_m, 1e-5);
    EXPECT_NEAR(eq.flotation.plane.slope, solved[0].flotation.plane.slope, 1e-6);
  }
}

TEST(BoxTrim, TurningAboutTheWaterplaneCentreKeepsAWallSidedVolume) {
  // A box is wall-sided until its bilge or deck edge meets the water: a
  // plane turned about the centre of its waterplane keeps the volume
  // exactly there (rounding only).
  const BoxSpec b = DeepBox();
  const HullModel model = Model(orc::testing::BoxHull(b));
  Flotation f = Float(model, Waterplane{0, 0.01, 0});
  const double volume = f.volume;
  for (double deg : {5.0, 10.0, 20.0}) {
    f = Float(model, TurnedTo(f, units::Radians(deg)));
    EXPECT_NEAR(f.volume, volume, 1e-9 * volume) << deg << " deg";
  }
}

TEST(BoxStability, StartsFromTheCurveGiveTheSameArms) {
  // The curve's own planes as starts (rm1, rm25 and the LPS bisection in
  // RunLpp) change nothing but the work: the same righting arms and limit
  // as solves from upright, to the solve's tolerance.
  BoxSpec b = DeepBox();
  b.depth = 2 * b.draft;
  const HullModel model = Model(orc::testing::BoxHull(b));
  const Loading load{b.length * b.beam * b.draft, {0.5 * b.length + 0.1, 0, 0.05}, 1025};
  std::vector<double> heels;
  for (int d = 0; d <= 180; d += 4) heels.push_back(units::Radians(d));
  std::vector<Waterplane> planes;
  std::vector<std::string> warnings;
  const auto curve = RightingArmCurve(model, Waterplane::Level(0), load, heels, &warnings, &planes);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(planes.size(), curve.size());
  for (double deg : {1.0, 25.0, 61.0}) {
    const double heel = units::Radians(deg);
    const Waterplane start = CurveStart(curve, planes, Waterplane::Level(0), heel);
    EXPECT_EQ(start.heel_rad, heel);
    EXPECT_NEAR(RightingArmAt(model, start, load, heel),
                RightingArmAt(model, Waterplane::Level(0), load, heel), 1e-7)
        << deg << " deg";
  }
  // Bisected to 4 deg / 2^13: the two limits agree far closer than that.
  EXPECT_NEAR(LimitOfPositiveStability(model, Waterplane::Level(0), load, curve, &planes),
              LimitOfPositiveStability(model, Waterplane::Level(0), load, curve), 1e-9);
}

TEST(BoxLengths, SecondMomentOfAUniformBody) {
  const BoxSpec b = DeepBox();
  const HullModel model = Model(orc::testing::BoxHull(b));
  const auto& lr = Rules().lengths();
  const hull::Immersion im =
      hull::ImmerseBody(model.geometry(), 0, Waterplane::Level(0), {true, 1.0});
  // Uniform s5 over [0, L]: LSM = 3.9232 L / sqrt(12) for l = 2, and with
  // the central moment of l = 2.5: 3.9232 (L/2) 3.5^-0.4.
  EXPECT_NEAR(Lsm(im, lr.lsm_coefficient(), 0.3, true, 2.0), 3.9232 * b.length / std::sqrt(12.0),
              1e-9);
  // (the kink of |x - xm|^2.5 at the centre costs the quadrature 1e-5)
  EXPECT_NEAR(Lsm(im, lr.lsm_coefficient(), 0.25, false, 2.5),
              3.9232 * 0.5 * b.length * std::pow(3.5, -0.4), 1e-4);
  EXPECT_NEAR(Lsm0(model, Waterplane::Level(0), lr), 3.9232 * b.length / std::sqrt(12.0), 1e-9);
  const Flotation f = Float(model, Waterplane::Level(0), {true, 10.0 / 11.3});
  const orc::v1::Lengths l = ComputeLengths(model, f, 11.3, lr);
  // Sections alike along the length: every attenuation gives one length.
  EXPECT_NEAR(l.lsm1_ratio_xya(), 0, 1e-12);
  EXPECT_NEAR(l.lsm1_ratio_xyb(), 0, 1e-12);
  // LVR and the sunk planes' heights, by hand from LSM1 and the volume.
  const double lvr = l.lsm1_m() / std::cbrt(b.length * b.beam * b.draft);
  EXPECT_NEAR(l.lvr(), lvr, 1e-12);
  EXPECT_NEAR(l.lsm4_forward_height_m(), l.lsm1_m() * 0.736 * std::pow(lvr, -2.15), 1e-12);
  EXPECT_NEAR(l.lsm6_aft_height_m(), l.lsm1_m() * 0.140 * std::pow(lvr, -1.2), 1e-12);
  EXPECT_NEAR(l.imsl_m(), 0.3194 * (2 * l.lsm1_m() + l.lsm4_m()), 1e-12);
}

TEST(SunkPlane, RaisedByTheHeightsAtTheEnds) {
  const Waterplane p = SunkPlane(Waterplane::Level(0.1), 2.0, 12.0, 0.2, 0.4);
  EXPECT_NEAR(p.Offset(2.0), 0.3, 1e-12);
  EXPECT_NEAR(p.Offset(12.0), 0.5, 1e-12);
}

TEST(BoxBeamDepth, Equations4_13To4_15ByHand) {
  const BoxSpec b = DeepBox();
  const HullModel model = Model(orc::testing::BoxHull(b));
  const double k = 10.0 / 11.0;
  const hull::Immersion im =
      hull::ImmerseBody(model.geometry(), 0, Waterplane::Level(0), {true, k});
  const BeamDepth bd = ComputeBeamDepth(im, Rules().beam_depth());
  // A rectangle separates: 2 int y^2 dy / int dy = B^2 / 6, so
  // B = 3.45 B / sqrt(6); AMS2 = B (1 - e^-kT) / k; T = 2.07 AMS2 / B.
  EXPECT_NEAR(bd.b_m, 3.45 * b.beam / std::sqrt(6.0), 1e-6);
  const double ams2 = b.beam * (1 - std::exp(-k * b.draft)) / k;
  EXPECT_NEAR(bd.ams2_m2, ams2, 1e-6);
  EXPECT_NEAR(bd.ams1_m2, b.beam * b.draft, 1e-9);
  EXPECT_NEAR(bd.t_m, 2.07 * ams2 / bd.b_m, 1e-6);
  EXPECT_NEAR(bd.btr, bd.b_m / bd.t_m, 1e-12);
}

TEST(WigleyHydrostatics, FormCoefficientsAndSymmetry) {
  WigleySpec w;
  const HullModel model = Model(orc::testing::WigleyHull(w));
  DescribeContext c{&model, &Rules(), 10.0, 1025, w.length, true};
  const orc::v1::Hydrostatics h = Describe(c, Waterplane::Level(0));
  // Cb = 4/9, Cp = Cm = Cwp = 2/3 (from the hull's equation), within 0.1 %.
  EXPECT_NEAR(h.cb(), 4.0 / 9.0, 4.0 / 9.0 * 1e-3);
  EXPECT_NEAR(h.cp(), 2.0 / 3.0, 2.0 / 3.0 * 1e-3);
  EXPECT_NEAR(h.cm(), 2.0 / 3.0, 2.0 / 3.0 * 1e-3);
  EXPECT_NEAR(h.cwp(), 2.0 / 3.0, 2.0 / 3.0 * 1e-3);
  EXPECT_NEAR(h.lcb_fraction(), 0.5, 1e-3);
  EXPECT_NEAR(h.lcf_fraction(), 0.5, 1e-3);
  EXPECT_NEAR(h.x_max_section_fraction(), 0.5, 1e-3);
  EXPECT_NEAR(h.displacement_kg(), 1025 * 4.0 / 9.0 * w.length * w.beam * w.draft,
              1025 * 4.0 / 9.0 * 6.25e-3);
  EXPECT_NEAR(h.yaw_rad(), 0, 1e-12);
  // The upright sheer is the Wigley's depth everywhere.
  EXPECT_NEAR(h.freeboard_average_m(), w.depth, 1e-9);
  // Eq 5.28: the integral of freeboard w(x), w from 0.375 to 0.625: half of
  // depth x length.
  EXPECT_NEAR(h.hull_side_area_m2(), 0.5 * w.depth * w.length, 1e-9);
}

// The LPP on sterns that close (see tests/hull/immersion_test.cc): the
// waterline length reaches the pointed stern's last station, and only the
// stern with breadth is a transom. LWL within 1e-6 m (both ends are
// stations); volume, waterplane and LCF within 0.1 % as there.
TEST(TaperedHydrostatics, PointedAndTransomSterns) {
  using orc::testing::TaperedSpec;
  for (const auto stern : {TaperedSpec::Stern::kPointed, TaperedSpec::Stern::kTransom}) {
    TaperedSpec t;
    t.stern = stern;
    const bool pointed = stern == TaperedSpec::Stern::kPointed;
    const HullModel model = Model(orc::testing::TaperedHull(t));
    DescribeContext c{&model, &Rules(), 9.0, 1025, t.length, true};
    const orc::v1::Hydrostatics h = Describe(c, Waterplane::Level(0));
    const orc::testing::TaperedExact exact(t);
    EXPECT_NEAR(h.lwl_m(), exact.lwl, 1e-6) << pointed;
    EXPECT_NEAR(h.x_waterline_aft_m(), t.length, 1e-6) << pointed;
    EXPECT_NEAR(h.volume_m3(), exact.volume, 1e-3 * exact.volume) << pointed;
    EXPECT_NEAR(h.waterplane_area_m2(), exact.waterplane, 1e-3 * exact.waterplane) << pointed;
    EXPECT_NEAR(h.lcf_m(), exact.lcf, 1e-3 * t.length) << pointed;
    const orc::v1::Transom transom =
        DescribeTransom(model, Waterplane::Level(0), 9.0, h.lengths().lsm1_m(), Rules());
    EXPECT_EQ(transom.present(), !pointed);
    if (!pointed) {
      // The smoothed section may bulge past the offsets by a millimetre.
      EXPECT_NEAR(transom.width_m(), t.beam, 1e-3 * t.beam);
    }
  }
}

TEST(WigleyHydrostatics, HeeledHullYawsAndKeepsVolume) {
  WigleySpec w;
  const HullModel model = Model(orc::testing::WigleyHull(w));
  const double volume = Float(model, Waterplane::Level(0)).volume;
  Waterplane p;
  p.heel_rad = units::Radians(20);
  const Equilibrium eq = SolveSinkage(model, p, volume);
  DescribeContext c{&model, &Rules(), 10.0, 1025, w.length, true};
  const orc::v1::Hydrostatics h = Describe(c, eq.flotation.plane);
  EXPECT_NEAR(h.volume_m3(), volume, 1e-9);
  // Symmetric fore and aft: no yaw; the heeled freeboard rises.
  EXPECT_NEAR(h.yaw_rad(), 0, 1e-9);
  EXPECT_GT(h.freeboard_average_m(), w.depth);
}

TEST(BoxKeel, MhsdFromTheReducedDraftOfTheKeelStations) {
  BoxSpec b;
  b.keel_span = 1.5;
  const HullModel model = Model(orc::testing::BoxHull(b));
  const Flotation f = Float(model, Waterplane::Level(0), {true, 1.0});
  const BeamDepth bd = ComputeBeamDepth(f.canoe, Rules().beam_depth());
  const HullKeelDraft d = MhsdOfHullAndKeel(f, bd.btr, Rules().beam_depth());
  // Every keel station has the box section B T and depth T + span; the
  // thickest one decides nothing, the formula takes S and the depth only.
  EXPECT_NEAR(d.trmax_m, ReducedDraft(b.beam * b.draft, b.draft + b.keel_span, bd.btr), 1e-9);
  EXPECT_NEAR(d.mhsd_m, 0.92 * d.trmax_m, 1e-12);
  EXPECT_NEAR(DepthAt(f, 0.5 * (b.keel_x0 + b.keel_x1)), b.draft + b.keel_span, 1e-9);
  EXPECT_NEAR(CanoeSectionAt(f, 1.0), b.beam * b.draft, 1e-9);
}

TEST(BoxKeel, FiveStripsOfARectangularFin) {
  BoxSpec b;
  b.keel_span = 1.5;
  const HullModel model = Model(orc::testing::BoxHull(b));
  const auto apps = DescribeAppendages(model, Waterplane::Level(0), 10.0, Rules().strips());
  ASSERT_EQ(apps.size(), 1u);
  const orc::v1::Appendage& keel = apps[0];
  EXPECT_EQ(keel.kind(), orc::v1::APPENDAGE_KIND_KEEL);
  const double chord = b.keel_x1 - b.keel_x0, h = b.keel_span / 5;
  EXPECT_NEAR(keel.span_m(), b.keel_span, 1e-12);
  EXPECT_NEAR(keel.depth_tip_m(), b.draft + b.keel_span, 1e-12);
  ASSERT_EQ(keel.strips_size(), 5);
  for (int k = 0; k < 5; ++k) {
    const auto& s = keel.strips(k);
    EXPECT_NEAR(s.lateral_area_m2(), chord * h, 1e-9);
    EXPECT_NEAR(s.mean_chord_m(), chord, 1e-9);
    EXPECT_NEAR(s.max_thickness_m(), b.keel_thickness, 1e-9);
    EXPECT_NEAR(s.tc(), b.keel_thickness / chord, 1e-9);
    EXPECT_NEAR(s.volume_m3(), 2.0 / 3.0 * b.keel_thickness * chord * h, 1e-9);
    // Both sides of a parabolic-thickness fin, 1 % over the flat 2 c h; the
    // bottom strip has the tip, 2/3 t c, too.
    const double tip = k == 0 ? 2.0 / 3.0 * b.keel_thickness * chord : 0.0;
    // The ruled surface between 7 stations is 0.5 % short of the parabola.
    EXPECT_NEAR(s.wetted_area_m2(), 2 * chord * h * 1.0096 + tip, 0.01 * (2 * chord * h + tip));
    EXPECT_NEAR(s.mean_depth_m(), b.draft + b.keel_span - (k + 0.5) * h, 1e-9);
    EXPECT_FALSE(s.bulb());
  }
  EXPECT_NEAR(keel.bulb_chord_ratio(), 1.0, 1e-9);
}

TEST(BoxKeel, BulbLongerThanTheFinIsABulbStrip) {
  BoxSpec b;
  b.keel_span = 1.5;
  b.bulb_radius = 0.15;
  b.bulb_overhang = 0.6;
  const HullModel model = Model(orc::testing::BoxHull(b));
  ASSERT_EQ(model.geometry().Count(hull::BodyKind::kKeel), 1);
  const auto apps = DescribeAppendages(model, Waterplane::Level(0), 10.0, Rules().strips());
  const orc::v1::Appendage& keel = apps[0];
  EXPECT_GT(keel.bulb_chord_ratio(), 1.2);
  const auto& s = keel.strips(0);
  EXPECT_TRUE(s.bulb());
  // The bulb rule of 6.1.2: chord the longest extent of its measured points
  // (both overhangs and the fin), thickness (1.6 vol / area) / 0.66.
  EXPECT_NEAR(s.mean_chord_m(), b.keel_x1 - b.keel_x0 + 2 * b.bulb_overhang, 1e-9);
  EXPECT_NEAR(s.max_thickness_m(), 1.6 * s.volume_m3() / s.wetted_area_m2() / 0.66, 1e-12);
}

orc::v1::EffectiveDraft BulbWingOf(const BoxSpec& b) {
  const HullModel model = Model(orc::testing::BoxHull(b));
  const Flotation f = Float(model, Waterplane::Level(0));
  orc::v1::EffectiveDraft d;
  d.set_mhsd_hull_keel_m(1.5);
  int keel = -1;
  for (size_t i = 0; i < model.geometry().bodies.size(); ++i) {
    if (model.geometry().bodies[i].kind == hull::BodyKind::kKeel) keel = int(i);
  }
  ApplyBulbWing(model.geometry(), keel, Waterplane::Level(0), Rules().bulb_wing(), &d);
  return d;
}

TEST(BulbWing, PlainFinHasNoEffect) {
  BoxSpec b;
  b.keel_span = 1.5;
  const orc::v1::EffectiveDraft d = BulbWingOf(b);
  EXPECT_FALSE(d.flag_wing());
  EXPECT_EQ(d.delta_d_m(), 0.0);
  EXPECT_EQ(d.mhsd_m(), 1.5);
}

TEST(BulbWing, RoundBulbIsDetectedAndCostsSpan) {
  BoxSpec b;
  b.keel_span = 1.5;
  b.keel_thickness = 0.10;
  b.bulb_radius = 0.3;  // 6 times the fin's thickness, as on modern keels
  const orc::v1::EffectiveDraft d = BulbWingOf(b);
  EXPECT_TRUE(d.flag_bulb());
  EXPECT_FALSE(d.flag_wing());
  // The bulb's widest point is its centre, r above the tip, 2r wide; the
  // 10 deg line test may move it down the circle while the circle stays
  // outside the line, at most about 20 deg below the centre.
  const double r = b.bulb_radius;
  EXPECT_GT(d.maxw_m(), 2 * r * std::cos(units::Radians(25)));
  EXPECT_LE(d.maxw_m(), 2 * r);
  EXPECT_NEAR(d.dhk0_m(), b.draft + b.keel_span, 1e-12);
  EXPECT_GT(d.tmaxw_m(), d.dhk0_m() - r);
  EXPECT_LT(d.tmaxw_m(), d.dhk0_m() - r * (1 - std::sin(units::Radians(25))));
  EXPECT_NEAR(d.wbulb_m(), d.maxw_m(), 1e-12);
  // A round top: Abu / Ar of a quarter circle minus the fin, near pi/4.
  EXPECT_GT(d.abu_ar(), 0.6);
  EXPECT_LT(d.abu_ar(), 0.83);
  // WBULB / DHK0 = 0.28 > 0.15: f2 = -0.06 + 0.19 (0.28 - 0.15) < 0: a
  // loss, held at -0.025 DHK0 at most, the widest point near the tip: full.
  const double x = d.wbulb_m() / d.dhk0_m();
  const double expect =
      1.5 * BulbF1((d.dhk0_m() - d.tmaxw_m()) / (0.5 * d.maxw_m()), Rules().bulb_wing()) *
      d.upbulbf() * 0.5 * BulbF2(x, Rules().bulb_wing());
  EXPECT_NEAR(d.delta_d_raw_m(), expect, 1e-12);
  EXPECT_NEAR(d.delta_d_m(), std::max(expect, -0.025 * d.dhk0_m()), 1e-12);
  EXPECT_LT(d.delta_d_m(), 0);
  EXPECT_NEAR(d.mhsd_m(), 1.5 + d.delta_d_m(), 1e-12);
}

TEST(BulbWing, FlatWingletsAreWings) {
  BoxSpec b;
  b.keel_span = 1.5;
  b.winglet_span = 0.4;
  const orc::v1::EffectiveDraft d = BulbWingOf(b);
  EXPECT_TRUE(d.flag_wing());
  EXPECT_FALSE(d.flag_bulb());
  EXPECT_NEAR(d.maxw_m(), 0.8, 1e-9);
  EXPECT_NEAR(d.wwing_m(), 0.8, 1e-9);
  // f3(MAXW / DHK0) with MAXW / DHK0 = 0.4 < 0.5: 0.05 x 0.8 = 0.04, a gain.
  const double f1 = BulbF1((d.dhk0_m() - d.tmaxw_m()) / (0.5 * d.maxw_m()), Rules().bulb_wing());
  EXPECT_NEAR(d.delta_d_raw_m(), 1.5 * f1 * BulbF3(0.8 / d.dhk0_m(), Rules().bulb_wing()), 1e-12);
  EXPECT_GT(d.delta_d_m(), 0);
}

TEST(Freeboards, PlaneThroughTheMeasuredFreeboards) {
  WigleySpec w;
  const orc::v1::Hull hull = orc::testing::WigleyHull(w);
  const HullModel model = Model(hull);
  const FreeboardStations s = FindFreeboardStations(hull, model.geometry());
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.sheer_forward_z, w.depth, 1e-12);
  // 0.1 m more freeboard aft than forward: the waterline falls aft.
  const Waterplane p = MeasurementPlane(s, w.depth, w.depth + 0.1);
  EXPECT_NEAR(p.Offset(s.x_forward), 0.0, 1e-12);
  EXPECT_NEAR(p.Offset(s.x_aft), -0.1, 1e-12);
  EXPECT_LT(p.slope, 0);
  // The weights of 5.28 do not change the average of a constant freeboard.
  EXPECT_NEAR(AverageFreeboard(model.geometry(), Waterplane::Level(0.2), Rules().stability()),
              w.depth - 0.2, 1e-9);
}

TEST(Crew, RailArmOfABox) {
  BoxSpec b;
  const HullModel model = Model(orc::testing::BoxHull(b));
  LppInputs in;
  // LSM0 > 4.9: two crew off the rail at 0.7 Bmax/2, the rest at B/2.
  const orc::v1::CrewArm c =
      CrewRighting(model.geometry(), 890, 10.0, 5.0, in, Rules().stability());
  EXPECT_NEAR(c.crew_count(), 10, 1e-12);
  EXPECT_NEAR(c.rail_crew_kg(), 8 * 89, 1e-9);
  EXPECT_NEAR(c.rail_length_m(), 8 * 0.53, 1e-12);
  EXPECT_NEAR(c.carm_m(), 0.5 * b.beam, 1e-12);
  const double moment = 0.5 * b.beam * 8 * 89 + 0.7 * 0.5 * b.beam * 2 * 89;  // eq 4.30
  EXPECT_NEAR(c.crew_rm_upright_nm(), moment * units::kGravity, 1e-9);
  // Below 4.9 m all crew sit on the rail (eq 4.31); a sportboat's hikers
  // sit 0.5 m out.
  in.sportboat = true;
  in.crew_hiking = true;
  const orc::v1::CrewArm s = CrewRighting(model.geometry(), 267, 4.5, 5.0, in, Rules().stability());
  EXPECT_NEAR(s.rail_crew_kg(), 267, 1e-9);
  EXPECT_NEAR(s.carm_m(), 0.5 * b.beam + 0.5, 1e-12);
  EXPECT_NEAR(s.crew_rm_upright_nm(), (0.5 * b.beam + 0.5) * 267 * units::kGravity, 1e-9);
}

}  // namespace
}  // namespace orc::lpp

namespace orc::lpp {
namespace {

TEST(BoxLiftLine, LateralAreaBmlAndCanoeMhsd) {
  BoxSpec b = DeepBox();
  b.keel_span = 1.5;
  const HullModel model = Model(orc::testing::BoxHull(b));
  DescribeContext c{&model, &Rules(), 10.0, 1025, b.length, true};
  const orc::v1::Hydrostatics up = Describe(c, Waterplane::Level(0));
  // Upright the canoe body's profile is L T; BML = I_L / V, I_L = B L^3 / 12
  // (V with the keel's volume).
  EXPECT_NEAR(up.canoe_lateral_area_m2(), b.length * b.draft, 1e-9);
  EXPECT_NEAR(up.bml_m(), b.beam * std::pow(b.length, 3) / 12 / up.volume_m3(), 1e-9);
  EXPECT_NEAR(up.canoe_mhsd_m(), 0.92 * ReducedDraft(b.beam * b.draft, b.draft, up.btr()), 1e-9);
  EXPECT_GT(up.mhsd_m(), up.canoe_mhsd_m());  // the keel adds span
  // Heeled 10 deg about the centre of the waterline (the box keeps its
  // volume): the immersed section reaches tan(10 deg) B/2 up the lee side.
  Waterplane p;
  p.heel_rad = units::Radians(10);
  const orc::v1::Hydrostatics h = Describe(c, p);
  EXPECT_NEAR(h.canoe_lateral_area_m2(), b.length * (b.draft + 0.5 * b.beam * std::tan(p.heel_rad)),
              1e-9);
}

}  // namespace
}  // namespace orc::lpp
