#pragma once

#include <optional>
#include <string>
#include <vector>

#include "proto/certificate.pb.h"

namespace orc::fleet {

// One boat of a fleet run: its computed certificate (OUT/<boat>/cert.pb)
// and, for a boat made from a published certificate (orcfeed boats), that
// certificate (FLEET/<boat>/published.pb).
struct BoatRun {
  std::string name;  // the boat folder's name
  std::optional<orc::v1::Certificate> computed;
  std::optional<orc::v1::Certificate> published;
  // Why there is no computed certificate ("no cert.pb: see summary.txt"), or
  // why a file present could not be read; empty when both are as expected.
  std::string problem;
};

struct FleetRun {
  std::string out_dir;
  std::string fleet_dir;       // empty when the published certificates were not looked for
  std::vector<BoatRun> boats;  // in name order
};

// Reads a fleet run: every boat folder of OUT (folders not hidden), its
// cert.pb, and published.pb from FLEET/<boat>/ or, failing that, from
// OUT/<boat>/. FLEET is fleet_dir when given, else the folder the fleet
// Makefile recorded in OUT/.make/fleet. A certificate that cannot be read is
// a problem of its boat, not an error; InputError when OUT is not a folder.
FleetRun ReadFleetRun(const std::string& out_dir, const std::string& fleet_dir);

}  // namespace orc::fleet
