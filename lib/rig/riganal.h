#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lib/rig/hull_inputs.h"
#include "proto/boat.pb.h"
#include "proto/rig.pb.h"
#include "proto/rules_rig.pb.h"

namespace orc::rig {

struct RiganalOptions {
  // Which mainsail and jib coefficient sets the configurations carry: the
  // 2026 low sets with the RS assessment (default), or the rig matrix of
  // Tables 5.3 and 5.6 used before 2026.
  orc::v1::CoefficientScheme coefficient_scheme = orc::v1::COEFFICIENT_SCHEME_RS_2026;

  bool IsValid(std::string* why) const;
  // A canonical rendering of the options, for the Provenance digest.
  std::string Canonical() const;
};

struct RiganalResult {
  orc::v1::RigAnalysis rig;           // without its Provenance
  std::vector<std::string> warnings;  // to record in the Provenance (exit 2)
};

// The parts of the rules data RunRiganal reads.
inline constexpr std::string_view kRulesRead[] = {"rig"};

// The rig analysis of chapter 5 for a validated boat (orc::boat::ReadBoat)
// on its hull: sail areas, CE heights, coefficient sets, spinnaker and
// flying-headsail inputs, windage, default rig weights, RS assessment and
// non-manual power, rated areas, and the sail configurations to run.
// InputError when the hull inputs are unusable.
RiganalResult RunRiganal(const RiganalOptions& options, const orc::v1::Boat& boat,
                         const HullInputs& hull, const orc::v1::RigRules& rules);

}  // namespace orc::rig
