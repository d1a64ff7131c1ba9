#include "lib/io/partners.h"

#include <gtest/gtest.h>

#include "lib/core/error.h"

namespace orc::io {
namespace {

orc::v1::InputDigest Digest(const std::string& role, const std::string& sha) {
  orc::v1::InputDigest d;
  d.set_role(role);
  d.set_sha256(sha);
  return d;
}

Partner File(const std::string& role, const std::string& path, const std::string& sha,
             std::vector<orc::v1::InputDigest> made_from = {}, const std::string& rules = "") {
  return Partner{role, path, sha, std::move(made_from), rules};
}

std::string Refusal(const std::vector<Partner>& partners, const std::string& rules_id = "") {
  try {
    CheckPartners(partners, {false, rules_id});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// One boat's chain: boat.off -> hull.pb, boat.txtpb; lpp.pb from both;
// rig.pb from boat and lpp; rated.pb from polar, lpp, rig, boat.
const std::string kBoat = "b0a7", kLpp = "1bb0", kRig = "r16", kPolar = "901a";
Partner Boat() { return File("boat", "rc12/boat.txtpb", kBoat, {Digest("offsets", "0ff")}); }
Partner Lpp() {
  return File("lpp", "rc12/lpp.pb", kLpp, {Digest("hull", "4011"), Digest("boat", kBoat)}, "R1");
}
Partner Rig() {
  return File("rig", "rc12/rig.pb", kRig, {Digest("boat", kBoat), Digest("lpp", kLpp)}, "R1");
}
Partner Rated() {
  return File(
      "rated", "rc12/rated.pb", "4a7e",
      {Digest("polar", kPolar), Digest("lpp", kLpp), Digest("rig", kRig), Digest("boat", kBoat)},
      "R1");
}

TEST(CheckPartners, OneBoatsFilesBelongTogether) {
  EXPECT_EQ(Refusal({Rated(), Lpp(), Rig(), Boat()}), "");
  EXPECT_EQ(Refusal({Boat(), Lpp()}, "R1"), "");
  EXPECT_EQ(Refusal({File("hull", "hull.pb", "4011", {Digest("offsets", "0ff")}), Boat()}), "");
}

// riganal with rc12's boat and sb8's lpp.pb.
TEST(CheckPartners, AFileMadeFromAnotherBoatFileIsRefusedNamingBoth) {
  Partner sb8 = Lpp();
  sb8.path = "sb8/lpp.pb";
  sb8.made_from[1].set_sha256("5b8b0a7");
  const std::string message = Refusal({Boat(), sb8});
  EXPECT_NE(message.find("sb8/lpp.pb and rc12/boat.txtpb do not belong together: sb8/lpp.pb was "
                         "made from another boat file"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("--allow-mixed"), std::string::npos) << message;
}

// lpp with rc12's hull and cr10's boat file: both name their offset file.
TEST(CheckPartners, FilesFromDifferentSourcesAreRefused) {
  const Partner hull = File("hull", "rc12/hull.pb", "4011", {Digest("offsets", "0ff")});
  Partner cr10 = Boat();
  cr10.path = "cr10/boat.txtpb";
  cr10.made_from[0].set_sha256("c410");
  const std::string message = Refusal({hull, cr10});
  EXPECT_NE(message.find("they come from different offset files"), std::string::npos) << message;
}

// certify with rc12's rated.pb and sb8's other files: every pairing is a
// mixture, the message names the first and counts the rest.
TEST(CheckPartners, CountsTheMixturesBeyondTheFirst) {
  Partner lpp = Lpp(), rig = Rig(), boat = Boat();
  lpp.sha256 = "5b8-lpp";
  rig.sha256 = "5b8-rig";
  boat.sha256 = "5b8-boat";
  lpp.made_from[1].set_sha256("5b8-boat");
  rig.made_from = {Digest("boat", "5b8-boat"), Digest("lpp", "5b8-lpp")};
  const std::string message = Refusal({Rated(), lpp, rig, boat});
  EXPECT_NE(message.find("rc12/rated.pb was made from another lpp.pb"), std::string::npos)
      << message;
  EXPECT_NE(message.find("(and 2 more mixtures)"), std::string::npos) << message;
}

TEST(CheckPartners, FilesMadeWithOtherRulesAreAMixture) {
  EXPECT_NE(Refusal({Boat(), Lpp()}, "R2").find("rc12/lpp.pb was made with other rules (R1)"),
            std::string::npos);
  Partner rig = Rig();
  rig.rules_id = "R2";
  EXPECT_NE(Refusal({Lpp(), rig}).find("made with different rules (R1 and R2)"), std::string::npos);
}

TEST(CheckPartners, AllowMixedTurnsEachMixtureIntoAWarning) {
  Partner sb8 = Lpp();
  sb8.made_from[1].set_sha256("5b8b0a7");
  const std::vector<std::string> warnings = CheckPartners({Boat(), sb8}, {true, ""});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("mixed inputs (--allow-mixed): ", 0), 0u) << warnings[0];
}

TEST(CheckPartners, StagePartnerTakesTheProvenance) {
  orc::v1::Provenance p;
  p.set_rules_id("R1");
  *p.add_inputs() = Digest("boat", kBoat);
  const Partner partner = StagePartner("lpp", "lpp.pb", kLpp, p);
  EXPECT_EQ(partner.rules_id, "R1");
  ASSERT_EQ(partner.made_from.size(), 1u);
  EXPECT_EQ(partner.made_from[0].sha256(), kBoat);
}

TEST(Partners, RulesPartsReadDecideOverTheWholeRules) {
  // lpp.pb read parts "lpp" (digest L1), made with rules R1; this run has
  // rules R2 that agree in "lpp" (a hydro edit): a partner, though R1 and
  // R2 differ. With "lpp" changed too (L2), refused, the parts named.
  Partner lpp = Lpp();
  lpp.rules_read = {"lpp"};
  lpp.rules_read_sha256 = "L1";
  PartnersOptions options{false, "R2", {}};
  std::string digest = "L1";
  options.rules_digest = [&](const std::vector<std::string>& parts) {
    EXPECT_EQ(parts, std::vector<std::string>{"lpp"});
    return digest;
  };
  EXPECT_TRUE(CheckPartners({Boat(), lpp}, options).empty());
  digest = "L2";
  try {
    CheckPartners({Boat(), lpp}, options);
    ADD_FAILURE() << "lpp.pb made with other lpp rules was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in the parts it read (lpp)"), std::string::npos)
        << e.what();
  }
  // A file that records no parts (a replacement stage's) is checked by the
  // whole rules, as before.
  EXPECT_NE(Refusal({Boat(), Lpp()}, "R2").find("made with other rules"), std::string::npos);
}

}  // namespace
}  // namespace orc::io
