#pragma once

#include <string>

#include "proto/rules.pb.h"

namespace orc::rules {

// The rules a stage computes with, and the identity it records in its
// Provenance.
struct LoadedRules {
  orc::v1::Rules rules;
  // "<name> <edition> sha256:<first 16 hex of the deterministic binary
  // serialization>": equal for the same data in any of the three formats.
  std::string id;
  // SHA-256 of the file's bytes, for the input digests (empty for the
  // compiled-in default).
  std::string file_sha256;
};

// The compiled-in default (lib/rules/orc-2026.txtpb, encoded as binary at
// build time), parsed once.
const LoadedRules& DefaultRules();

// A rules file given with --rules (.txtpb, .json or .pb); InputError naming
// the file and line when it does not parse or is not an orc.v1.Rules file.
LoadedRules LoadRules(const std::string& path);

// DefaultRules() when path is empty, else LoadRules(path).
LoadedRules RulesFromOption(const std::string& path);

}  // namespace orc::rules
