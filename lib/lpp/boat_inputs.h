#pragma once

#include <string>

#include "lib/lpp/inputs.h"
#include "proto/boat.pb.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

// The rated sail areas of the inventory (riganal's formulas, eqs 5.2, 5.8,
// 5.12, 5.23): the caller computes them with rig::InventoryAreasOf (lib/rig
// sits above lpp).
struct SailAreas {
  double main_m2 = 0;
  double jib_m2 = 0;
  double spinnaker_m2 = 0;
  double mizzen_m2 = 0;
  double flying_headsails_m2 = 0;  // A_tothsf
  int flying_headsails = 0;        // nhsf
};

// The LPP inputs of a validated boat file (orc::boat::ReadBoat): afloat
// freeboards (FFM, FAM), water density and inclining test (readings as
// angles or pendulum deflections, or a measured RM@1), declared crew and the
// sportboat's crew arm extension, the mast position SFJ + J for HBI, P and
// BAS with the sail areas for the sail weights, the heeling arm of the
// default RM (eq 4.33), the boards, centreboard and foils of the .DXT data,
// and the movable ballast. source names the file in messages.
LppInputs InputsFromBoat(const orc::v1::Boat& boat, const SailAreas& areas,
                         const std::string& source, const orc::v1::LppRules& rules);

}  // namespace orc::lpp
