#include "lib/hull/sections.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/hull/immersion.h"
#include "lib/hull/surface.h"
#include "lib/rules/rules.h"
#include "tests/hull/analytic_hulls.h"
#include "tests/hull/test_rules.h"

namespace orc::hull {
namespace {

using orc::testing::BoxSpec;

HullGeometry Build(const orc::v1::Hull& hull, std::vector<std::string>* warnings = nullptr) {
  std::vector<std::string> local;
  return BuildGeometry(hull, Stripping(), "test.off", warnings ? warnings : &local);
}

int BodyOf(const HullGeometry& g, BodyKind kind) {
  for (size_t b = 0; b < g.bodies.size(); ++b) {
    if (g.bodies[b].kind == kind) return int(b);
  }
  return -1;
}

BoxSpec Appended() {
  BoxSpec b;
  b.keel_span = 1.5;
  b.rudder_span = 1.0;
  return b;
}

TEST(Stripping, FinKeelAndRudderLeaveTheBoxAsCanoeBody) {
  const BoxSpec b = Appended();
  const HullGeometry g = Build(orc::testing::BoxHull(b));
  ASSERT_EQ(g.bodies.size(), 3u);
  EXPECT_EQ(g.Count(BodyKind::kKeel), 1);
  EXPECT_EQ(g.Count(BodyKind::kRudder), 1);
  // The canoe body is the box: the keel was clipped at its root (a left
  // turn) and the rudder below its poke-through.
  const Immersion canoe = ImmerseBody(g, 0, Waterplane::Level(0), {});
  EXPECT_NEAR(canoe.volume, b.length * b.beam * b.draft, 1e-9);
  EXPECT_NEAR(canoe.max_depth, b.draft, 1e-9);
  // Keel: span x parabolic thickness integrated over the chord, 2/3 t c s.
  const Immersion keel = ImmerseBody(g, BodyOf(g, BodyKind::kKeel), Waterplane::Level(0), {});
  EXPECT_NEAR(keel.volume, 2.0 / 3.0 * b.keel_thickness * (b.keel_x1 - b.keel_x0) * b.keel_span,
              1e-9);
  EXPECT_NEAR(keel.max_depth, b.draft + b.keel_span, 1e-9);
  const Immersion rudder = ImmerseBody(g, BodyOf(g, BodyKind::kRudder), Waterplane::Level(0), {});
  EXPECT_NEAR(rudder.volume, b.rudder_thickness * b.rudder_span * (b.rudder_x1 - b.rudder_x0),
              1e-9);
}

// The naming step alone: the aftmost body centred in the aft
// rudder_zone_aft_fraction of the canoe body is the rudder; with no zone
// there is no rudder, and the body behind the keel is a skeg.
TEST(Stripping, NamingTakesTheRudderFromTheAftZone) {
  HullGeometry g = Build(orc::testing::BoxHull(Appended()));
  const int keel = BodyOf(g, BodyKind::kKeel), rudder = BodyOf(g, BodyKind::kRudder);
  ASSERT_GT(keel, 0);
  ASSERT_GT(rudder, 0);
  orc::v1::StrippingRules rules = Stripping();
  rules.set_rudder_zone_aft_fraction(0);
  NameStrippedBodies(rules, &g);
  EXPECT_EQ(g.Count(BodyKind::kRudder), 0);
  EXPECT_EQ(g.bodies[size_t(keel)].name, "keel");
  EXPECT_EQ(g.bodies[size_t(rudder)].name, "skeg 1");
  NameStrippedBodies(Stripping(), &g);
  EXPECT_EQ(g.bodies[size_t(rudder)].kind, BodyKind::kRudder);
  EXPECT_EQ(g.bodies[size_t(rudder)].name, "rudder");
}

TEST(Stripping, AppendageRootsAndWettedAreas) {
  const BoxSpec b = Appended();
  const HullGeometry g = Build(orc::testing::BoxHull(b));
  const int keel = BodyOf(g, BodyKind::kKeel), rudder = BodyOf(g, BodyKind::kRudder);
  for (int i : g.StationsOf(keel)) {
    for (const Piece& p : g.stations[size_t(i)].pieces) {
      if (p.body == keel) {
        EXPECT_NEAR(p.root_z, -b.draft, 1e-12);
      }
    }
    EXPECT_TRUE(g.stations[size_t(i)].clipped_at_point);
  }
  // A rudder separated by a plain poke-through reaches up to the hull.
  for (int i : g.StationsOf(rudder)) {
    for (const Piece& p : g.stations[size_t(i)].pieces) {
      if (p.body == rudder) {
        EXPECT_NEAR(p.root_z, -b.draft, 1e-12);
      }
    }
  }
  // The rudder's sides, tip and top (measured up to the centreline below
  // the gap): 2 span chord + 2 chord thickness.
  const SurfaceMesh mesh(g, rudder, 32);
  const double chord = b.rudder_x1 - b.rudder_x0;
  EXPECT_NEAR(mesh.WettedArea(Waterplane::Level(0)),
              2 * b.rudder_span * chord + 2 * b.rudder_thickness * chord, 1e-9);
  // The canoe body keeps the keel's footprint as fair bottom.
  const SurfaceMesh canoe(g, 0, 64);
  EXPECT_NEAR(canoe.WettedArea(Waterplane::Level(0)), b.length * (b.beam + 2 * b.draft), 1e-6);
}

orc::v1::Hull WithCode(orc::v1::Hull hull, int station, int point, int code) {
  hull.mutable_stations(station)->mutable_points(point)->set_code(code);
  return hull;
}

int KeelStation(const orc::v1::Hull& hull, const BoxSpec& b) {
  for (int i = 0; i < hull.stations_size(); ++i) {
    const double x = hull.stations(i).x_m();
    if (x > b.keel_x0 + 0.3 && x < b.keel_x1 - 0.3) return i;
  }
  return -1;
}

TEST(Stripping, Code12KeepsALeftTurnAndCode16ForcesAClip) {
  BoxSpec b = Appended();
  const orc::v1::Hull hull = orc::testing::BoxHull(b);
  const int s = KeelStation(hull, b);
  // The root is the point after the tip and the keel_points fin points.
  const int root = b.keel_points;
  const HullGeometry kept = Build(WithCode(hull, s, root, 12));
  size_t station = 0;
  for (size_t i = 0; i < kept.stations.size(); ++i) {
    if (std::fabs(kept.stations[i].x - hull.stations(s).x_m()) < 1e-9) station = i;
  }
  EXPECT_FALSE(kept.stations[station].clipped_at_point);
  ASSERT_EQ(kept.stations[station].pieces.size(), 1u);
  EXPECT_EQ(kept.stations[station].pieces[0].body, 0);

  // Code 16 on a side point of the box clips the section there.
  const HullGeometry forced = Build(WithCode(hull, 2, b.bottom_points + 3, 16));
  EXPECT_TRUE(forced.stations[2].clipped_at_point);
  EXPECT_EQ(forced.stations[2].pieces.size(), 2u);
}

TEST(Stripping, NarrowStationsAndCodes13To15) {
  BoxSpec b = Appended();
  orc::v1::Hull hull = orc::testing::BoxHull(b);
  // A rudder-only station aft of the box, narrower than 3 % of BMAX.
  orc::v1::Station* tail = hull.add_stations();
  tail->set_x_m(b.length + 0.1);
  tail->set_side(orc::v1::STATION_SIDE_BOTH);
  for (auto [y, z] : {std::pair{0.0, -1.0}, {0.02, -1.0}, {0.02, 0.2}, {0.0, 0.2}}) {
    auto* p = tail->add_points();
    p->set_y_m(y);
    p->set_z_m(z);
  }
  tail->set_sheer_index(3);
  hull.mutable_header()->set_nst(hull.stations_size());
  const int last = hull.stations_size() - 1;

  HullGeometry g = Build(hull);
  EXPECT_TRUE(g.stations.back().clipped_whole);
  EXPECT_NE(g.stations.back().pieces[0].body, 0);
  g = Build(WithCode(hull, last, 1, 13));  // prevent the narrow clip
  EXPECT_FALSE(g.stations.back().clipped_whole);
  EXPECT_EQ(g.stations.back().pieces[0].body, 0);
  g = Build(WithCode(hull, 5, 2, 14));  // force a whole wide station
  EXPECT_TRUE(g.stations[5].clipped_whole);
  EXPECT_EQ(g.StationsOf(0).size(), g.stations.size() - 2);
  const int keel_station = KeelStation(hull, b);
  g = Build(WithCode(hull, keel_station, 0, 15));  // keep the keel station whole
  EXPECT_TRUE(g.stations[size_t(keel_station)].never_clipped);
  EXPECT_EQ(g.stations[size_t(keel_station)].pieces.size(), 1u);
  EXPECT_EQ(g.stations[size_t(keel_station)].pieces[0].body, 0);
}

TEST(Stripping, SeveredAppendageRootIsBelowTheGap) {
  BoxSpec b = Appended();
  orc::v1::Hull hull = orc::testing::BoxHull(b);
  for (auto& s : *hull.mutable_stations()) {
    for (auto& p : *s.mutable_points()) {
      if (p.code() == 2) p.set_code(11);
    }
  }
  const HullGeometry g = Build(hull);
  const int rudder = BodyOf(g, BodyKind::kRudder);
  ASSERT_GE(rudder, 0);
  for (int i : g.StationsOf(rudder)) {
    for (const Piece& p : g.stations[size_t(i)].pieces) {
      if (p.body == rudder) {
        EXPECT_NEAR(p.root_z, -b.draft - b.rudder_gap, 1e-12);
      }
    }
  }
}

TEST(Stripping, PortAndStarboardStationsPairUp) {
  BoxSpec b;
  orc::v1::Hull hull = orc::testing::BoxHull(b);
  // Measure station 4 on both sides, the port side 10 cm narrower.
  orc::v1::Station port = hull.stations(4);
  port.set_side(orc::v1::STATION_SIDE_PORT);
  for (auto& p : *port.mutable_points()) {
    if (p.y_m() > 1.0) p.set_y_m(p.y_m() - 0.1);
  }
  hull.mutable_stations(4)->set_side(orc::v1::STATION_SIDE_STARBOARD);
  auto* stations = hull.mutable_stations();
  stations->Add(std::move(port));
  for (int i = stations->size() - 1; i > 5; --i) stations->SwapElements(i, i - 1);
  hull.mutable_header()->set_nst(hull.stations_size());
  const HullGeometry g = Build(hull);
  ASSERT_EQ(g.stations.size(), size_t(b.stations));
  EXPECT_TRUE(g.stations[4].paired);
  EXPECT_NEAR(g.stations[4].sheer_port.y, -(0.5 * b.beam - 0.1), 1e-12);
  EXPECT_NEAR(g.stations[4].sheer_starboard.y, 0.5 * b.beam, 1e-12);
  EXPECT_NEAR(g.bmax_m, b.beam, 1e-12);
  // Its section is 0.1 m narrower on one side.
  const SectionMoments m =
      ImmersedMoments(g.stations[4].pieces[0].contour,
                      SectionFrame(Waterplane::Level(0), g.stations[4].x), false, 0);
  EXPECT_NEAR(m.area, (b.beam - 0.1) * b.draft, 1e-9);
}

}  // namespace
}  // namespace orc::hull
