#pragma once

#include <string>
#include <vector>

#include "lib/hull/sections.h"
#include "lib/lpp/inputs.h"
#include "lib/lpp/stability.h"
#include "proto/lpp.pb.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

// The hull with every keel body canted by cant_rad about the longitudinal
// axis at (y = 0, z = pivot_z), its tip to port (to windward when heeled
// to starboard); the canted fin and bulb move their buoyancy with them.
hull::HullGeometry CantKeel(const hull::HullGeometry& geometry, double cant_rad, double pivot_z);

// What the ballasted curve is computed on.
struct BallastContext {
  const HullModel* model = nullptr;
  const Loading* sailing = nullptr;  // the sailing trim's loading
  hull::Waterplane sailing_plane;
  double loa_m = 0;
  double freeboard_aft_m = 0;  // for the water ballast's default VCG
  double crew_arm_m = 0;       // CARM, for its default arm
  double step_rad = 0;         // of the curve, -180 to 180 degrees
  int mesh_samples = 0;
};

// The second righting arm curve of 4.4.1: the water ballast tanks to port
// filled and the canting keel canted to port, which is windward for
// positive heel; heel from -180 to 180 degrees (negative: ballast to
// leeward, where a negative arm is positive stability). Water ballast
// positions default to 3.4.4 (VCG 0.5 freeboard aft above the sailing
// waterline, LCG 0.70 LOA, arm 0.90 CARM); the canting keel's pivot to the
// keel's root and its bulb's centre to that of the keel's bottom strip,
// the fin's centre midway. The canted hull moves the keel's buoyancy too.
orc::v1::BallastedStability BallastedStabilityOf(const BallastContext& context,
                                                 const LppInputs& inputs,
                                                 const orc::v1::Appendage* keel,
                                                 const orc::v1::StabilityRules& rules,
                                                 std::vector<std::string>* warnings);

}  // namespace orc::lpp
