#pragma once

#include <string>
#include <vector>

#include "lib/hydro/adapter.h"
#include "lib/vpp/righting_moment.h"
#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"

namespace orc::vpp {

// One VPP run of 3.4 (the best of runs is taken at every point): the
// appendages and ballast as the hydro model sees them and the righting
// moment curve it sails on.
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
// - water ballast (3.4.4): tanks empty, and the windward tank filled with
//   the ballasted curve. lpp.pb's ballasted curve moves every movable
//   ballast together (tanks and keel), so with a canting keel the runs are
//   "keel on centreline, tanks empty" and "keel canted, tanks full".
// InputError naming lpp.pb when a run needs the ballasted curve and lpp.pb
// has none.
std::vector<VppRun> RunsOf(const orc::v1::Boat& boat, const orc::v1::Lpp& lpp,
                           const std::string& lpp_path);

}  // namespace orc::vpp
