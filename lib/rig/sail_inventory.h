#pragma once

#include "lib/lpp/boat_inputs.h"
#include "proto/boat.pb.h"
#include "proto/rules_rig.pb.h"

namespace orc::rig {

// The sail areas of the inventory that the sail weights of eq 4.6 take
// (lpp): the largest mainsail (eq 5.2), jib (eq 5.8), spinnaker (eq 5.12) and
// mizzen, and the total area and number of the headsails set flying (eq
// 5.23, or 0.94 eq 5.24 for a legacy sail). Measured areas, from the boat
// file alone: no MDL excess (it needs the righting moment) and no defaults.
struct InventoryAreas {
  double main_m2 = 0;
  double jib_m2 = 0;
  double spinnaker_m2 = 0;
  double mizzen_m2 = 0;
  double flying_headsails_m2 = 0;  // A_tothsf
  int flying_headsails = 0;        // nhsf
};
InventoryAreas InventoryAreasOf(const orc::v1::Boat& boat, const orc::v1::RigRules& rules);

// The same areas as lpp's sail weights take them (eq 4.6): lpp runs before
// riganal, and takes the rated areas from riganal's formulas.
lpp::SailAreas SailAreasForLpp(const orc::v1::Boat& boat, const orc::v1::RigRules& rules);

}  // namespace orc::rig
