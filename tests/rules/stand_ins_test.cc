// The stand-ins of the rules data: every entry names a field of the rules
// that exists, holds a value and is read by the code, inside a part of the
// rules that some stage declares it reads (so that it shows in the
// Provenance of that stage's outputs).
#include "lib/rules/stand_ins.h"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "lib/aero/aero_model.h"
#include "lib/boat/boat_file.h"
#include "lib/hydro/hydro_model.h"
#include "lib/io/provenance.h"
#include "lib/lpp/lpp.h"
#include "lib/rating/da_nmp.h"
#include "lib/rig/riganal.h"
#include "lib/rig/sail_inventory.h"
#include "lib/rules/rules.h"
#include "lib/vpp/vpp_solve.h"
#include "proto/hull.pb.h"

namespace orc::rules {
namespace {

const orc::v1::Rules& Data() { return DefaultRules().rules; }

// The field path without indices, split at the dots.
std::vector<std::string> Steps(const std::string& path) {
  std::vector<std::string> steps;
  std::stringstream in(std::regex_replace(path, std::regex(R"(\[\d+\])"), ""));
  for (std::string step; std::getline(in, step, '.');) steps.push_back(step);
  return steps;
}

// Every .cc and .h of lib/, read once.
const std::vector<std::pair<std::string, std::string>>& LibrarySources() {
  static const auto sources = [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(std::string(ORC_SOURCE_DIR) + "/lib")) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".cc" && ext != ".h") continue;
      std::ifstream file(entry.path());
      std::stringstream text;
      text << file.rdbuf();
      out.emplace_back(entry.path().string(), text.str());
    }
    return out;
  }();
  return sources;
}

TEST(StandIns, EveryEntryNamesAFieldThatExistsAndHoldsAValue) {
  ASSERT_GT(Data().stand_ins_size(), 0);
  for (const orc::v1::StandIn& s : Data().stand_ins()) {
    SCOPED_TRACE(s.field());
    EXPECT_FALSE(s.source().empty()) << "a stand-in says where its number comes from";
    std::string why;
    const RulesField at = FindRulesField(Data(), s.field(), &why);
    ASSERT_NE(at.message, nullptr) << why;
    const auto* reflection = at.message->GetReflection();
    // Scalars may stand in as 0 (the gear's position); tables and messages
    // must be there.
    if (at.field->is_repeated() && at.index < 0) {
      EXPECT_GT(reflection->FieldSize(*at.message, at.field), 0) << "an empty table";
    } else if (!at.field->is_repeated() &&
               at.field->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE) {
      EXPECT_TRUE(reflection->HasField(*at.message, at.field)) << "a message not set";
    }
  }
}

// Whether text holds word as a whole identifier followed by what comes
// after it ("(" for a call).
bool HasIdentifier(const std::string& text, const std::string& word, const std::string& after) {
  const std::string needle = word + after;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    const char before = at == 0 ? ' ' : text[at - 1];
    if (!std::isalnum(static_cast<unsigned char>(before)) && before != '_') return true;
  }
  return false;
}

// Read: some file of lib/ calls the field's accessor and names its parent
// (the parent's accessor or message type), so that a stand-in for a field
// the code no longer uses, or a path naming another message's field of the
// same name, fails here.
TEST(StandIns, EveryEntryIsReadByTheCode) {
  for (const orc::v1::StandIn& s : Data().stand_ins()) {
    SCOPED_TRACE(s.field());
    const std::vector<std::string> steps = Steps(s.field());
    ASSERT_GE(steps.size(), 2u);
    std::string why;
    const RulesField at = FindRulesField(Data(), s.field(), &why);
    ASSERT_NE(at.message, nullptr) << why;
    const std::string leaf = steps.back(), parent = steps[steps.size() - 2];
    const std::string type(at.message->GetDescriptor()->name());
    bool read = false;
    for (const auto& [path, text] : LibrarySources()) {
      read = read || ((HasIdentifier(text, leaf, "(") || HasIdentifier(text, leaf, "_size(")) &&
                      (HasIdentifier(text, parent, "(") || HasIdentifier(text, type, "")));
    }
    EXPECT_TRUE(read) << "no file of lib/ reads " << leaf << " of " << type;
  }
}

// Every stand-in lies in a part of the rules some stage declares it reads.
TEST(StandIns, EveryEntryIsInAPartAStageReads) {
  const std::vector<std::string> read = StandInsIn(
      Data(), {lpp::kRulesRead, boat::kRulesRead, rig::kRulesRead, rig::kInventoryAreasRulesRead,
               rating::kRulesRead, hydro::kRulesRead, aero::kRulesRead, vpp::kRulesRead});
  for (const orc::v1::StandIn& s : Data().stand_ins()) {
    EXPECT_NE(std::find(read.begin(), read.end(), s.field()), read.end()) << s.field();
  }
}

TEST(StandIns, SelectedByPartInFileOrder) {
  const std::vector<std::string> lpp = StandInsIn(Data(), {lpp::kRulesRead});
  ASSERT_FALSE(lpp.empty());
  int next = 0;
  for (const orc::v1::StandIn& s : Data().stand_ins()) {
    if (s.field().rfind("lpp.", 0) == 0) {
      EXPECT_EQ(lpp[size_t(next++)], s.field());
    }
  }
  EXPECT_EQ(next, int(lpp.size()));
  const std::string_view one[] = {"rig.mainsail.default_girths"};
  EXPECT_EQ(StandInsIn(Data(), {one}), std::vector<std::string>{"rig.mainsail.default_girths"});
  // A part is a whole field name: "hydro.rr" is not "hydro.rr_surfaces".
  const std::string_view partial[] = {"hydro.rr"};
  EXPECT_TRUE(StandInsIn(Data(), {partial}).empty());
  // The network's stand-ins, the indexed weights among them.
  const std::string_view network[] = {"hydro.rr_network"};
  const std::vector<std::string> n = StandInsIn(Data(), {network});
  EXPECT_NE(std::find(n.begin(), n.end(), "hydro.rr_network.networks[0].layers[0].weights"),
            n.end());
  EXPECT_EQ(StandInsIn(Data(), {network, network}).size(), n.size());
}

TEST(StandIns, PathsThatNameNoFieldAreExplained) {
  std::string why;
  EXPECT_EQ(FindRulesField(Data(), "lpp.trim.no_such_field", &why).message, nullptr);
  EXPECT_NE(why.find("no field 'no_such_field'"), std::string::npos) << why;
  EXPECT_EQ(FindRulesField(Data(), "hydro.rr_network.networks[9].layers[0].weights", &why).message,
            nullptr);
  EXPECT_NE(why.find("networks[9]"), std::string::npos) << why;
  EXPECT_EQ(FindRulesField(Data(), "hydro.rr_network.networks.layers", &why).message, nullptr);
  const RulesField w =
      FindRulesField(Data(), "hydro.rr_network.networks[0].layers[0].weights", &why);
  ASSERT_NE(w.message, nullptr) << why;
  EXPECT_EQ(w.field->name(), "weights");
  EXPECT_EQ(w.index, -1);
}

// The Provenance keeps its stand-ins sorted and each once, whatever the
// order they are added in, from the rules or from input files.
TEST(StandIns, ProvenanceListsThemSortedOnce) {
  io::ProvenanceBuilder provenance(*orc::v1::Hull::descriptor(), "test");
  provenance.StandIns({"rig.b", "lpp.a"}).StandIns({"lpp.a", "aero.c"});
  orc::v1::Hull input;
  input.mutable_provenance()->add_stand_ins("hydro.d");
  input.mutable_provenance()->add_stand_ins("aero.c");
  provenance.StandInsOf(input);
  const auto& listed = provenance.provenance().stand_ins();
  EXPECT_EQ(std::vector<std::string>(listed.begin(), listed.end()),
            (std::vector<std::string>{"aero.c", "hydro.d", "lpp.a", "rig.b"}));
}

}  // namespace
}  // namespace orc::rules
