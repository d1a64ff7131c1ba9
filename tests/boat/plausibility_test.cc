#include "lib/boat/plausibility.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lib/boat/boat_file.h"
#include "lib/core/text.h"
#include "lib/rules/rules.h"
#include "tests/boat/test_rules.h"
#include "tests/support/test_data.h"

namespace orc::boat {
namespace {

orc::v1::Boat SampleBoat(const std::string& name) {
  return ReadBoat(orc::testing::FixturePath("../../pipelines/sample-fleet/" + name + "/boat.txtpb"),
                  Rules())
      .boat;
}

// LOA from the boat's hullgen.args ("--loa 12 ...").
double SampleLoa(const std::string& name) {
  const std::string args = ReadFileBytes(
      orc::testing::FixturePath("../../pipelines/sample-fleet/" + name + "/hullgen.args"));
  const auto fields = SplitBlanks(args);
  for (size_t i = 0; i + 1 < fields.size(); ++i) {
    if (fields[i] == "--loa") return ParseNumber(fields[i + 1]).value_or(0);
  }
  return 0;
}

std::string Joined(const std::vector<std::string>& warnings) {
  std::string out;
  for (const auto& w : warnings) out += w + "\n";
  return out;
}

// rc12's hull as lpp measures it (light ship 6645 kg, LSM0 about 10.5 m).
HullFacts Rc12Hull() {
  HullFacts h;
  h.loa_m = 12;
  h.bmax_m = 3.7;
  h.lsm0_m = 10.5;
  h.light_displacement_kg = 6645;
  h.default_crew_kg = 25.8 * std::pow(10.5, 1.4262);  // eq 4.1
  h.crew_count = 720 / 89.0;
  h.gm_m = 2.3;
  h.g_depth_m = 0.35;
  h.tmax_m = 2.5;
  h.g_below_sheer_m = 1.2;
  h.lps_rad = 2.1;
  return h;
}

class SampleFleet : public ::testing::TestWithParam<std::string> {};

// Every sample boat is a plausible yacht: no warning.
TEST_P(SampleFleet, RaisesNoWarning) {
  const orc::v1::Boat boat = SampleBoat(GetParam());
  EXPECT_EQ(Joined(RigPlausibility(boat, SampleLoa(GetParam()), nullptr, "boat.txtpb")), "");
}

INSTANTIATE_TEST_SUITE_P(Boats, SampleFleet,
                         ::testing::Values("cb11", "ck15", "cr10", "maxi20", "rc12", "sb8"));

TEST(RigPlausibility, TheExampleBoatRaisesNoWarning) {
  const orc::v1::Boat boat =
      ReadBoat(orc::testing::FixturePath("../../pipelines/example-boat.txtpb"), Rules()).boat;
  EXPECT_EQ(Joined(RigPlausibility(boat, 0, nullptr, "example-boat.txtpb")), "");
}

TEST(RigPlausibility, PFarAboveIgIsFlagged) {
  // The case: P of 79 m on an IG of 15 m (a 301 m2 mainsail).
  orc::v1::Boat boat = SampleBoat("rc12");
  boat.mutable_rig()->set_p_m(79);
  const std::string w = Joined(RigPlausibility(boat, 12, nullptr, "rc12/boat.txtpb"));
  EXPECT_NE(
      w.find("rc12/boat.txtpb: rig.p_m: P 79 m is 5.2 IG (15.2 m), more than a yacht's 0.6 to 1.7"),
      std::string::npos)
      << w;
  EXPECT_NE(w.find("(P + BAS) is"), std::string::npos) << w;  // and the mast against LOA
}

TEST(RigPlausibility, SwappedOrSlippedMeasuresAreFlagged) {
  orc::v1::Boat boat = SampleBoat("rc12");
  boat.mutable_rig()->set_e_m(boat.rig().e_m() * 10);  // a slipped decimal point
  EXPECT_NE(Joined(RigPlausibility(boat, 12, nullptr, "b")).find("rig.e_m: E 56 m is 13.02 J"),
            std::string::npos)
      << Joined(RigPlausibility(boat, 12, nullptr, "b"));
  boat = SampleBoat("rc12");
  boat.mutable_rig()->set_isp_m(boat.rig().ig_m() * 2);
  EXPECT_NE(Joined(RigPlausibility(boat, 12, nullptr, "b")).find("rig.isp_m"), std::string::npos);
  boat = SampleBoat("rc12");
  boat.mutable_sails()->mutable_headsails(0)->set_hlp_m(boat.rig().j_m() * 2);
  EXPECT_NE(Joined(RigPlausibility(boat, 12, nullptr, "b")).find("more than a 180 % genoa"),
            std::string::npos);
  boat = SampleBoat("rc12");
  auto* main = boat.mutable_sails()->mutable_mainsails(0);
  main->set_mqw_m(0.3 * boat.rig().e_m());  // a girth of another sail
  EXPECT_NE(Joined(RigPlausibility(boat, 12, nullptr, "b")).find("sails.mainsails[0].mqw_m"),
            std::string::npos)
      << Joined(RigPlausibility(boat, 12, nullptr, "b"));
}

// The rated areas (riganal's) against the triangles of P, E, IG, J, ISP:
// rc12's as riganal rates them pass, a mainsail area typed ten times too
// large does not.
TEST(RigPlausibility, RatedAreasAgainstTheirTriangles) {
  const orc::v1::Boat boat = SampleBoat("rc12");
  orc::v1::RatedAreas areas;
  areas.set_main_m2(65.5);
  areas.set_jib_m2(32.9);
  areas.set_asymmetric_m2(130.4);
  areas.set_flying_headsail_m2(76.1);
  EXPECT_EQ(Joined(RigPlausibility(boat, 12, &areas, "b")), "");
  areas.set_main_m2(655);
  const std::string w = Joined(RigPlausibility(boat, 12, &areas, "b"));
  EXPECT_NE(
      w.find("b: sails.mainsails: the rated mainsail area 655 m2 is 14.71 times 0.5 P E (44.5 m2)"),
      std::string::npos)
      << w;
}

TEST(HullPlausibility, APlausibleBoatPasses) {
  const orc::v1::Boat boat = SampleBoat("rc12");
  EXPECT_EQ(Joined(HullPlausibility(boat, Rc12Hull(), "b")), "");
}

TEST(HullPlausibility, ACrewOfFiftySixPersonsIsFlagged) {
  // The case: 4,999 kg of crew on a 6,645 kg boat, "56.17 persons".
  orc::v1::Boat boat = SampleBoat("rc12");
  boat.mutable_crew()->set_crew_weight_kg(4999);
  HullFacts hull = Rc12Hull();
  hull.crew_count = 4999 / 89.0;
  const std::string w = Joined(HullPlausibility(boat, hull, "rc12/boat.txtpb"));
  EXPECT_NE(
      w.find("rc12/boat.txtpb: crew.crew_weight_kg: a declared crew of 4999 kg (56.17 persons) "
             "is 75 % of the light displacement (6645 kg)"),
      std::string::npos)
      << w;
}

TEST(HullPlausibility, StabilityAgainstTheHullIsChecked) {
  const orc::v1::Boat boat = SampleBoat("rc12");
  HullFacts deep = Rc12Hull();
  deep.g_depth_m = 1.8;  // rc12's old inclining test: G at 72 % of the draft
  EXPECT_NE(Joined(HullPlausibility(boat, deep, "b")).find("72 % of the draft"), std::string::npos)
      << Joined(HullPlausibility(boat, deep, "b"));
  HullFacts high = Rc12Hull();
  high.g_below_sheer_m = -0.2;
  EXPECT_NE(Joined(HullPlausibility(boat, high, "b")).find("above the lowest sheer"),
            std::string::npos);
  HullFacts stiff = Rc12Hull();
  stiff.gm_m = 3.8;
  EXPECT_NE(Joined(HullPlausibility(boat, stiff, "b")).find("GM 3.8 m is more than the beam"),
            std::string::npos);
  HullFacts tender = Rc12Hull();
  tender.lps_rad = 1.2;
  EXPECT_NE(
      Joined(HullPlausibility(boat, tender, "b")).find("limit of positive stability is 68.8 deg"),
      std::string::npos);
  HullFacts sunk = Rc12Hull();
  sunk.light_displacement_kg = 40000;  // freeboards of another boat
  EXPECT_NE(
      Joined(HullPlausibility(boat, sunk, "b")).find("b: afloat: the freeboards float the hull"),
      std::string::npos);
}

TEST(HullPlausibility, InclingReadingsThatDisagreeAreFlagged) {
  orc::v1::Boat boat = SampleBoat("rc12");
  boat.mutable_afloat()->mutable_inclining()->mutable_readings(0)->set_heel_deg(3.0);
  const std::string w = Joined(HullPlausibility(boat, Rc12Hull(), "b"));
  EXPECT_NE(w.find("afloat.inclining.readings: the readings give"), std::string::npos) << w;
}

}  // namespace
}  // namespace orc::boat
