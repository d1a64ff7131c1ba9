#pragma once

#include <string>
#include <vector>

#include "lib/hydro/adapter.h"
#include "lib/vpp/righting_moment.h"
#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"

namespace orc::vpp {

// One VPP run of 3.4-3.5 (the best of runs is taken at every point): the
// appendages, ballast and foiling regime as the hydro model sees them and
// the righting moment curve it sails on.
struct VppRun {
  std::string name;  // "" when the boat has only one run
  hydro::HydroRun hydro;
  RightingMoment::Curve curve = RightingMoment::Curve::kSailing;
};

// The runs a boat is sailed in:
// - a conventional yacht: one;
// - canting keel (3.4.1): keel on the centreline, keel fully canted with
//   the righting moment of the ballasted curve (4.4.1);
// - retractable daggerboard or bilgeboards (3.4.2, 3.4.3): board up with the
//   keel on the centreline, board down with the keel canted when it cants;
// - water ballast (3.4.4): tanks empty, and the windward tank filled (the
//   heavier displacement of lpp's stability.water_ballast); with a canting
//   keel the four runs of 3.4.4 (tanks empty or the windward one full, each
//   with the keel on the centreline and canted). Without a canting keel the
//   boards go down with the tank filled (both are the upwind power of the
//   boat; the text pairs the boards with the keel only);
// - fresh water ballast (3.4.4, 2016): the water is always aboard, never
//   emptied. "Upwind" and "downwind" are not decided by the angle: the run
//   with the water shifted to windward and the run with it on the
//   centreline (no transverse moment, the weight still aboard) are both
//   sailed everywhere, and the faster one is taken at each point, as for
//   the other runs of 3.4 (so the water is to windward wherever that pays,
//   upwind in a breeze, and on the centreline where heel costs nothing);
// - lifting foils (3.5): the semi-foiling run (foil CL optimised, hull in
//   the water) and the full-foiling run (CL of eq 3.19, hull out of the
//   water, sailed only at a wind speed where the semi-foiling runs reach the
//   take-off speed of eq 3.18), each on the boat's other runs' first
//   ballast and appendages (a foiler with movable ballast is not modelled
//   beyond that).
// InputError naming lpp.pb when a run needs a curve or condition lpp.pb does
// not have.
std::vector<VppRun> RunsOf(const orc::v1::Boat& boat, const orc::v1::Lpp& lpp,
                           const std::string& lpp_path);

}  // namespace orc::vpp
