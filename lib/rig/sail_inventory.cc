#include "lib/rig/sail_inventory.h"

#include <algorithm>

#include "lib/rig/headsail.h"
#include "lib/rig/mainsail.h"
#include "lib/rig/spinnaker.h"

namespace orc::rig {

InventoryAreas InventoryAreasOf(const orc::v1::Boat& boat, const orc::v1::RigRules& rules) {
  const auto& rig = boat.rig();
  const auto& sails = boat.sails();
  InventoryAreas a;
  for (const auto& m : sails.mainsails()) {
    a.main_m2 = std::max(a.main_m2, MainsailGirthArea(rig.p_m(), rig.e_m(), GirthsOf(m)));
  }
  for (const auto& m : sails.mizzens()) {
    a.mizzen_m2 = std::max(
        a.mizzen_m2, MainsailGirthArea(rig.mizzen().py_m(), rig.mizzen().ey_m(), GirthsOf(m)));
  }
  for (const auto& h : sails.headsails()) {
    a.jib_m2 = std::max(a.jib_m2, JibArea(HeadsailGirthsOf(h)));
  }
  for (const auto& s : sails.spinnakers()) {
    a.spinnaker_m2 =
        std::max(a.spinnaker_m2, SpinnakerArea(SpinnakerLuff(s), s.sfl_m(), s.shw_m()));
  }
  for (const auto& h : sails.flying_headsails()) {
    a.flying_headsails_m2 += FlyingHeadsailArea(FlyingHeadsailGirths(h, rules.flying_headsail()));
    ++a.flying_headsails;
  }
  return a;
}

lpp::SailAreas SailAreasForLpp(const orc::v1::Boat& boat, const orc::v1::RigRules& rules) {
  const InventoryAreas a = InventoryAreasOf(boat, rules);
  return {a.main_m2, a.jib_m2, a.spinnaker_m2, a.mizzen_m2, a.flying_headsails_m2, a.flying_headsails};
}

}  // namespace orc::rig
