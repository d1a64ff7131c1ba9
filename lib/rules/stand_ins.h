#pragma once

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "proto/rules.pb.h"

// The stand-ins of the rules data (Rules.stand_ins: numbers the public ORC
// text lacks) and the parts of the rules a computation reads, so that every
// output's Provenance can list the stand-ins it depends on.

namespace orc::rules {

// A part of the rules data, as a field path: "lpp" (the whole LPP section),
// "rig.mainsail.default_girths" (one field). Each library declares the parts
// its stage functions read next to them (lpp::kRulesRead, ...).
using RulesParts = std::span<const std::string_view>;

// The field paths of the stand-ins that lie in any of the parts (the part
// itself or below it), in the order of the rules file, each once.
std::vector<std::string> StandInsIn(const orc::v1::Rules& rules,
                                    std::initializer_list<RulesParts> parts);

// Where a field path leads in the rules data: the message holding the last
// field, the field, and its index for a path ending in [i] (-1 otherwise).
struct RulesField {
  const google::protobuf::Message* message = nullptr;
  const google::protobuf::FieldDescriptor* field = nullptr;
  int index = -1;
};
// The field a path such as "hydro.rr_network.networks[0].layers[0].weights"
// names; message null, and why, when no field of the schema has that path or
// an index is out of range.
RulesField FindRulesField(const orc::v1::Rules& rules, std::string_view path, std::string* why);

}  // namespace orc::rules
