// RunLpp end to end on analytic hulls: consistency, inputs, bad input.
#include "lib/lpp/lpp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/lpp/lpp_steps.h"
#include "lib/lpp/report.h"
#include "lib/rules/rules.h"
#include "tests/hull/analytic_hulls.h"
#include "tests/lpp/test_rules.h"
#include "tests/support/test_data.h"

namespace orc::lpp {
namespace {

using orc::testing::BoxSpec;

BoxSpec Yacht() {
  BoxSpec b;
  b.length = 10;
  b.beam = 3;
  b.depth = 1.6;
  b.draft = 0.4;
  b.keel_span = 1.6;
  b.keel_thickness = 0.08;
  b.bulb_radius = 0.25;
  b.rudder_span = 1.2;
  return b;
}

// A boat's worth of inputs: measured freeboards, an inclining test, crew,
// sails, a daggerboard.
LppInputs Measured() {
  LppInputs in;
  in.defaults = false;
  in.source = "test boat";
  in.freeboard_forward_m = 1.25;
  in.freeboard_aft_m = 1.15;
  in.inclining = {{150, 2.5, units::Radians(1.2)}, {150, -2.5, units::Radians(-1.2)}};
  in.declared_crew_kg = 600;
  in.mast_x_m = 3.5;
  in.sails.p_m = 13;
  in.sails.bas_m = 1.0;
  in.sails.mainsail_area_m2 = 35;
  in.sails.jib_area_m2 = 28;
  in.sails.spinnaker_area_m2 = 90;
  in.sails.ce_height_m = 6.0;
  DimensionedAppendageInput board;
  board.kind = orc::v1::APPENDAGE_KIND_DAGGERBOARD;
  board.name = "daggerboard";
  board.x_m = 3.0;
  board.span_m = 2.5;
  board.root_chord_m = 0.4;
  board.root_thickness_m = 0.04;
  in.appendages.push_back(board);
  return in;
}

LppResult Lpp(const orc::v1::Hull& hull, const LppInputs& in, const LppOptions& o = {}) {
  return RunLpp(hull, "boat.off", in, o, Rules());
}

TEST(RunLpp, MeasuredBoatIsConsistent) {
  const BoxSpec b = Yacht();
  const LppResult r = Lpp(orc::testing::BoxHull(b), Measured());
  const orc::v1::Lpp& l = r.lpp;
  // Measurement trim: the waterline lies the freeboards below the sheer.
  EXPECT_NEAR(l.inputs().freeboard_forward_m(), 1.25, 1e-9);
  EXPECT_NEAR(l.inputs().freeboard_aft_m(), 1.15, 1e-9);
  const auto& m = l.measurement_trim();
  EXPECT_NEAR(m.displacement_kg(), 1025 * m.volume_m3(), 1e-6);
  EXPECT_NEAR(m.volume_m3(), m.canoe_volume_m3() + m.appendage_volume_m3(), 1e-9);
  EXPECT_GT(m.appendage_volume_m3(), 0);
  // Inclining test: GM = 150 x 2.5 / (DSPL tan 1.2 deg).
  const double gm = 150 * 2.5 / (m.displacement_kg() * std::tan(units::Radians(1.2)));
  EXPECT_NEAR(l.inputs().inclining_gm_m(), gm, 1e-9);
  EXPECT_NEAR(l.stability().gm_measurement_m(), gm, 1e-9);
  EXPECT_NEAR(l.stability().vcg_measurement_m(), l.stability().km_m() - gm, 1e-9);
  // Sailing trim: the weights add up and the boat floats them at free trim.
  const auto& t = l.sailing_trim_weights();
  double mass = 0;
  for (const auto& w : t.weights()) mass += w.mass_kg();
  EXPECT_NEAR(t.displacement_kg(), mass, 1e-6);
  EXPECT_NEAR(l.sailing_trim().displacement_kg(), t.displacement_kg(), 1e-3);
  EXPECT_GT(t.sails().mainsail_kg(), 0);
  EXPECT_GT(t.sails().k1(), 0);
  const double lcb = l.sailing_trim().lcb_m(), vcb = l.sailing_trim().vcb_m();
  const double slope = l.sailing_trim().plane().slope();
  EXPECT_NEAR(lcb - t.lcg_m(), -slope * (vcb - t.vcg_m()), 1e-6);
  // RM at one degree from the sailing GM.
  const double weight = t.displacement_kg() * units::kGravity;
  EXPECT_NEAR(l.stability().rm1_nm(),
              weight * l.stability().gm_sailing_m() * std::sin(units::Radians(1)),
              0.002 * l.stability().rm1_nm());
  EXPECT_GT(l.stability().lps_rad(), units::Radians(90));
  EXPECT_EQ(l.stability().crew().crew_kg(), 600);
  // The keel, rudder and daggerboard, MHSD with the board down.
  ASSERT_EQ(l.appendages_size(), 2);
  EXPECT_EQ(l.appendages(0).kind(), orc::v1::APPENDAGE_KIND_KEEL);
  EXPECT_EQ(l.appendages(1).kind(), orc::v1::APPENDAGE_KIND_RUDDER);
  EXPECT_EQ(l.appendages(0).strips_size(), 5);
  ASSERT_EQ(l.dimensioned_appendages_size(), 1);
  EXPECT_NEAR(l.dimensioned_appendages(0).wetted_area_m2(), 2 * 2.5 * 0.4, 1e-9);
  EXPECT_GT(l.draft().mhsd_centreboard_m(), l.draft().mhsd_hull_keel_m());
  EXPECT_TRUE(l.draft().flag_bulb());
  EXPECT_NEAR(l.draft().rm4_m(), 0.43 * l.sailing_trim().tmax_m(), 1e-12);
  // Tables: the heel rows and the volume rows of the options.
  EXPECT_EQ(l.heel_table_size(), 13);
  EXPECT_EQ(l.heel_appendage_wetting_size(), 13);
  EXPECT_EQ(l.volume_table_size(), 11);
  EXPECT_NEAR(l.volume_table(0).volume_m3(), l.sailing_trim().volume_m3(), 1e-7);
  EXPECT_NEAR(l.volume_table(10).volume_m3(), 0.5 * m.volume_m3(), 1e-7);
  for (const auto& row : l.heel_table()) {
    EXPECT_NEAR(row.volume_m3(), l.sailing_trim().volume_m3(), 1e-7);
  }
  // Heeled, the daggerboard is still wet; the heel table's GZ is the curve's.
  EXPECT_GT(l.heel_appendage_wetting(6).immersed_wetted_area_m2(0), 0);
  EXPECT_NEAR(l.heel_table(4).gz_m(), l.stability().curve(10).gz_m(), 1e-6);  // 20 deg
  // The stripped appendages at every flotation: upright the keel's strips
  // are its own; the keel root lies on the box's bottom; the daggerboard's
  // root too, and upright its MHSD is the one of eq 4.26.
  const auto& s0 = l.sailing_trim().appendage_states(0);
  ASSERT_EQ(s0.strips_size(), 5);
  EXPECT_NEAR(s0.strips(2).volume_m3(), l.appendages(0).strips(2).volume_m3(), 1e-12);
  EXPECT_NEAR(s0.wetted_area_m2(), l.appendages(0).wetted_area_m2(), 1e-12);
  const auto& plane = l.sailing_trim().plane();
  const double x_keel = 0.5 * (l.appendages(0).x_forward_m() + l.appendages(0).x_aft_m());
  EXPECT_NEAR(l.heel_table(0).keel_root_depth_m(),
              plane.height_m() + plane.slope() * x_keel + b.draft, 1e-9);
  EXPECT_NEAR(l.heel_appendage_wetting(0).board_mhsd_m(0), l.draft().mhsd_centreboard_m(), 1e-6);
  EXPECT_GT(l.heel_appendage_wetting(0).root_depth_m(0), b.draft - 0.1);
  EXPECT_GT(l.heel_table(6).appendage_states(0).strips(4).mean_depth_m(), 0);
  EXPECT_TRUE(l.heel_volume_table().empty());  // no foils
  EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
}

TEST(RunLpp, FoilsGetTheHeelTableAtEveryVolume) {
  LppInputs in = Measured();
  DimensionedAppendageInput foil;
  foil.kind = orc::v1::APPENDAGE_KIND_FOIL;
  foil.name = "foil";
  foil.leading_edge = {{4.0, 0.4, -0.4, 0.3, 0.03}, {4.2, 1.8, -1.2, 0.25, 0.025}};
  in.appendages.push_back(foil);
  LppOptions o;
  o.heel_table_rad = {0, units::Radians(10), units::Radians(20)};
  o.volume_rows = 3;
  const LppResult r = Lpp(orc::testing::BoxHull(Yacht()), in, o);
  ASSERT_EQ(r.lpp.heel_volume_table_size(), 9);
  EXPECT_NEAR(r.lpp.heel_volume_table(3).volume_m3(), r.lpp.volume_table(1).volume_m3(), 1e-7);
  EXPECT_NEAR(r.lpp.heel_volume_table(5).plane().heel_rad(), units::Radians(20), 1e-12);
  const auto& f = r.lpp.dimensioned_appendages(1);
  // A straight ribbon: planform chord x length, power axis y: the projected
  // area is its horizontal projection, the span its y extent.
  const double len = std::hypot(1.4, 0.8);
  EXPECT_NEAR(f.planform_area_m2(), 0.275 * len, 1e-12);
  EXPECT_NEAR(f.horizontal_area_m2(), 0.275 * 1.4, 1e-12);
  EXPECT_NEAR(f.projected_area_m2(), 0.275 * 1.4, 1e-12);
  EXPECT_NEAR(f.projected_span_m(), 1.4, 1e-12);
}

TEST(RunLpp, SameInputsSameBytes) {
  const orc::v1::Hull hull = orc::testing::BoxHull(Yacht());
  const LppResult a = Lpp(hull, Measured()), b = Lpp(hull, Measured());
  EXPECT_EQ(orc::io::Serialize(a.lpp, orc::io::Format::kBinary),
            orc::io::Serialize(b.lpp, orc::io::Format::kBinary));
}

TEST(RunLpp, WritesAFiniteStageFileAndAReport) {
  LppResult r = Lpp(orc::testing::BoxHull(Yacht()), Measured());
  orc::io::ProvenanceBuilder(*orc::v1::Lpp::descriptor(), "lpp").StampInto(&r.lpp);
  const std::string path = orc::testing::TempDir("write") + "/lpp.pb";
  orc::io::WriteStage(path, r.lpp);  // refuses NaN and infinities
  const orc::v1::Lpp back = orc::io::ReadStage<orc::v1::Lpp>(path);
  EXPECT_EQ(back.heel_table_size(), 13);
  const std::string report = LppReport(back);
  for (const char* heading : {"HYDROSTATICS", "LENGTHS", "DRAFTS", "SAILING TRIM WEIGHTS",
                              "APPENDAGES", "STABILITY", "HEEL TABLE", "VOLUME TABLE"}) {
    EXPECT_NE(report.find(heading), std::string::npos) << heading;
  }
}

TEST(RunLpp, BareHullFloatsAtZeroWithAWarning) {
  const BoxSpec b = Yacht();
  LppInputs defaults;
  const LppResult r = Lpp(orc::testing::BoxHull(b), defaults);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("no boat file"), std::string::npos);
  EXPECT_EQ(r.lpp.inputs().vcg_source(), orc::v1::VALUE_SOURCE_DEFAULT);
  EXPECT_NEAR(r.lpp.measurement_trim().canoe_volume_m3(), b.length * b.beam * b.draft, 1e-9);
  // The default RM, and an LPS held at 103 deg at least: the boat's RM at
  // one degree is the default one, or more when the LPS limit raised it.
  const auto& st = r.lpp.stability();
  EXPECT_TRUE(st.has_default_rm());
  EXPECT_GE(st.lps_rad(), units::Radians(103) - 1e-3);
  EXPECT_GE(st.default_rm().rm1_limited_nm(), st.default_rm().rm1_nm() - 1e-9);
  EXPECT_NEAR(st.rm1_nm(), st.default_rm().rm1_limited_nm(), 0.002 * st.rm1_nm());
  if (!st.default_rm().lps_limited()) {
    EXPECT_NEAR(st.rm1_nm(), st.default_rm().rm1_nm(), 0.002 * st.rm1_nm());
  }
}

TEST(RunLpp, MovableBallastCurveIsAsymmetric) {
  LppInputs in = Measured();
  WaterBallastInput wb;
  wb.volume_m3 = 0.4;
  in.water_ballast.push_back(wb);
  const LppResult r = Lpp(orc::testing::BoxHull(Yacht()), in);
  const auto& mb = r.lpp.stability().movable_ballast();
  EXPECT_NEAR(mb.mass_kg(), 0.4 * 1025, 1e-9);
  // Defaults of 3.4.4: LCG 0.70 LOA, arm 0.9 crew arm.
  EXPECT_NEAR(mb.x_m(), 7.0, 1e-9);
  EXPECT_NEAR(mb.arm_m(), 0.9 * r.lpp.stability().crew().carm_m(), 1e-12);
  ASSERT_FALSE(mb.curve().empty());
  // To windward (positive heel) it rights more than to leeward.
  double up = 0, down = 0;
  for (const auto& p : mb.curve()) {
    if (std::fabs(units::Degrees(p.heel_rad()) - 20) < 1e-6) up = p.gz_m();
    if (std::fabs(units::Degrees(p.heel_rad()) + 20) < 1e-6) down = p.gz_m();
  }
  EXPECT_GT(up, 0);
  EXPECT_GT(up, -down);
}

// 3.4.4: the tank full makes the boat heavier by its water exactly (one
// side's 0.4 m^3 of sea water), sinks it (more volume, wetted surface and
// draft, at every heel of the table), and its righting moment with the
// water to windward exceeds the dry boat's at every heel to 40 degrees;
// the fresh-water curve (water on the centreline) only for fresh water.
TEST(RunLpp, WaterBallastTankFullIsHeavier) {
  LppInputs in = Measured();
  WaterBallastInput wb;
  wb.volume_m3 = 0.4;
  in.water_ballast.push_back(wb);
  const LppResult r = Lpp(orc::testing::BoxHull(Yacht()), in);
  const orc::v1::Stability& st = r.lpp.stability();
  const orc::v1::WaterBallastCondition& w = st.water_ballast();
  const double dry = r.lpp.sailing_trim_weights().displacement_kg();
  EXPECT_NEAR(w.water_kg(), 0.4 * 1025, 1e-9);
  EXPECT_NEAR(w.displacement_kg(), dry + 0.4 * 1025, 1e-6 * dry);
  // Free trim found to lpp's volume tolerance (1e-6 here is 4 g).
  EXPECT_NEAR(w.sailing_trim().displacement_kg(), w.displacement_kg(), 1e-5 * dry);
  EXPECT_GT(w.sailing_trim().wetted_area_canoe_m2(), r.lpp.sailing_trim().wetted_area_canoe_m2());
  EXPECT_GT(w.sailing_trim().tc_m(), r.lpp.sailing_trim().tc_m());
  ASSERT_EQ(w.heel_table_size(), r.lpp.heel_table_size());
  ASSERT_EQ(w.heel_appendage_wetting_size(), r.lpp.heel_appendage_wetting_size());
  for (int h = 0; h < w.heel_table_size(); ++h) {
    EXPECT_NEAR(w.heel_table(h).plane().heel_rad(), r.lpp.heel_table(h).plane().heel_rad(), 1e-12);
    EXPECT_GT(w.heel_table(h).volume_m3(), r.lpp.heel_table(h).volume_m3()) << h;
    EXPECT_GT(w.heel_table(h).wetted_area_canoe_m2(), r.lpp.heel_table(h).wetted_area_canoe_m2())
        << h;
  }
  ASSERT_EQ(w.curve_size(), st.curve_size());
  for (int i = 1; i < w.curve_size() && units::Degrees(w.curve(i).heel_rad()) <= 40; ++i) {
    EXPECT_GT(w.curve(i).righting_moment_nm(), st.curve(i).righting_moment_nm()) << i;
  }
  // The same loading as the ballasted curve of 4.4.1 on its windward side.
  for (const auto& b : st.movable_ballast().curve()) {
    if (std::fabs(units::Degrees(b.heel_rad()) - 20) < 1e-6) {
      EXPECT_NEAR(b.righting_moment_nm(), w.curve(10).righting_moment_nm(),
                  1e-9 * b.righting_moment_nm());
    }
  }
  // RMV of eq 4.32 at the heavier displacement: the same constant times
  // DSPL LSM1 bracket (the bracket moves with B / sqrt(AMS1)).
  const auto per = [](const orc::v1::Rmv& rmv, double dspl, double lsm1) {
    return rmv.coefficient_nm() / (dspl * lsm1 * rmv.bracket());
  };
  EXPECT_NEAR(per(w.rmv(), w.displacement_kg(), w.sailing_trim().lengths().lsm1_m()),
              per(st.rmv(), dry, r.lpp.sailing_trim().lengths().lsm1_m()), 1e-12);
  EXPECT_NE(w.rmv().coefficient_nm(), st.rmv().coefficient_nm());
  EXPECT_EQ(w.centreline_curve_size(), 0);

  in.water_ballast[0].fresh_water = true;
  const LppResult f = Lpp(orc::testing::BoxHull(Yacht()), in);
  const orc::v1::WaterBallastCondition& fw = f.lpp.stability().water_ballast();
  ASSERT_EQ(fw.centreline_curve_size(), fw.curve_size());
  // On the centreline the water rights less than to windward, but the
  // heavier boat rights at least as much as the dry one would with its
  // weight on the centreline at 0.5 freeboard aft (it sits higher than
  // the boat's centre of gravity, so not more than to windward).
  EXPECT_NEAR(fw.centreline_curve(0).righting_moment_nm(), 0, 1e-6 * dry * 9.81);
  for (int i = 1; i < fw.curve_size() && units::Degrees(fw.curve(i).heel_rad()) <= 40; ++i) {
    EXPECT_LT(fw.centreline_curve(i).righting_moment_nm(), fw.curve(i).righting_moment_nm()) << i;
  }
  // Nothing without tanks.
  EXPECT_FALSE(Lpp(orc::testing::BoxHull(Yacht()), Measured()).lpp.stability().has_water_ballast());
}

TEST(RunLpp, CantingKeelSwingsTheBulbToWindward) {
  LppInputs in = Measured();
  CantingKeelInput ck;
  ck.bulb_mass_kg = 800;
  ck.pivot_z_m = -0.4;
  ck.bulb_cg_z_m = -1.8;
  ck.max_cant_rad = units::Radians(40);
  in.canting_keel = ck;
  const LppResult r = Lpp(orc::testing::BoxHull(Yacht()), in);
  const auto& mb = r.lpp.stability().movable_ballast();
  EXPECT_NEAR(mb.arm_m(), 1.4 * std::sin(units::Radians(40)), 1e-12);
  // Upright, the keel canted to port already rights against a starboard
  // heel: positive GZ at 0 deg (it would heel the boat to port), and more
  // righting to windward than the centreline keel gives.
  for (const auto& p : mb.curve()) {
    if (std::fabs(p.heel_rad()) < 1e-9) {
      EXPECT_GT(p.gz_m(), 0);
    }
    if (std::fabs(units::Degrees(p.heel_rad()) - 20) < 1e-6) {
      EXPECT_GT(p.gz_m(), r.lpp.stability().curve(10).gz_m());
    }
  }
}

void ExpectInputError(const orc::v1::Hull& hull, const LppInputs& in, const std::string& words) {
  try {
    Lpp(hull, in);
    FAIL() << "expected an InputError with " << words;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(RunLpp, BadInputsAreInputErrorsNamingTheValue) {
  const orc::v1::Hull hull = orc::testing::BoxHull(Yacht());
  LppInputs in = Measured();
  in.freeboard_forward_m = in.freeboard_aft_m = 2.5;  // above the keel
  ExpectInputError(hull, in, "below the hull");
  in.freeboard_forward_m = 1.25;
  in.freeboard_aft_m = -0.2;
  ExpectInputError(hull, in, "-0.2");
  in.freeboard_aft_m = 0.05;  // the sheer aft would go under
  in.freeboard_forward_m = -0.0;
  ExpectInputError(hull, in, "under water");
  in = Measured();
  in.inclining = {{150, 2.5, units::Radians(-1.0)}};  // heel against the moment
  ExpectInputError(hull, in, "GM");
  in = Measured();
  in.measurement_water_density_kgm3 = 900;
  ExpectInputError(hull, in, "density");
  in = Measured();
  in.appendages[0].span_m = 0;
  ExpectInputError(hull, in, "daggerboard");
  // A hull whose every station is forced into the appendages.
  orc::v1::Hull stripped = hull;
  for (auto& s : *stripped.mutable_stations()) s.mutable_points(0)->set_code(14);
  ExpectInputError(stripped, Measured(), "no canoe body");
}

TEST(RunLpp, OptionsAreChecked) {
  LppOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  o.heel_table_rad = {0.1};
  EXPECT_FALSE(o.IsValid(&why));
  o = LppOptions();
  o.volume_rows = 1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("volume"), std::string::npos);
}

}  // namespace
}  // namespace orc::lpp

namespace orc::lpp {
namespace {

TEST(RunLpp, AKeelFairedIntoTheHullIsFlagged) {
  // Code 12 on every keel root keeps the fin in the canoe body.
  BoxSpec b = Yacht();
  b.bulb_radius = 0;
  orc::v1::Hull hull = orc::testing::BoxHull(b);
  for (auto& s : *hull.mutable_stations()) {
    for (auto& p : *s.mutable_points()) {
      if (std::fabs(p.z_m() + b.draft) < 1e-9 && p.y_m() < 0.1) p.set_code(12);
    }
  }
  const LppResult r = Lpp(hull, Measured());
  EXPECT_EQ(r.lpp.appendages_size(), 1);  // the rudder only
  bool flagged = false;
  for (const std::string& w : r.warnings)
    flagged = flagged || w.find("no keel was stripped") != std::string::npos;
  EXPECT_TRUE(flagged);
}

TEST(RunLpp, OddHullsGiveFiniteFilesOrInputErrors) {
  // Tiny, flat, deep and narrow boxes, floated and heeled through the whole
  // range: every field finite (WriteStage refuses anything else).
  for (auto [length, beam, depth, draft] :
       {std::tuple{2.0, 0.5, 0.4, 0.1}, std::tuple{30.0, 9.0, 1.0, 0.1},
        std::tuple{6.0, 0.6, 4.0, 1.5}}) {
    BoxSpec b;
    b.length = length;
    b.beam = beam;
    b.depth = depth;
    b.draft = draft;
    LppResult r = Lpp(orc::testing::BoxHull(b), LppInputs{});
    orc::io::ProvenanceBuilder(*orc::v1::Lpp::descriptor(), "lpp").StampInto(&r.lpp);
    orc::io::WriteStage(orc::testing::TempDir("odd") + "/lpp.pb", r.lpp);
    EXPECT_GT(r.lpp.stability().curve_size(), 80);
  }
}

// The first steps of RunLpp taken one by one: each fills its part of lpp.pb
// as RunLpp does, and the light ship's centre of gravity is the inclining
// test's, on the normal to the measurement waterplane through the centre of
// buoyancy (4.1).
TEST(LppSteps, MeasurementTrimAndLightShipAlone) {
  const orc::v1::Hull hull = orc::testing::BoxHull(Yacht());
  const LppInputs in = Measured();
  const LppResult whole = Lpp(hull, in);
  std::vector<std::string> warnings;
  const HullModel model = StrippedHull(hull, "boat.off", {}, Rules(), &warnings);
  orc::v1::Lpp out;
  const MeasurementTrim m =
      FloatMeasurementTrim(model, hull, "boat.off", in, Rules(), &out, &warnings);
  // RunLpp adds the appendages' states in a later step.
  orc::v1::Hydrostatics expected = whole.lpp.measurement_trim();
  expected.clear_appendage_states();
  EXPECT_EQ(out.measurement_trim().SerializeAsString(), expected.SerializeAsString());
  EXPECT_EQ(out.lsm0_m(), whole.lpp.lsm0_m());
  EXPECT_NEAR(m.freeboards.sheer_forward_z - m.plane.Offset(m.freeboards.x_forward), 1.25, 1e-9);
  const LightShipCg light = FindLightShipCg(model, m, in, &out);
  EXPECT_TRUE(light.inclined);
  const auto& mt = out.measurement_trim();
  // 1e-12: the same arithmetic as the test's formula.
  const double gm = 150 * 2.5 / (mt.displacement_kg() * std::tan(units::Radians(1.2)));
  EXPECT_NEAR(light.g.z, light.km_m - gm, 1e-12);
  EXPECT_NEAR(light.g.x, mt.lcb_m() + m.plane.slope * (mt.vcb_m() - light.g.z), 1e-12);
  EXPECT_EQ(light.g.z, whole.lpp.stability().vcg_measurement_m());
  EXPECT_EQ(out.inputs().SerializeAsString(), whole.lpp.inputs().SerializeAsString());
}

// The sailing-trim step floats the sailing displacement in sea water in
// free trim, at the weights it reports.
TEST(LppSteps, SailingTrimFloatsItsWeights) {
  const orc::v1::Hull hull = orc::testing::BoxHull(Yacht());
  const LppInputs in = Measured();
  std::vector<std::string> warnings;
  const HullModel model = StrippedHull(hull, "boat.off", {}, Rules(), &warnings);
  orc::v1::Lpp out;
  const MeasurementTrim m =
      FloatMeasurementTrim(model, hull, "boat.off", in, Rules(), &out, &warnings);
  LightShipCg light = FindLightShipCg(model, m, in, &out);
  const SailingTrim s = FloatSailingTrim(model, hull, m, in, Rules(), &light, &out);
  const double rho = Rules().trim().sea_water_density_kgm3();
  // 1e-9 relative: the free-trim solver's tolerance on the volume.
  EXPECT_NEAR(out.sailing_trim().volume_m3(), s.weights.displacement_kg() / rho,
              1e-9 * out.sailing_trim().volume_m3());
  EXPECT_EQ(s.x_mast_m, 3.5);
  EXPECT_EQ(s.sail_area_m2, 35 + 28);
  orc::v1::Hydrostatics expected = Lpp(hull, in).lpp.sailing_trim();
  expected.clear_appendage_states();
  EXPECT_EQ(out.sailing_trim().SerializeAsString(), expected.SerializeAsString());
}

}  // namespace
}  // namespace orc::lpp
