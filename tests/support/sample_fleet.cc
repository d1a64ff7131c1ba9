#include "tests/support/sample_fleet.h"

#include <vector>

#include "lib/boat/boat_file.h"
#include "lib/core/text.h"
#include "lib/lpp/boat_inputs.h"
#include "lib/lpp/lpp.h"
#include "lib/offsets/off_parser.h"
#include "lib/rig/riganal.h"
#include "lib/rig/sail_inventory.h"
#include "lib/rules/rules.h"
#include "tests/support/test_data.h"

namespace orc::testing {

SampleStages RunSampleStages(const std::string& name) {
  const auto& rules = rules::DefaultRules().rules;
  const std::string dir = std::string(ORC_SOURCE_DIR) + "/pipelines/sample-fleet/" + name + "/";
  SampleStages s;
  s.boat = boat::ReadBoat(dir + "boat.txtpb", rules).boat;
  std::vector<std::string> warnings;
  const orc::v1::Hull hull =
      offsets::ParseOffsetFile(ReadFileBytes(dir + "boat.off"), dir + "boat.off", &warnings);
  const rig::InventoryAreas a = rig::InventoryAreasOf(s.boat, rules.rig());
  const lpp::LppInputs in = lpp::InputsFromBoat(
      s.boat, {a.main_m2, a.jib_m2, a.spinnaker_m2, a.mizzen_m2, a.flying_headsails_m2, a.flying_headsails},
      name, rules.lpp());
  s.lpp = lpp::RunLpp(hull, dir + "boat.off", in, lpp::LppOptions{}, rules.lpp()).lpp;
  rig::HullInputs h;
  h.hbi_m = s.lpp.hull().hbi_m();
  h.loa_m = s.lpp.hull().loa_m();
  h.lsm1_m = s.lpp.sailing_trim().lengths().lsm1_m();
  h.bmax_m = s.lpp.hull().bmax_m();
  h.fbav_m = s.lpp.sailing_trim().freeboard_average_m();
  h.hsa0_m2 = s.lpp.sailing_trim().hull_side_area_m2();
  h.rm25_nm = s.lpp.stability().rm25_nm();
  h.crew_arm_m = s.lpp.stability().crew().crew_arm_m();
  h.default_crew_weight_kg = s.lpp.sailing_trim_weights().crew_default_kg();
  s.rig = rig::RunRiganal({}, s.boat, h, rules.rig()).rig;
  return s;
}

}  // namespace orc::testing
