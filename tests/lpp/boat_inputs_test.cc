// The boat file to the LPP's inputs, on the sample fleet's boat files.
#include "lib/lpp/boat_inputs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/boat/boat_file.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/lpp/lpp.h"
#include "lib/offsets/off_parser.h"
#include "lib/rig/sail_inventory.h"
#include "lib/rules/rules.h"
#include "tests/support/test_data.h"

namespace orc::lpp {
namespace {

std::string Sample(const std::string& boat, const std::string& file) {
  return orc::testing::FixturePath("../../pipelines/sample-fleet/" + boat + "/" + file);
}

LppInputs InputsOf(const std::string& boat) {
  const auto& rules = orc::rules::DefaultRules().rules;
  const orc::boat::LoadedBoat b = orc::boat::ReadBoat(Sample(boat, "boat.txtpb"), rules);
  return InputsFromBoat(b.boat, orc::rig::InventoryAreasOf(b.boat, rules.rig()), boat, rules.lpp());
}

TEST(BoatInputs, CruiserRacerMeasurements) {
  const LppInputs in = InputsOf("cr10");
  EXPECT_FALSE(in.defaults);
  EXPECT_EQ(in.source, "cr10");
  EXPECT_NEAR(*in.freeboard_forward_m, 1.065, 1e-12);
  EXPECT_NEAR(*in.freeboard_aft_m, 0.840, 1e-12);
  EXPECT_NEAR(in.measurement_water_density_kgm3, 1025, 1e-12);
  ASSERT_EQ(in.inclining.size(), 4u);
  // Pendulum readings: tan(heel) = deflection / length.
  EXPECT_NEAR(in.inclining[0].heel_rad, std::atan(0.058 / 2.0), 1e-12);
  EXPECT_NEAR(in.inclining[0].weight_kg, 100, 1e-12);
  EXPECT_NEAR(in.inclining[0].shift_m, 2.5, 1e-12);
  EXPECT_NEAR(*in.mast_x_m, 0.10 + 3.90, 1e-12);  // SFJ + J
  EXPECT_NEAR(in.sails.p_m, 12.0, 1e-12);
  EXPECT_NEAR(in.sails.bas_m, 1.45, 1e-12);
  EXPECT_GT(in.sails.mainsail_area_m2, 0.5 * 12.0 * 4.1);      // P E / 2 and the roach
  EXPECT_GT(in.sails.jib_area_m2, in.sails.mainsail_area_m2);  // a genoa
  EXPECT_GT(in.sails.spinnaker_area_m2, 60);
  // Heeling arm of eq 4.33: 0.40 of each hoist above its foot.
  const double sa = in.sails.mainsail_area_m2 + in.sails.jib_area_m2;
  EXPECT_NEAR(
      in.sails.ce_height_m,
      (in.sails.mainsail_area_m2 * (1.45 + 0.4 * 12.0) + in.sails.jib_area_m2 * 0.4 * 13.0) / sa,
      1e-9);
  EXPECT_TRUE(in.appendages.empty());
  std::string why;
  EXPECT_TRUE(in.IsValid(&why)) << why;
}

TEST(BoatInputs, CantingKeelBilgeboardsAndWaterBallast) {
  const LppInputs in = InputsOf("ck15");
  ASSERT_EQ(in.appendages.size(), 1u);
  const DimensionedAppendageInput& b = in.appendages[0];
  EXPECT_EQ(b.kind, orc::v1::APPENDAGE_KIND_BILGEBOARD);
  EXPECT_NEAR(b.y_offset_m, 1.60, 1e-12);
  EXPECT_NEAR(b.angle_rad, units::Radians(10), 1e-12);
  EXPECT_NEAR(b.tip_chord_m, 0.38, 1e-12);
  EXPECT_TRUE(b.retractable);
  ASSERT_TRUE(in.canting_keel.has_value());
  EXPECT_NEAR(in.canting_keel->bulb_mass_kg, 3000, 1e-12);
  EXPECT_NEAR(in.canting_keel->fin_mass_kg, 450, 1e-12);
  EXPECT_NEAR(in.canting_keel->max_cant_rad, units::Radians(40), 1e-12);
  EXPECT_FALSE(in.canting_keel->pivot_z_m.has_value());  // lpp takes the keel's root
  ASSERT_EQ(in.water_ballast.size(), 1u);
  EXPECT_NEAR(in.water_ballast[0].volume_m3, 0.80, 1e-12);
  EXPECT_FALSE(in.water_ballast[0].arm_m.has_value());  // the defaults of 3.4.4
}

TEST(BoatInputs, CentreboardFromTheDxtData) {
  const LppInputs in = InputsOf("cb11");
  ASSERT_EQ(in.appendages.size(), 1u);
  const DimensionedAppendageInput& c = in.appendages[0];
  EXPECT_EQ(c.kind, orc::v1::APPENDAGE_KIND_CENTREBOARD);
  EXPECT_NEAR(c.span_m, 1.20, 1e-12);  // ECM
  EXPECT_NEAR(c.x_m, 4.60, 1e-12);
  EXPECT_NEAR(c.root_chord_m, 0.75, 1e-12);
  EXPECT_NEAR(c.mid_chord_m, 0.65, 1e-12);
  EXPECT_NEAR(c.tip_chord_m, 0.50, 1e-12);
}

TEST(BoatInputs, EverySampleBoatRunsThroughTheLpp) {
  for (const char* name : {"cb11", "ck15", "cr10", "maxi20", "rc12", "sb8"}) {
    std::vector<std::string> warnings;
    const std::string off = Sample(name, "boat.off");
    const orc::v1::Hull hull = orc::offsets::ParseOffsetFile(ReadFileBytes(off), off, &warnings);
    const LppResult r =
        RunLpp(hull, off, InputsOf(name), LppOptions{}, orc::rules::DefaultRules().rules.lpp());
    const auto& s = r.lpp.sailing_trim();
    // Every one floats, is stable, and comes through without warnings.
    EXPECT_GT(s.displacement_kg(), r.lpp.measurement_trim().displacement_kg()) << name;
    EXPECT_GT(r.lpp.stability().gm_sailing_m(), 0) << name;
    EXPECT_GT(r.lpp.stability().lps_rad(), units::Radians(90)) << name;
    EXPECT_GT(r.lpp.draft().mhsd_m(), 0) << name;
    EXPECT_GT(r.lpp.hull().hbi_m(), 0) << name;
    for (const std::string& w : r.warnings) ADD_FAILURE() << name << ": " << w;
  }
}

}  // namespace
}  // namespace orc::lpp
