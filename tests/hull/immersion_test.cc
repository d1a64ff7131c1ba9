#include "lib/hull/immersion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/hull/sections.h"
#include "lib/hull/surface.h"
#include "lib/rules/rules.h"
#include "tests/hull/analytic_hulls.h"

namespace orc::hull {
namespace {

using orc::testing::TaperedSpec;
using orc::testing::WigleySpec;

const orc::v1::StrippingRules& Stripping() {
  return orc::rules::DefaultRules().rules.lpp().stripping();
}

HullGeometry Geometry(const orc::v1::Hull& hull) {
  std::vector<std::string> warnings;
  HullGeometry g = BuildGeometry(hull, Stripping(), "test.off", &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings[0];
  return g;
}

// Relative error of a computed value.
double Rel(double value, double exact) { return std::fabs(value - exact) / std::fabs(exact); }

// The Wigley hull's exact hydrostatics at z = 0 (by hand from its equation).
struct WigleyExact {
  double volume, waterplane, lcb, vcb, lcf, ams;
  explicit WigleyExact(const WigleySpec& w)
      : volume(4.0 / 9.0 * w.length * w.beam * w.draft),
        waterplane(2.0 / 3.0 * w.length * w.beam),
        lcb(0.5 * w.length),
        vcb(-3.0 / 8.0 * w.draft),
        lcf(0.5 * w.length),
        ams(2.0 / 3.0 * w.beam * w.draft) {}
};

struct WigleyErrors {
  double volume, waterplane, lcb, vcb, ams;
};

WigleyErrors WigleyAt(int stations) {
  WigleySpec w;
  w.stations = stations;
  const HullGeometry g = Geometry(orc::testing::WigleyHull(w));
  const Immersion im = ImmerseBody(g, 0, Waterplane::Level(0), {});
  const WigleyExact exact(w);
  const Point3 c = im.Centroid();
  return {Rel(im.volume, exact.volume), Rel(im.waterplane_area, exact.waterplane),
          std::fabs(c.x - exact.lcb) / w.length, Rel(c.z, exact.vcb), Rel(im.max_area, exact.ams)};
}

// Tolerance 0.1 % (the issue's): the sections are polygons of 61 points,
// the quadrature is exact for the Wigley's parabolic waterline and area
// curve, so what is left is the polygon error, about 1e-4.
TEST(WigleyHull, UprightHydrostaticsWithinOneTenthPercent) {
  WigleySpec w;
  const HullGeometry g = Geometry(orc::testing::WigleyHull(w));
  ASSERT_EQ(g.bodies.size(), 1u);
  const Immersion im = ImmerseBody(g, 0, Waterplane::Level(0), {});
  const WigleyExact exact(w);
  EXPECT_LT(Rel(im.volume, exact.volume), 1e-3) << im.volume;
  EXPECT_LT(Rel(im.waterplane_area, exact.waterplane), 1e-3) << im.waterplane_area;
  EXPECT_LT(std::fabs(im.Centroid().x - exact.lcb) / w.length, 1e-3);
  EXPECT_LT(std::fabs(im.Lcf() - exact.lcf) / w.length, 1e-3);
  EXPECT_LT(Rel(im.Centroid().z, exact.vcb), 1e-3) << im.Centroid().z;
  EXPECT_NEAR(im.Centroid().y, 0.0, 1e-12);
  EXPECT_LT(Rel(im.max_area, exact.ams), 1e-3) << im.max_area;
  EXPECT_NEAR(im.x_forward, 0.0, 1e-9);
  EXPECT_NEAR(im.x_aft, w.length, 1e-9);
  EXPECT_NEAR(im.max_chord, w.beam, 1e-9);
  EXPECT_NEAR(im.max_depth, w.draft, 1e-9);
}

// Halving the station spacing must not make anything worse, and the
// integration must already be converged to the polygon error at 11 stations.
TEST(WigleyHull, IntegrationConvergesWithStationSpacingHalved) {
  const WigleyErrors coarse = WigleyAt(11), fine = WigleyAt(21), finer = WigleyAt(41);
  for (const WigleyErrors& e : {coarse, fine, finer}) {
    EXPECT_LT(e.volume, 1e-3);
    EXPECT_LT(e.waterplane, 1e-3);
    EXPECT_LT(e.lcb, 1e-3);
    EXPECT_LT(e.ams, 1e-3);
  }
  EXPECT_LE(finer.volume, coarse.volume + 1e-6);
  EXPECT_LE(finer.waterplane, coarse.waterplane + 1e-6);
}

// A sunk waterline between stations: the crossing node at the profile keeps
// the length right. The Wigley's profile is its keel line z = -T at every
// station, so raise the hull by tilting the plane: waterline from the bow's
// keel to the stern's sheer.
TEST(WigleyHull, WaterlineEndsFoundBetweenStations) {
  WigleySpec w;
  w.stations = 11;
  const HullGeometry g = Geometry(orc::testing::WigleyHull(w));
  // A plane 0.1 m below the keel at the bow rising to 0.4 above it aft:
  // the waterline starts where slope x - 0.1 = 0.
  Waterplane plane;
  plane.height_m = -w.draft - 0.1;
  plane.slope = 0.05;
  const Immersion im = ImmerseBody(g, 0, plane, {});
  EXPECT_NEAR(im.x_forward, 2.0, 1e-9);
  EXPECT_NEAR(im.x_aft, w.length, 1e-9);
}

TEST(WigleyHull, WettedAreaAgainstSurfaceIntegral) {
  WigleySpec w;
  const HullGeometry g = Geometry(orc::testing::WigleyHull(w));
  const double exact = orc::testing::WigleyWettedArea(w);
  const SurfaceMesh mesh(g, 0, 96);
  // Ruled surface between 41 stations and 96 points per girth: 0.2 %.
  EXPECT_LT(Rel(mesh.WettedArea(Waterplane::Level(0)), exact), 2e-3)
      << mesh.WettedArea(Waterplane::Level(0)) << " vs " << exact;
  WigleySpec coarse = w;
  coarse.stations = 21;
  const SurfaceMesh coarse_mesh(Geometry(orc::testing::WigleyHull(coarse)), 0, 96);
  EXPECT_LT(Rel(mesh.WettedArea(Waterplane::Level(0)), exact),
            Rel(coarse_mesh.WettedArea(Waterplane::Level(0)), exact));
}

// Sterns that close. A hull whose last station has zero breadth (a canoe
// stern, or a file ending in the stern profile) closes there: its waterline,
// volume, waterplane and LCF reach the last station. Only a last station
// with breadth is a transom. Tolerance 0.1 % of each quantity (of L for
// LCF): the sections are 41-point polygons and the area curve a cubic
// (pointed) or a quadratic (transom), which the quadrature and the end
// model integrate exactly; losing the last interval, as a hull cut off at
// the station before would, costs 0.5 % of the volume and 5 % of the length.
void ExpectTaperedExact(const TaperedSpec& t) {
  const HullGeometry g = Geometry(orc::testing::TaperedHull(t));
  ASSERT_EQ(g.bodies.size(), 1u) << "the stern was stripped as an appendage";
  EXPECT_EQ(g.StationsOf(0).back(), t.stations - 1);
  const Immersion im = ImmerseBody(g, 0, Waterplane::Level(0), {});
  const orc::testing::TaperedExact exact(t);
  EXPECT_NEAR(im.x_aft - im.x_forward, exact.lwl, 1e-9);
  EXPECT_LT(Rel(im.volume, exact.volume), 1e-3) << im.volume << " vs " << exact.volume;
  EXPECT_LT(Rel(im.waterplane_area, exact.waterplane), 1e-3)
      << im.waterplane_area << " vs " << exact.waterplane;
  EXPECT_LT(std::fabs(im.Lcf() - exact.lcf) / t.length, 1e-3) << im.Lcf() << " vs " << exact.lcf;
  EXPECT_LT(std::fabs(im.Centroid().x - exact.lcf) / t.length, 1e-3) << im.Centroid().x;
}

TEST(TaperedHull, APointedSternClosesAtItsLastStation) {
  TaperedSpec t;
  t.stern = TaperedSpec::Stern::kPointed;
  ExpectTaperedExact(t);
  t.stations = 11;  // wider spacing: the last interval is 10 % of L
  ExpectTaperedExact(t);
}

TEST(TaperedHull, ATransomSternEndsAtTheTransom) {
  TaperedSpec t;
  t.stern = TaperedSpec::Stern::kTransom;
  ExpectTaperedExact(t);
}

// The Wigley's stern is a line, with no code 13 to keep it in the canoe body.
TEST(WigleyHull, ClosesAtItsStern) {
  WigleySpec w;
  const HullGeometry g = Geometry(orc::testing::WigleyHull(w));
  ASSERT_EQ(g.bodies.size(), 1u);
  const Immersion im = ImmerseBody(g, 0, Waterplane::Level(0), {});
  EXPECT_NEAR(im.x_aft, w.length, 1e-9);
  EXPECT_LT(Rel(im.volume, WigleyExact(w).volume), 1e-3);
}

TEST(BoxHull, VolumeAndWaterplaneExact) {
  orc::testing::BoxSpec b;
  const HullGeometry g = Geometry(orc::testing::BoxHull(b));
  const Immersion im = ImmerseBody(g, 0, Waterplane::Level(0), {});
  EXPECT_NEAR(im.volume, b.length * b.beam * b.draft, 1e-9);
  EXPECT_NEAR(im.waterplane_area, b.length * b.beam, 1e-9);
  EXPECT_NEAR(im.Centroid().z, -0.5 * b.draft, 1e-9);
  const SurfaceMesh mesh(g, 0, 64);
  EXPECT_NEAR(mesh.WettedArea(Waterplane::Level(0)), b.length * (b.beam + 2 * b.draft), 1e-6);
}

TEST(BoxHull, HeeledVolumeIsConstantAboutTheCentreline) {
  // A wall-sided box heeled about the waterline's centre keeps its volume
  // while neither deck nor bilge leaves the water: tan(phi) < 2 T / B.
  orc::testing::BoxSpec b;
  const HullGeometry g = Geometry(orc::testing::BoxHull(b));
  Waterplane plane;
  plane.heel_rad = 0.3;
  const Immersion im = ImmerseBody(g, 0, plane, {});
  EXPECT_NEAR(im.volume, b.length * b.beam * b.draft, 1e-9);
  // Waterline chord B / cos(phi); the wedge moves the centre of buoyancy to
  // y = BM tan(phi), z = -T/2 + BM tan^2(phi) / 2 with BM = B^2 / (12 T).
  EXPECT_NEAR(im.max_chord, b.beam / std::cos(0.3), 1e-9);
  const double bm = b.beam * b.beam / (12 * b.draft), t = std::tan(0.3);
  EXPECT_NEAR(im.Centroid().y, bm * t, 1e-9);
  EXPECT_NEAR(im.Centroid().z, -0.5 * b.draft + 0.5 * bm * t * t, 1e-9);
}

}  // namespace
}  // namespace orc::hull
