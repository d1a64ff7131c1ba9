// Bad boat files never crash riganal nor make it write a non-finite number:
// every line of the sample boats deleted, and every number replaced by
// values that break it, either reads with an InputError or analyses to
// finite values.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "lib/boat/boat_file.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/io/finite_check.h"
#include "lib/rig/riganal.h"
#include "lib/rules/rules.h"
#include "tests/support/test_data.h"

namespace orc::rig {
namespace {

HullInputs BrokenBoatHull() {
  HullInputs h;
  h.hbi_m = 0.885;
  h.loa_m = 10;
  h.lsm1_m = 8.9;
  h.bmax_m = 3.35;
  h.fbav_m = 0.95;
  h.hsa0_m2 = 9.6;
  h.rm25_nm = 27000;
  h.crew_arm_m = 1.45;
  h.default_crew_weight_kg = 570;
  h.hbiy_m = 0.8;
  return h;
}

// Reads and analyses one variant; counts the outcomes.
struct Outcomes {
  int rejected = 0;
  int analysed = 0;
};

void Try(const std::string& text, const std::string& dir, const std::string& what, Outcomes* out) {
  const std::string path = dir + "/boat.txtpb";
  std::ofstream(path) << text;
  const auto& rules = orc::rules::DefaultRules().rules;
  orc::v1::Boat boat;
  try {
    boat = orc::boat::ReadBoat(path, rules).boat;
  } catch (const InputError&) {
    ++out->rejected;
    return;
  }
  try {
    const RiganalResult result = RunRiganal({}, boat, BrokenBoatHull(), rules.rig());
    EXPECT_EQ(io::FindNonFinite(result.rig), "") << what;
    ++out->analysed;
  } catch (const InputError&) {
    ++out->rejected;
  }
}

TEST(Robustness, MutatedSampleBoats) {
  const std::string dir = orc::testing::TempDir("mutations");
  Outcomes out;
  for (const char* name : {"cr10", "rc12", "cb11", "ck15"}) {
    const std::string text = ReadFileBytes(std::string(ORC_SOURCE_DIR) +
                                           "/pipelines/sample-fleet/" + name + "/boat.txtpb");
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    for (size_t i = 0; i < lines.size(); ++i) {
      std::string without;
      for (size_t k = 0; k < lines.size(); ++k) {
        if (k != i) without += lines[k] + "\n";
      }
      Try(without, dir, std::string(name) + " without line " + std::to_string(i + 1), &out);
    }
    const std::regex number(R"(: (-?[0-9]+\.?[0-9]*))");
    int index = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number);
         it != std::sregex_iterator(); ++it, ++index) {
      for (const char* value : {"0", "-1", "1e-9", "1e9"}) {
        std::string mutated = text;
        mutated.replace(size_t(it->position(1)), size_t(it->length(1)), value);
        Try(mutated, dir, std::string(name) + " number " + std::to_string(index) + " = " + value,
            &out);
      }
    }
  }
  // Both outcomes occur: the validation is neither empty nor refusing everything.
  EXPECT_GT(out.rejected, 100);
  EXPECT_GT(out.analysed, 100);
}

}  // namespace
}  // namespace orc::rig
