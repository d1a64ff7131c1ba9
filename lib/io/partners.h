#pragma once

#include <functional>
#include <string>
#include <vector>

#include "proto/common.pb.h"

namespace orc::io {

// One input file of a stage, for the check that a stage's inputs belong
// together (one boat's files, not a mixture of two boats' or of two
// versions of one boat's).
struct Partner {
  // The role the file plays, in the names every Provenance records its
  // inputs by: "offsets" (boat.off), "hull" (hull.pb), "boat" (boat.txtpb),
  // "lpp" (lpp.pb, or another file of hull quantities in its place), "rig"
  // (rig.pb), "polar" (polar.pb), "rated" (rated.pb).
  std::string role;
  std::string path;    // as given, for the messages
  std::string sha256;  // of the file's bytes
  // The files it was made from, by role and digest: the inputs of its
  // Provenance. A file written by hand has none, unless it names its own
  // sources (the offset file a boat file names: lib/boat BoatPartner).
  std::vector<orc::v1::InputDigest> made_from;
  std::string rules_id;  // the rules it was made with; empty for none
  // The parts of the rules it read and their digest (Provenance
  // rules_read); empty for a file that does not say.
  std::vector<std::string> rules_read;
  std::string rules_read_sha256;
};

// The partner of a stage file, from its Provenance.
Partner StagePartner(const std::string& role, const std::string& path, const std::string& sha256,
                     const orc::v1::Provenance& provenance);

struct PartnersOptions {
  // Accept a mixture: the check returns warnings instead of refusing.
  bool allow_mixed = false;
  // The rules identity of this run: inputs made with other rules are a
  // mixture too. Empty: not checked against the run.
  std::string rules_id;
  // The digest of parts of this run's rules (lib/rules PartsSha256): an
  // input that records the parts it read is checked on those alone, so
  // that rules edited elsewhere still make partners. Unset: by rules_id.
  std::function<std::string(const std::vector<std::string>& parts)> rules_digest;
};

// The help line of the --allow-mixed flag of every stage that checks.
inline constexpr const char* kAllowMixedHelp =
    "Accept input files that do not belong together (made from another boat file, hull or "
    "rules than the files given with them); each mixture is recorded as a warning (exit 2)";

// Checks that a stage's inputs belong together:
// - a file made from a file of role R was made from the very file given as R
//   (the lpp.pb from this boat file, the rig.pb from this lpp.pb, ...);
// - two files both made from a file of role R were made from the same one
//   (the hull.pb and the boat file from the same offset file, the rig.pb
//   and the rated.pb from the same boat file, ...);
// - files made with rules were all made with this run's rules (in the parts
//   they read, with rules_digest; else by rules_id), and with the same rules
//   as each other.
// A mixture throws InputError (exit 1) naming both files and what differs,
// unless allow_mixed, when each mixture comes back as a warning for the
// stage to record in its output and print. Returns no warnings when the
// files belong together.
std::vector<std::string> CheckPartners(const std::vector<Partner>& partners,
                                       const PartnersOptions& options);

}  // namespace orc::io
