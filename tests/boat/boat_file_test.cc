#include "lib/boat/boat_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lib/boat/features.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/rules/rules.h"
#include "tests/boat/test_rules.h"
#include "tests/support/test_data.h"

namespace orc::boat {
namespace {

std::string Slurp(const std::string& path) { return ReadFileBytes(path); }

std::string MinimalText() { return Slurp(orc::testing::FixturePath("boat/minimal.txtpb")); }

// Writes text to a temporary boat file and returns its path.
std::string WriteBoat(const std::string& text, const std::string& name = "boat.txtpb") {
  const std::string path = orc::testing::TempDir("boat") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The 1-based line of the first occurrence of needle in text.
int LineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
}

// Replaces the first occurrence of from (which must be there).
std::string Edit(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Reading text must fail with "path:line: <message start>..." ("path: ..." for line 0).
void ExpectError(const std::string& text, int line, const std::string& message_start) {
  const std::string path = WriteBoat(text);
  try {
    ReadBoat(path, Rules());
    ADD_FAILURE() << "no error, expected line " << line << ": " << message_start;
  } catch (const InputError& e) {
    const std::string where = line > 0 ? ":" + std::to_string(line) : "";  // 0: no line
    const std::string prefix = path + where + ": " + message_start;
    EXPECT_EQ(std::string(e.what()).substr(0, prefix.size()), prefix) << e.what();
  }
}

const orc::v1::DefaultedValue* FindDefault(const orc::v1::Boat& boat, const std::string& field) {
  for (const auto& d : boat.defaulted()) {
    if (d.field() == field) return &d;
  }
  return nullptr;
}

TEST(BoatFile, ExampleReadsWithItsMeasurementsKept) {
  const std::string path = std::string(ORC_SOURCE_DIR) + "/pipelines/example-boat.txtpb";
  const LoadedBoat loaded = ReadBoat(path, Rules());
  const auto& b = loaded.boat;
  EXPECT_EQ(b.identity().name(), "Example");
  EXPECT_DOUBLE_EQ(b.rig().p_m(), 12.0);
  EXPECT_DOUBLE_EQ(b.afloat().water_density_kgm3(), 1022);
  EXPECT_EQ(b.sails().headsails_size(), 2);
  EXPECT_EQ(b.afloat().inclining().readings_size(), 4);
  // Everything the example measures is kept: no measured value is defaulted.
  for (const char* field : {"rig.spl_m", "rig.bd_m", "rig.mdt2_m", "rig.sfj_m",
                            "afloat.water_density_kgm3", "sails.mainsails[0].mqw_m"}) {
    EXPECT_EQ(FindDefault(b, field), nullptr) << field;
  }
  EXPECT_EQ(loaded.sha256.size(), 64u);
}

TEST(BoatFile, EverySampleFleetBoatReads) {
  const std::filesystem::path fleet =
      std::filesystem::path(ORC_SOURCE_DIR) / "pipelines/sample-fleet";
  int boats = 0;
  for (const auto& entry : std::filesystem::directory_iterator(fleet)) {
    const auto file = entry.path() / "boat.txtpb";
    if (!std::filesystem::exists(file)) continue;
    SCOPED_TRACE(file.string());
    const LoadedBoat loaded = ReadBoat(file.string(), Rules());
    EXPECT_FALSE(loaded.boat.identity().name().empty());
    ++boats;
  }
  EXPECT_EQ(boats, 10);
}

TEST(BoatFile, DefaultsAreAppliedAndRecorded) {
  const LoadedBoat loaded = ReadBoat(WriteBoat(MinimalText()), Rules());
  const auto& b = loaded.boat;
  auto expect_default = [&](const std::string& field, double value) {
    const auto* d = FindDefault(b, field);
    ASSERT_NE(d, nullptr) << field;
    EXPECT_NEAR(d->value(), value, 1e-12) << field;
    EXPECT_FALSE(d->source().empty()) << field;
  };
  expect_default("afloat.water_density_kgm3", 1025);
  EXPECT_DOUBLE_EQ(b.afloat().water_density_kgm3(), 1025);
  expect_default("rig.spl_m", 3.6);  // eq 5.14: SPL = J with a symmetric spinnaker
  EXPECT_DOUBLE_EQ(b.rig().spl_m(), 3.6);
  EXPECT_EQ(FindDefault(b, "rig.tps_m"), nullptr);  // no asymmetric on centreline
  expect_default("rig.mdt2_m", 0.15);
  expect_default("rig.mdl2_m", 0.22);
  expect_default("rig.bd_m", 0);
  expect_default("rig.sfj_m", 0);
  // Default girths: the rules' fractions of E (4.0 m).
  const auto& g = Rules().rig().mainsail().default_girths();
  expect_default("sails.mainsails[0].mqw_m", g.mqw() * 4.0);
  expect_default("sails.mainsails[0].mhb_m", g.mhb() * 4.0);
  EXPECT_DOUBLE_EQ(b.sails().mainsails(0).mhw_m(), g.mhw() * 4.0);
  expect_default("sails.spinnakers[0].sle_m", 12.0);
  EXPECT_EQ(b.sails().spinnakers(0).tack(), orc::v1::SPINNAKER_TACK_POLE);
  EXPECT_EQ(b.rig().stays().forestay().adjustment(), orc::v1::ADJUSTMENT_FIXED);
}

TEST(BoatFile, TpsDefaultsToJForAnAsymmetricOnTheCentreline) {
  const std::string text =
      Edit(MinimalText(), "kind: SPINNAKER_KIND_SYMMETRIC",
           "kind: SPINNAKER_KIND_ASYMMETRIC tack: SPINNAKER_TACK_CENTRELINE sle_m: 11.0");
  const LoadedBoat loaded = ReadBoat(WriteBoat(text), Rules());
  ASSERT_NE(FindDefault(loaded.boat, "rig.tps_m"), nullptr);
  EXPECT_DOUBLE_EQ(loaded.boat.rig().tps_m(), 3.6);
  EXPECT_EQ(FindDefault(loaded.boat, "rig.spl_m"), nullptr);  // no pole needed
}

TEST(BoatFile, UnknownFieldNamesItsLine) {
  const std::string text = Edit(MinimalText(), "  bas_m: 1.2\n", "  bas_m: 1.2\n  basx_m: 1\n");
  const std::string path = WriteBoat(text);
  try {
    ReadBoat(path, Rules());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":" + std::to_string(LineOf(text, "basx_m")) + ":"),
              std::string::npos)
        << e.what();
  }
}

TEST(BoatFile, MissingRequiredMeasurementNamesTheEnclosingBlock) {
  const std::string text = Edit(MinimalText(), "  p_m: 11.5\n", "");
  ExpectError(text, LineOf(text, "rig {"), "rig.p_m: missing — expected P");
}

TEST(BoatFile, NegativeAbsurdAndNonFiniteNumbers) {
  std::string text = Edit(MinimalText(), "e_m: 4.0", "e_m: -4.0");
  ExpectError(text, LineOf(text, "e_m: -4.0"),
              "rig.e_m: -4 m is out of range — expected more than 0.3 and at most 30 m");
  // One range per quantity: below zero and at zero say the same.
  for (const char* p : {"p_m: -1", "p_m: 0", "p_m: 0.5"}) {
    text = Edit(MinimalText(), "p_m: 11.5", p);
    ExpectError(text, LineOf(text, p),
                "rig.p_m: " + std::string(p + 5) +
                    " m is out of range — expected more than 1 and at most 80 m");
  }
  // A length without a range of its own still has its unit's.
  text = Edit(MinimalText(), "fam_m: 0.8",
              "fam_m: 0.8\n  inclining { readings { weight_kg: 50 arm_m: -2 heel_deg: 1 } }");
  ExpectError(text, LineOf(text, "arm_m"),
              "afloat.inclining.readings[0].arm_m: -2 m is out of range");
  text = Edit(MinimalText(), "p_m: 11.5", "p_m: 115");
  ExpectError(text, LineOf(text, "p_m: 115"), "rig.p_m: 115 m is out of range");
  text = Edit(MinimalText(), "ffm_m: 1.0", "ffm_m: nan");
  ExpectError(text, LineOf(text, "ffm_m"), "afloat.ffm_m: not a finite number");
  text = Edit(MinimalText(), "division: DIVISION_RACER", "division: 7");
  ExpectError(text, LineOf(text, "division"), "identity.division: 7 is not a value of Division");
}

TEST(BoatFile, AsymmetricOnAPoleNeedsThePoleLength) {
  const std::string text =
      Edit(MinimalText(), "kind: SPINNAKER_KIND_SYMMETRIC",
           "kind: SPINNAKER_KIND_ASYMMETRIC tack: SPINNAKER_TACK_POLE sle_m: 11");
  ExpectError(text, LineOf(text, "tack: SPINNAKER_TACK_POLE"),
              "sails.spinnakers[0].tack: an asymmetric spinnaker tacked on a pole, but rig.spl_m "
              "is not recorded");
}

TEST(BoatFile, GirthsWiderThanTheFootOrGrowingUpwards) {
  std::string text = Edit(MinimalText(), "mainsails { name: \"M1\" }",
                          "mainsails { name: \"M1\" mhb_m: 0.1 muw_m: 0.8 mtw_m: 1.5\n"
                          "  mhw_m: 2.5 mqw_m: 4.2 }");
  ExpectError(text, LineOf(text, "mqw_m: 4.2"),
              "sails.mainsails[0].mqw_m: 4.2 m is larger than the foot E (4 m)");
  text = Edit(MinimalText(), "mainsails { name: \"M1\" }",
              "mainsails { name: \"M1\" mhb_m: 0.1 muw_m: 1.8 mtw_m: 1.5 mhw_m: 2.5 mqw_m: 3.4 }");
  ExpectError(text, LineOf(text, "muw_m"),
              "sails.mainsails[0].muw_m: 1.8 m is larger than the girth below it, mtw_m");
  text = Edit(MinimalText(), "mainsails { name: \"M1\" }",
              "mainsails { name: \"M1\" mhb_m: 0.1 mqw_m: 3.4 }");
  ExpectError(text, LineOf(text, "mainsails {"), "sails.mainsails[0]: some girths measured");
}

TEST(BoatFile, SailTypesFollowTheErsHalfWidthRule) {
  std::string text = Edit(MinimalText(), "shw_m: 6.3", "shw_m: 4.5");
  ExpectError(text, LineOf(text, "shw_m"),
              "sails.spinnakers[0].shw_m: half width 4.5 m is below 0.75 SFL");
  text = Edit(MinimalText(), "  mainsails { name: \"M1\" }\n",
              "  mainsails { name: \"M1\" }\n  headsails { name: \"G\" hlu_m: 11.8 hlp_m: 4.0\n"
              "    hqw_m: 3.5 hhw_m: 3.1 htw_m: 1.0 huw_m: 0.5 hhb_m: 0.05 }\n");
  ExpectError(text, LineOf(text, "hqw_m: 3.5"),
              "sails.headsails[0].hhw_m: half width 3.1 m is at least 0.75 HLP");
}

TEST(BoatFile, ContradictionsBetweenBlocks) {
  std::string text = Edit(MinimalText(), "spreader_sets: 2",
                          "spreader_sets: 2\n  stays { forestay { adjustment: ADJUSTMENT_ADJUSTABLE"
                          " adjusted_at: FORESTAY_END_AFT } }");
  ExpectError(text, LineOf(text, "adjusted_at"),
              "rig.stays.forestay.adjusted_at: forestay adjusted from aft with no backstay");
  text = Edit(MinimalText(), "spreader_sets: 2", "spreader_sets: 2\n  mwt_kg: 60");
  ExpectError(text, LineOf(text, "mwt_kg"),
              "rig.mwt_kg: mast weight and centre of gravity go together");
  text = Edit(MinimalText(), "division: DIVISION_RACER",
              "division: DIVISION_RACER\n  cruiser_racer_appendix1: true");
  ExpectError(text, LineOf(text, "cruiser_racer_appendix1"),
              "identity.cruiser_racer_appendix1: Appendix 1 compliance declared outside");
  text = Edit(MinimalText(), "afloat {",
              "crew { arm_extension: CREW_ARM_EXTENSION_HIKING }\nafloat {");
  ExpectError(text, LineOf(text, "arm_extension"),
              "crew.arm_extension: crew arm extension outside");
  text = Edit(MinimalText(), "age_date { year: 2010 }",
              "age_date { year: 2010 }\n  series_date { year: 2012 }");
  ExpectError(text, LineOf(text, "series_date"), "identity.series_date: the series date is after");
  text = Edit(MinimalText(), "kind: SPINNAKER_KIND_SYMMETRIC",
              "kind: SPINNAKER_KIND_SYMMETRIC tack: SPINNAKER_TACK_CENTRELINE");
  ExpectError(text, LineOf(text, "tack:"),
              "sails.spinnakers[0].tack: a symmetric spinnaker tacked");
}

TEST(BoatFile, PropellerAndInclining) {
  std::string text =
      Edit(MinimalText(), "propeller {\n  installation: PROPELLER_INSTALLATION_NONE\n}\n", "");
  ExpectError(text, 0, "propeller: missing — expected the propeller block");
  text = Edit(MinimalText(), "installation: PROPELLER_INSTALLATION_NONE",
              "installation: PROPELLER_INSTALLATION_SHAFT type: PROPELLER_TYPE_SOLID blades: 3\n"
              "  prd_m: 0.4");
  ExpectError(text, LineOf(text, "propeller {"), "propeller.psd_m: missing — expected PSD");
  text = Edit(MinimalText(), "fam_m: 0.8",
              "fam_m: 0.8\n  inclining { readings { weight_kg: 50 arm_m: 2 heel_deg: 1\n"
              "    pendulum_length_m: 2 deflection_m: 0.03 } }");
  ExpectError(text, LineOf(text, "readings"), "afloat.inclining.readings[0]: heel given both ways");
}

TEST(BoatFile, TheReaderOwnsTheDefaultedList) {
  const std::string text = MinimalText() + "defaulted { field: \"rig.p_m\" value: 1 }\n";
  ExpectError(text, LineOf(text, "defaulted"), "defaulted: written in the boat file");
  const std::string other =
      "provenance { schema: \"orc.v1.Hull\" schema_major: 1 }\n" + MinimalText();
  ExpectError(other, 0, "expected boat.txtpb (orc.v1.Boat), got a hull file (orc.v1.Hull)");
}

TEST(BoatFeatures, NonManualPowerComesFromTheStaysAndTheSheets) {
  orc::v1::Boat boat;
  EXPECT_FALSE(NonManualPowerOf(boat).rig);
  EXPECT_FALSE(NonManualPowerOf(boat).sheets);
  boat.mutable_rig()->mutable_stays()->set_backstay(orc::v1::ADJUSTMENT_ADJUSTABLE);
  EXPECT_FALSE(NonManualPowerOf(boat).rig);  // manual hydraulics are manual power
  boat.mutable_rig()->mutable_stays()->set_backstay(orc::v1::ADJUSTMENT_ADJUSTABLE_NMP);
  EXPECT_TRUE(NonManualPowerOf(boat).rig);
  boat.mutable_deck_gear()->set_sheets_nmp(true);
  EXPECT_TRUE(NonManualPowerOf(boat).sheets);
}

}  // namespace
}  // namespace orc::boat
