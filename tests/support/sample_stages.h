#pragma once

#include <string>

#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rig.pb.h"

namespace orc::testing {

// A boat of the sample fleet (pipelines/sample-fleet/<name>) through off2hull,
// lpp and riganal in memory, with the library functions and adapters the
// tools use, and the default rules. Computed once per process and name.
struct SampleStages {
  orc::v1::Boat boat;
  orc::v1::Lpp lpp;
  orc::v1::RigAnalysis rig;
};
const SampleStages& SampleBoatStages(const std::string& name);

// The sample fleet's boat names.
inline constexpr const char* kSampleBoats[] = {"cb11", "ck15", "cr10", "maxi20", "rc12",
                                               "sb8",  "wb12", "fw11", "dss10",  "foil9"};

}  // namespace orc::testing
