#pragma once

#include "lib/rig/hull_inputs.h"
#include "proto/boat.pb.h"
#include "proto/rig.pb.h"
#include "proto/rules_rig.pb.h"

namespace orc::rig {

// The sail configurations vpp-solve runs (5.2.2-5.2.5, 8.1.1), from a Rig
// whose sail analyses are complete: the upwind set (mainsail and the largest
// jib, or the mainsail alone); the jib on a leeward whisker pole; the jib
// downwind of a boat without spinnakers; the largest spinnaker of each configuration
// (symmetric on pole, asymmetric on pole, asymmetric on centreline); each
// headsail set flying not flown inside the forestay; and each spinnaker with
// SHW/SFL < 0.85 run as a headsail set flying. A mizzen joins every set, a
// mizzen staysail the downwind ones. Appended to rig->configurations.
void BuildConfigurations(const orc::v1::Boat& boat, const HullInputs& hull,
                         const orc::v1::RigRules& rules, orc::v1::RigAnalysis* rig);

}  // namespace orc::rig
