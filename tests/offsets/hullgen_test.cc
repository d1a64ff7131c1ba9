#include "lib/offsets/hullgen.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/offsets/off_parser.h"
#include "lib/offsets/off_writer.h"

namespace orc::offsets {
namespace {

// Section area below Z = 0 of a station's offsets, both sides, by the
// trapezoidal rule along the measured points; poke-through markers split the
// section into its parts. Independent of hullgen's own integration.
double AreaBelowWaterline(const orc::v1::Station& s) {
  double area = 0;
  for (int i = 1; i < s.points_size(); ++i) {
    const auto& a = s.points(i - 1);
    const auto& b = s.points(i);
    if (IsPokeThroughCode(a.code()) || IsPokeThroughCode(b.code())) continue;
    double z0 = a.z_m(), z1 = b.z_m(), y0 = a.y_m(), y1 = b.y_m();
    if (z0 >= 0 && z1 >= 0) continue;
    if (z1 > 0) {  // clip the segment at the waterline
      y1 = y0 + (y1 - y0) * (0 - z0) / (z1 - z0);
      z1 = 0;
    }
    area += (z1 - z0) * (y0 + y1);
  }
  return area;
}

double DisplacementFromOffsets(const orc::v1::Hull& hull) {
  double volume = 0;
  for (int i = 1; i < hull.stations_size(); ++i) {
    volume += 0.5 *
              (AreaBelowWaterline(hull.stations(i - 1)) + AreaBelowWaterline(hull.stations(i))) *
              (hull.stations(i).x_m() - hull.stations(i - 1).x_m());
  }
  return volume * units::kSeaWaterDensity;
}

double MinZ(const orc::v1::Hull& hull) {
  double z = 0;
  for (const auto& s : hull.stations())
    for (const auto& p : s.points()) z = std::min(z, p.z_m());
  return z;
}

double MaxY(const orc::v1::Hull& hull) {
  double y = 0;
  for (const auto& s : hull.stations())
    for (const auto& p : s.points()) y = std::max(y, p.y_m());
  return y;
}

int CountCode(const orc::v1::Hull& hull, int code) {
  int n = 0;
  for (const auto& s : hull.stations())
    for (const auto& p : s.points()) n += p.code() == code;
  return n;
}

TEST(Hullgen, DefaultYachtIsValidAndMatchesItsDimensions) {
  HullgenOptions options;
  HullgenResult result = GenerateHull(options);
  // hullgen's own integration hits the target to the bisection tolerance.
  EXPECT_NEAR(result.displacement_kg, options.displacement_kg, 0.001 * options.displacement_kg);
  // An independent trapezoidal integration over the written stations (2.5-5 %
  // of LOA apart) differs by the discretization: 2 % bounds it here.
  std::vector<std::string> warnings;
  orc::v1::Hull hull = ParseOffsetFile(WriteOffsetFile(result.hull), "gen.off", &warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_NEAR(DisplacementFromOffsets(hull), options.displacement_kg,
              0.02 * options.displacement_kg);
  EXPECT_NEAR(MinZ(hull), -options.draft_m, 0.001);
  EXPECT_NEAR(2 * MaxY(hull), options.beam_m, 0.01 * options.beam_m);
  EXPECT_NEAR(hull.header().loa_m(), options.loa_m, 1e-9);
  EXPECT_NEAR(hull.stations(hull.stations_size() - 1).x_m(), options.loa_m, 1e-9);
  EXPECT_EQ(hull.stations(0).x_m(), 0.0);
  // Freeboards at the freeboard stations as reported.
  for (const auto& s : hull.stations()) {
    if (s.code() == orc::v1::STATION_CODE_FORWARD_FREEBOARD) {
      EXPECT_NEAR(s.points(s.sheer_index()).z_m(), result.freeboard_forward_m, 1e-5);
      EXPECT_NEAR(s.x_m(), 0.05 * options.loa_m, 1e-9);
    }
    if (s.code() == orc::v1::STATION_CODE_AFT_FREEBOARD) {
      EXPECT_NEAR(s.points(s.sheer_index()).z_m(), result.freeboard_aft_m, 1e-5);
    }
  }
  EXPECT_EQ(CountCode(hull, 1), hull.stations_size());  // one sheer per station
}

TEST(Hullgen, StationsFollowAppendixA) {
  HullgenOptions options;
  options.keel = KeelType::kNone;
  options.rudder = false;
  HullgenResult result = GenerateHull(options);
  // Without appendages: every 2.5 % of LOA to 15 %, then every 5 %: 7 + 17,
  // and one at each end of the DWL (0.715 m and 9.415 m from the stem) and
  // at the widest section (58 % of LOA).
  ASSERT_EQ(result.hull.stations_size(), 27);
  EXPECT_NEAR(result.hull.stations(7).x_m(), 0.15 * options.loa_m, 1e-9);
  EXPECT_NEAR(result.hull.stations(8).x_m(), 0.20 * options.loa_m, 1e-9);
  EXPECT_NEAR(result.hull.stations(3).x_m(), 0.715, 1e-9);
  const auto has = [&](double x) {
    return std::any_of(result.hull.stations().begin(), result.hull.stations().end(),
                       [&](const auto& s) { return std::fabs(s.x_m() - x) < 1e-9; });
  };
  EXPECT_TRUE(has(9.415));
  EXPECT_TRUE(has(5.8));
  // Appendages add stations at their vertices.
  EXPECT_GT(GenerateHull(HullgenOptions()).hull.stations_size(), 24);
}

TEST(Hullgen, IsDeterministic) {
  HullgenOptions options;
  options.keel = KeelType::kBulb;
  options.draft_m = 2.5;
  EXPECT_EQ(WriteOffsetFile(GenerateHull(options).hull),
            WriteOffsetFile(GenerateHull(options).hull));
}

TEST(Hullgen, BulbKeelHasPokeThroughsAroundTheFin) {
  HullgenOptions options;
  options.loa_m = 12;
  options.lwl_m = 10.8;
  options.beam_m = 3.7;
  options.canoe_draft_m = 0.42;
  options.displacement_kg = 5600;
  options.keel = KeelType::kBulb;
  options.draft_m = 2.5;
  orc::v1::Hull hull = GenerateHull(options).hull;
  EXPECT_NEAR(MinZ(hull), -2.5, 0.001);
  // Stations through the bulb ahead of and behind the fin show the gap
  // between bulb and hull as a poke-through.
  EXPECT_GE(CountCode(hull, 2), 2);
  for (const auto& s : hull.stations()) {
    for (int i = 0; i < s.points_size(); ++i) {
      if (s.points(i).code() != 2) continue;
      EXPECT_LT(s.points(i).y_m(), -0.3 * units::kFoot);
      ASSERT_GT(i, 0);
      ASSERT_LT(i + 1, s.points_size());
      EXPECT_LT(s.points(i - 1).z_m(), s.points(i).z_m());
      EXPECT_GT(s.points(i + 1).z_m(), s.points(i).z_m());
    }
  }
}

TEST(Hullgen, TwinRuddersGoInTheDoubleRudderLine) {
  HullgenOptions options;
  options.twin_rudders = true;
  HullgenResult result = GenerateHull(options);
  ASSERT_TRUE(result.hull.has_double_rudder());
  EXPECT_GT(result.hull.double_rudder().y_offset_m(), 0);
  EXPECT_NEAR(result.hull.double_rudder().angle_rad(), units::Radians(15), 1e-12);
  orc::v1::Hull back = ParseOffsetFile(WriteOffsetFile(result.hull), "gen.off", nullptr);
  EXPECT_NEAR(back.double_rudder().span_m(), result.hull.double_rudder().span_m(), 1e-9);
  // No centreline rudder: aft of the keel nothing reaches below the canoe body.
  for (const auto& s : result.hull.stations()) {
    if (s.x_m() > 0.7 * options.loa_m) {
      EXPECT_GT(s.points(0).z_m(), -options.canoe_draft_m);
    }
  }
}

TEST(Hullgen, ImperialOutputIsTheSameHull) {
  HullgenOptions options;
  options.imperial = true;
  orc::v1::Hull hull =
      ParseOffsetFile(WriteOffsetFile(GenerateHull(options).hull), "gen.off", nullptr);
  EXPECT_EQ(hull.header().units(), orc::v1::OFFSET_UNITS_FEET_HUNDREDTHS);
  // ft*100 with two decimals resolves 3e-6 m.
  EXPECT_NEAR(hull.header().loa_m(), options.loa_m, 1e-3);
  EXPECT_NEAR(MinZ(hull), -options.draft_m, 1e-3);
}

TEST(Hullgen, RejectsImpossibleYachts) {
  auto error = [](HullgenOptions o) {
    try {
      GenerateHull(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  HullgenOptions o;
  o.lwl_m = 11;
  EXPECT_NE(error(o).find("LWL 11 — expected between LOA/2 and LOA"), std::string::npos)
      << error(o);
  o = HullgenOptions();
  o.displacement_kg = 40000;
  EXPECT_NE(error(o).find("cannot be reached"), std::string::npos) << error(o);
  o = HullgenOptions();
  o.draft_m = 0.3;
  EXPECT_NE(error(o).find("draft 0.3"), std::string::npos) << error(o);
  o = HullgenOptions();
  o.class_name = "a,b";
  EXPECT_NE(error(o).find("comma"), std::string::npos) << error(o);
  o = HullgenOptions();
  o.keel_x_m = 9.5;
  EXPECT_NE(error(o).find("keel root leading edge"), std::string::npos) << error(o);
}

TEST(Hullgen, LengthsThatAreNotRoundNumbersWork) {
  // The last grid station was LOA x 40 / 40, an ulp beyond the hull.
  for (double loa :
       {14.7091, 14.71, 10 - 1e-6, 10 + 1e-7, 7.3333}) {  // odd, and either side of 10 m
    HullgenOptions o;
    o.loa_m = loa;
    o.lwl_m = 0.88 * loa;
    o.beam_m = 0.31 * loa;
    o.canoe_draft_m = 0.045 * loa;
    o.displacement_kg = 4600 * std::pow(loa / 10, 3);
    o.keel = KeelType::kBulb;
    o.draft_m = 0.19 * loa;
    const HullgenResult r = GenerateHull(o);
    EXPECT_EQ(r.hull.stations(r.hull.stations_size() - 1).x_m(), std::round(loa * 1e5) / 1e5)
        << loa;
  }
}

// A deterministic sweep over valid dimensions: hullgen builds every yacht
// whose displacement is in reach, or says why not; it never fails inside.
TEST(Hullgen, NeverFailsInsideOnValidDimensions) {
  uint32_t state = 12345;
  auto uniform = [&](double lo, double hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * (state >> 8) / double(1 << 24);
  };
  int built = 0;
  for (int i = 0; i < 40; ++i) {
    HullgenOptions o;
    o.loa_m = uniform(5, 30);
    o.lwl_m = o.loa_m * uniform(0.75, 1.0);
    o.beam_m = o.loa_m * uniform(0.2, 0.4);
    o.canoe_draft_m = o.beam_m * uniform(0.08, 0.2);
    o.freeboard_bow_m = 0.1 * o.loa_m;
    o.freeboard_stern_m = 0.07 * o.loa_m;
    o.keel = i % 3 == 0 ? KeelType::kFin : i % 3 == 1 ? KeelType::kBulb : KeelType::kStub;
    o.draft_m = o.canoe_draft_m + o.loa_m * uniform(0.06, 0.16);
    o.type = i % 2 ? std::optional<YachtType>(YachtType::kRacer) : std::nullopt;
    o.twin_rudders = i % 5 == 0;
    o.displacement_kg = 1025 * o.lwl_m * o.beam_m * o.canoe_draft_m * uniform(0.2, 0.35);
    if (i % 4 == 0) o.wetted_surface_m2 = o.lwl_m * o.beam_m * uniform(0.7, 1.0);
    if (!o.IsValid(nullptr)) continue;
    try {
      const HullgenResult r = GenerateHull(o);
      std::vector<std::string> warnings;
      ParseOffsetFile(WriteOffsetFile(r.hull), "sweep.off", &warnings);
      ++built;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot be reached"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(built, 20);
}

TEST(Hullgen, ReachesAWettedSurfaceTarget) {
  HullgenOptions o;
  const double free = GenerateHull(o).wetted_surface_m2;
  for (double target : {0.93 * free, 1.06 * free}) {
    o.wetted_surface_m2 = target;
    const HullgenResult r = GenerateHull(o);
    // Brent's method on the canoe draft, to 1e-5 of its range.
    EXPECT_NEAR(r.wetted_surface_m2, target, 1e-3 * target);
    EXPECT_NEAR(r.displacement_kg, o.displacement_kg, 1e-4 * o.displacement_kg);
    EXPECT_TRUE(r.target_note.empty()) << r.target_note;
    // Less wetted surface at the same displacement: a deeper, slacker body.
    EXPECT_EQ(r.canoe_draft_m > o.canoe_draft_m, target < free);
  }
  o.wetted_surface_m2 = 3 * free;  // out of reach: the nearest, and a note
  const HullgenResult far = GenerateHull(o);
  EXPECT_NE(far.target_note.find("out of reach"), std::string::npos);
  EXPECT_LT(far.wetted_surface_m2, 1.5 * free);
}

TEST(Hullgen, ReachesAPrismaticTarget) {
  HullgenOptions o;
  for (double cp : {0.50, 0.56}) {
    o.prismatic = cp;
    const HullgenResult r = GenerateHull(o);
    EXPECT_NEAR(r.prismatic, cp, 1e-3);
    EXPECT_NEAR(r.displacement_kg, o.displacement_kg, 1e-4 * o.displacement_kg);
  }
  o.prismatic = 0.5;
  o.wetted_surface_m2 = 30;
  EXPECT_THROW(GenerateHull(o), InputError);  // one target at a time
}

TEST(Hullgen, KeelAndRudderSizedForTheDraftAndType) {
  HullgenOptions o;
  o.keel = KeelType::kFin;
  o.draft_m = 2.0;
  o.type = YachtType::kCruiser;
  const HullgenOptions cruiser = o.Resolve();
  o.type = YachtType::kRacer;
  const HullgenOptions racer = o.Resolve();
  // Same span below the canoe body (1.55 m): the racer's fin is narrower.
  const double span = 2.0 - 0.45;
  const double cruiser_mean = 0.5 * (*cruiser.keel_root_chord_m + *cruiser.keel_tip_chord_m);
  const double racer_mean = 0.5 * (*racer.keel_root_chord_m + *racer.keel_tip_chord_m);
  EXPECT_NEAR(span / cruiser_mean, 1.3, 1e-9);
  EXPECT_NEAR(span / racer_mean, 2.6, 1e-9);
  EXPECT_GT(*racer.rudder_span_m, *cruiser.rudder_span_m);
  // A deeper draft, a longer root chord at the same aspect ratio.
  o.draft_m = 2.4;
  EXPECT_GT(*o.Resolve().keel_root_chord_m, *racer.keel_root_chord_m);
  EXPECT_NO_THROW(GenerateHull(o));
}

}  // namespace
}  // namespace orc::offsets
