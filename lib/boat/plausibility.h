#pragma once

#include <string>
#include <vector>

#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rig.pb.h"

namespace orc::boat {

// Cross-checks of values each inside its hard limits (ValidateBoat) but
// absurd together for a yacht, as a measurer would flag them: a warning
// each ("boat.txtpb: rig.p_m: ... — check ..."), for the stage to record in
// its output (exit 2). The bands are wide on purpose: they catch slipped
// decimal points and swapped fields, not unusual boats.

// The rig and the sails against each other and against the hull's length
// (riganal): P against IG, E against J, the mainsail's and foretriangle's
// aspect ratios, the mast height against LOA, ISP against IG, the
// mainsail girths against a triangle on P and E, the headsails' LP against
// J, the spinnakers' foot against the tack distance, and the rated areas
// riganal computed (areas; null: not checked) against the triangles of the
// mainsail and foretriangle dimensions. loa_m 0: unknown.
std::vector<std::string> RigPlausibility(const orc::v1::Boat& boat, double loa_m,
                                         const orc::v1::RatedAreas* areas,
                                         const std::string& boat_path);

// What lpp found of the hull, for the hull-side checks.
struct HullFacts {
  double loa_m = 0;
  double bmax_m = 0;
  double lsm0_m = 0;
  double light_displacement_kg = 0;  // measurement trim
  double default_crew_kg = 0;        // eq 4.1
  double crew_count = 0;             // the crew weight used, in persons of the rule's weight
  double gm_m = 0;                   // measurement trim (0: no inclining test)
  double vcg_m = 0;                  // light ship, hull frame z
  double g_depth_m = 0;              // depth of the light ship's G below its waterline
  double tmax_m = 0;                 // deepest point below the measurement waterline
  double g_below_sheer_m = 0;        // lowest sheer above G
  double lps_rad = 0;
};
HullFacts HullFactsOf(const orc::v1::Lpp& lpp);

// The boat's crew and stability against the hull (lpp): the declared crew
// against the light displacement and the default crew of eq 4.1, the
// displacement against the length, the inclining readings against each
// other, the light ship's G against the hull (too deep, above the deck), GM against the beam, and
// the limit of positive stability.
std::vector<std::string> HullPlausibility(const orc::v1::Boat& boat, const HullFacts& hull,
                                          const std::string& boat_path);

}  // namespace orc::boat
