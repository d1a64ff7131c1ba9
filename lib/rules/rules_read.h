#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "lib/io/partners.h"
#include "lib/rules/rules.h"
#include "lib/rules/stand_ins.h"
#include "proto/rules.pb.h"

// What a stage records of the parts of the rules data it reads (the
// kRulesRead lists of the libraries it calls): the parts and the digest of
// their data. A stage file is then a partner of any rules whose data agrees
// in those parts, and an edit elsewhere in the rules reruns no stage that
// does not read it (Makefile.fleet asks each stage with --rules-digest).

namespace orc::rules {

struct RulesRead {
  std::vector<std::string> parts;  // field paths, sorted, each once
  std::string sha256;              // PartsSha256 of them
};

// The parts a stage reads, from the lists of its libraries.
RulesRead RulesReadOf(const orc::v1::Rules& rules, std::initializer_list<RulesParts> parts);

// SHA-256 (lower-case hex) over each part in the order given: its path and
// the deterministic binary serialization of the message holding it with
// every other field cleared (an index in a path is the whole field). A path
// no field of the schema has counts as a part with no data, so the digest
// still differs from that of rules that have it.
std::string PartsSha256(const orc::v1::Rules& rules, const std::vector<std::string>& parts);

// The line --rules-digest prints: "<sha256> <part> <part>...".
std::string RulesReadLine(const RulesRead& read);

// The help of every stage's --rules-digest flag.
inline constexpr const char* kRulesDigestHelp =
    "Print the digest of the parts of the rules data this stage reads (with --rules, of that "
    "file) and the parts, and exit: Makefile.fleet reruns the stage when it changes";

// The partner check of a stage computing with rules: its inputs were made
// with rules that agree with these in the parts each of them read.
io::PartnersOptions PartnersWith(const LoadedRules& rules, bool allow_mixed);

}  // namespace orc::rules
