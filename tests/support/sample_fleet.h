#pragma once

#include <string>

#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rig.pb.h"

namespace orc::testing {

// The boats of pipelines/sample-fleet, for parameterised tests.
#define ORC_SAMPLE_FLEET "cb11", "ck15", "cr10", "maxi20", "rc12", "sb8"

// One sample-fleet boat through the stages before the solver, in process
// and with the default rules: its boat file read (defaults applied), lpp
// on the hull of its boat.off, and riganal on lpp's hull inputs.
struct SampleStages {
  orc::v1::Boat boat;
  orc::v1::Lpp lpp;
  orc::v1::RigAnalysis rig;
};
SampleStages RunSampleStages(const std::string& name);

}  // namespace orc::testing
