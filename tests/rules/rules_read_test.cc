// The digest of the parts of the rules a stage reads: it changes with the
// data of those parts and with nothing else.
#include "lib/rules/rules_read.h"

#include <gtest/gtest.h>

#include "lib/rules/rules.h"

namespace orc::rules {
namespace {

const orc::v1::Rules& Defaults() { return DefaultRules().rules; }

constexpr std::string_view kLpp[] = {"lpp"};
constexpr std::string_view kGirths[] = {"rig.mainsail.default_girths"};

TEST(RulesRead, PartsSortedOnceAndTheirDigest) {
  const RulesRead read = RulesReadOf(Defaults(), {kLpp, kGirths, kLpp});
  EXPECT_EQ(read.parts, (std::vector<std::string>{"lpp", "rig.mainsail.default_girths"}));
  EXPECT_EQ(read.sha256, PartsSha256(Defaults(), read.parts));
  EXPECT_EQ(read.sha256.size(), 64u);
  EXPECT_EQ(RulesReadLine(read), read.sha256 + " lpp rig.mainsail.default_girths");
}

TEST(RulesRead, ChangesWithItsPartsAlone) {
  const std::vector<std::string> parts{"lpp", "rig.mainsail.default_girths"};
  const std::string before = PartsSha256(Defaults(), parts);
  orc::v1::Rules edited = Defaults();
  // Elsewhere: the hydro data, another field of the mainsail rules, the name.
  edited.mutable_hydro()->mutable_viscous()->set_form_factor(
      edited.hydro().viscous().form_factor() + 0.01);
  edited.set_name(edited.name() + " edited");
  ASSERT_GT(edited.rig().mainsail().GetDescriptor()->field_count(), 1);
  EXPECT_EQ(PartsSha256(edited, parts), before);
  // In a part: one number of the LPP's, one of the girths.
  orc::v1::Rules lpp = Defaults();
  lpp.mutable_lpp()->mutable_trim()->set_crew_coefficient(lpp.lpp().trim().crew_coefficient() +
                                                          0.1);
  EXPECT_NE(PartsSha256(lpp, parts), before);
  orc::v1::Rules girths = Defaults();
  girths.mutable_rig()->mutable_mainsail()->mutable_default_girths()->set_mhw(
      girths.rig().mainsail().default_girths().mhw() + 0.01);
  EXPECT_NE(PartsSha256(girths, parts), before);
}

TEST(RulesRead, AnUnknownPathIsAPartWithoutData) {
  // Deterministic, and not the digest of the parts without it.
  const std::vector<std::string> with{"lpp", "no_such_part"};
  EXPECT_EQ(PartsSha256(Defaults(), with), PartsSha256(Defaults(), with));
  EXPECT_NE(PartsSha256(Defaults(), with), PartsSha256(Defaults(), {"lpp"}));
}

}  // namespace
}  // namespace orc::rules
