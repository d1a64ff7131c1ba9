#include "lib/fleet/variation.h"

#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/boat/defaults.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/lpp/boat_inputs.h"
#include "lib/lpp/lpp.h"
#include "lib/offsets/off_parser.h"
#include "lib/rig/sail_inventory.h"
#include "lib/rules/rules.h"
#include "tests/support/sample_stages.h"

namespace orc::fleet {
namespace {

std::string SampleDir(const std::string& name) {
  return std::string(ORC_SOURCE_DIR) + "/pipelines/sample-fleet/" + name + "/";
}

BaseBoat Base(const std::string& name) {
  BaseBoat b;
  const std::string dir = SampleDir(name);
  EXPECT_TRUE(
      google::protobuf::TextFormat::ParseFromString(ReadFileBytes(dir + "boat.txtpb"), &b.raw));
  b.defaulted = testing::SampleBoatStages(name).boat;
  b.off_bytes = ReadFileBytes(dir + "boat.off");
  b.off_name = dir + "boat.off";
  b.lpp = testing::SampleBoatStages(name).lpp;
  return b;
}

// lpp on a variant's files, as the lpp stage runs it.
orc::v1::Lpp LppOf(const Variant& v) {
  const auto& rules = rules::DefaultRules().rules;
  std::vector<std::string> warnings;
  const orc::v1::Hull hull = offsets::ParseOffsetFile(v.off_bytes, "variant/boat.off", &warnings);
  orc::v1::Boat boat = v.boat;
  boat::ApplyBoatDefaults(rules.rig(), &boat);
  const lpp::LppInputs in =
      lpp::InputsFromBoat(boat, rig::InventoryAreasOf(boat, rules.rig()), "variant", rules.lpp());
  return lpp::RunLpp(hull, "variant/boat.off", in, lpp::LppOptions{}, rules.lpp()).lpp;
}

TEST(Variation, ParsesUnitsAndPercent) {
  VariationSpec s = ParseVariation("P=0.1");
  EXPECT_EQ(s.field, "P");
  EXPECT_DOUBLE_EQ(s.delta, 0.1);
  EXPECT_FALSE(s.percent);
  s = ParseVariation(" crew = +20 ");
  EXPECT_EQ(s.field, "crew");
  EXPECT_DOUBLE_EQ(s.delta, 20);
  s = ParseVariation("e=-2%");
  EXPECT_TRUE(s.percent);
  EXPECT_DOUBLE_EQ(s.delta, -2);
  EXPECT_EQ(DefaultVariations().size(), 9u);
}

TEST(Variation, RefusesWhatIsNotAChange) {
  for (const char* bad : {"P", "P=", "P=abc", "P=0", "P=0%", "Q=0.1", "=0.1", "P=nan"}) {
    try {
      ParseVariation(bad);
      FAIL() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
    }
  }
  const BaseBoat base = Base("sb8");
  EXPECT_THROW(MakeVariant(ParseVariation("P=-100%"), base), InputError);
  EXPECT_THROW(MakeVariant(ParseVariation("draft=-2"), base),
               InputError);  // more than half the keel
  EXPECT_THROW(MakeVariant(ParseVariation("SPL=0.1"), base),
               InputError);  // no pole on an asymmetric-only boat
}

TEST(Variation, RigAndSailsChangeOnlyWhatIsAsked) {
  const BaseBoat base = Base("sb8");
  const Variant p = MakeVariant(ParseVariation("P=2%"), base);
  EXPECT_EQ(p.measurement, "P");
  EXPECT_DOUBLE_EQ(p.base_value, 9.30);
  EXPECT_NEAR(p.delta, 0.186, 1e-12);
  EXPECT_NEAR(p.boat.rig().p_m(), 9.486, 1e-12);
  orc::v1::Boat same = p.boat;
  same.mutable_rig()->set_p_m(base.raw.rig().p_m());
  EXPECT_EQ(same.SerializeAsString(), base.raw.SerializeAsString());
  EXPECT_EQ(p.off_bytes, base.off_bytes);

  // Every girth of the mainsail in proportion to MHW.
  const Variant g = MakeVariant(ParseVariation("main-girths=0.1"), base);
  EXPECT_DOUBLE_EQ(g.base_value, 2.70);
  const double k = 2.80 / 2.70;
  const orc::v1::Mainsail& m = g.boat.sails().mainsails(0);
  EXPECT_NEAR(m.mhw_m(), 2.80, 1e-12);
  EXPECT_NEAR(m.mqw_m(), 3.20 * k, 1e-12);
  EXPECT_NEAR(m.mhb_m(), 0.60 * k, 1e-12);
  EXPECT_DOUBLE_EQ(g.boat.sails().headsails(0).hhw_m(), base.raw.sails().headsails(0).hhw_m());

  // sb8 declares no crew weight: the default crew of lpp is the base.
  const Variant c = MakeVariant(ParseVariation("crew=+20"), base);
  EXPECT_FALSE(base.raw.crew().has_crew_weight_kg());
  EXPECT_DOUBLE_EQ(c.base_value, base.lpp.sailing_trim_weights().crew_default_kg());
  EXPECT_DOUBLE_EQ(c.boat.crew().crew_weight_kg(), c.base_value + 20);
}

// More displacement: lpp finds the boat heavier by what was asked, within
// the parallel-sinkage estimate (2 %: the waterplane grows as it sinks), and
// with the same GM from the adjusted inclining readings (0.5 %).
TEST(Variation, DisplacementThroughFreeboardsAndInclining) {
  const BaseBoat base = Base("sb8");
  const Variant v = MakeVariant(ParseVariation("displacement=50"), base);
  EXPECT_LT(v.boat.afloat().ffm_m(), base.raw.afloat().ffm_m());
  EXPECT_NEAR(base.raw.afloat().ffm_m() - v.boat.afloat().ffm_m(),
              base.raw.afloat().fam_m() - v.boat.afloat().fam_m(), 1e-12);
  EXPECT_LT(v.boat.afloat().inclining().readings(0).heel_deg(),
            base.raw.afloat().inclining().readings(0).heel_deg());
  const orc::v1::Lpp lpp = LppOf(v);
  const double gained =
      *MeasuredByLpp("displacement", lpp) - *MeasuredByLpp("displacement", base.lpp);
  EXPECT_NEAR(gained, 50, 1.0);
  EXPECT_NEAR(lpp.inputs().inclining_gm_m(), base.lpp.inputs().inclining_gm_m(),
              0.005 * base.lpp.inputs().inclining_gm_m());
}

// A deeper keel: lpp's Tmax grows by the change (to the offsets' 0.01 mm
// and lpp's flotation, 1 mm), the canoe body stays (Tc within 0.1 mm).
TEST(Variation, DraftThroughTheKeel) {
  for (const char* name : {"sb8", "cr10"}) {
    const BaseBoat base = Base(name);
    const Variant v = MakeVariant(ParseVariation("draft=0.05"), base);
    EXPECT_NE(v.off_bytes, base.off_bytes);
    const orc::v1::Lpp lpp = LppOf(v);
    EXPECT_NEAR(lpp.measurement_trim().tmax_m() - base.lpp.measurement_trim().tmax_m(), 0.05, 0.001)
        << name;
    EXPECT_NEAR(lpp.measurement_trim().tc_m(), base.lpp.measurement_trim().tc_m(), 1e-4) << name;
    EXPECT_EQ(v.boat.SerializeAsString(), base.raw.SerializeAsString());
  }
}

}  // namespace
}  // namespace orc::fleet
