#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lib/lpp/inputs.h"
#include "proto/hull.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

struct LppResult {
  orc::v1::Lpp lpp;  // without its provenance
  // What is odd but usable, also meant for the provenance (exit code 2).
  std::vector<std::string> warnings;
};

// The parts of the rules data RunLpp and InputsFromBoat read (for the
// stand-ins an lpp.pb lists, rules::StandInsIn).
inline constexpr std::string_view kRulesRead[] = {"lpp"};

// The Lines Processing Program (chapter 4): strips the appendages, floats
// the hull at the measured freeboards (or at the offsets' Z = 0), finds the
// VCG from the inclining test (or the default RM of 4.4.5), builds the
// sailing trim, and computes every quantity of lpp.pb.
//
// Inconsistent input (freeboards putting the hull out of the water or the
// sheer under it, a negative GM, a hull with no canoe body left) throws
// InputError naming hull_file or inputs.source and the value.
LppResult RunLpp(const orc::v1::Hull& hull, const std::string& hull_file, const LppInputs& inputs,
                 const LppOptions& options, const orc::v1::LppRules& rules);

}  // namespace orc::lpp
