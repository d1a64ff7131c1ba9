#pragma once

#include <memory>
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

// Which movable ballast is moved for a righting arm curve (3.4.4): the
// water ballast aboard (one side's tanks filled, to windward or, for fresh
// water ballast downwind, on the centreline) and the canting keel canted
// to windward.
struct BallastSetting {
  bool tanks = false;
  bool tanks_to_windward = true;
  bool keel_canted = false;
};

// The sailing trim with the ballast so set: the loading (heavier by the
// water aboard), the hull (the keel canted), and what moved with its
// centre. Water ballast positions default to 3.4.4 (VCG 0.5 freeboard aft
// above the sailing waterline, LCG 0.70 LOA, arm 0.90 CARM); the canting
// keel's pivot to the keel's root and its bulb's centre to that of the
// keel's bottom strip, the fin's centre midway. The canted hull moves the
// keel's buoyancy too.
struct BallastedLoading {
  Loading loading;
  const HullModel* model = nullptr;  // the context's, or canted below
  std::unique_ptr<HullModel> canted;
  double water_kg = 0;  // the water aboard
  hull::Point3 water;   // its centre (y: to port, windward)
  double moved_kg = 0;  // what moved from the centreline (water, keel)
  hull::Point3 moved;   // its centre at its place
};
BallastedLoading LoadBallast(const BallastContext& context, const LppInputs& inputs,
                             const orc::v1::Appendage* keel, const orc::v1::StabilityRules& rules,
                             const BallastSetting& setting);

// The righting arm curve of a ballasted loading at the heels given,
// floating free from the sailing plane.
std::vector<orc::v1::RightingArm> BallastedCurve(const BallastContext& context,
                                                 const BallastedLoading& ballasted,
                                                 const std::vector<double>& heels,
                                                 std::vector<std::string>* warnings);

// The second righting arm curve of 4.4.1: the water ballast tanks to port
// filled and the canting keel canted to port, which is windward for
// positive heel; heel from -180 to 180 degrees (negative: ballast to
// leeward, where a negative arm is positive stability). With both a
// canting keel and tanks, also the keel canted with the tanks empty, 0 to
// 180 degrees (the runs of 3.4.4).
orc::v1::BallastedStability BallastedStabilityOf(const BallastContext& context,
                                                 const LppInputs& inputs,
                                                 const orc::v1::Appendage* keel,
                                                 const orc::v1::StabilityRules& rules,
                                                 std::vector<std::string>* warnings);

}  // namespace orc::lpp
