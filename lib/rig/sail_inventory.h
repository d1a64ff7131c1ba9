#pragma once

#include <string_view>

#include "lib/lpp/boat_inputs.h"
#include "proto/boat.pb.h"
#include "proto/rules_rig.pb.h"

namespace orc::rig {

// The parts of the rules data InventoryAreasOf reads (legacy flying headsails).
inline constexpr std::string_view kInventoryAreasRulesRead[] = {
    "rig.flying_headsail.legacy_area_factor", "rig.flying_headsail.legacy_hhb_fraction"};

// The sail areas of the inventory that the sail weights of eq 4.6 take, as
// lpp::InputsFromBoat wants them: the largest mainsail (eq 5.2), jib (eq
// 5.8), spinnaker (eq 5.12) and mizzen, and the total area and number of the
// headsails set flying (eq 5.23, or 0.94 eq 5.24 for a legacy sail).
// Measured areas, from the boat file alone: no MDL excess (it needs the
// righting moment) and no defaults.
lpp::SailAreas InventoryAreasOf(const orc::v1::Boat& boat, const orc::v1::RigRules& rules);

}  // namespace orc::rig
