#include "tests/support/sample_stages.h"

#include <map>
#include <mutex>
#include <vector>

#include "lib/boat/boat_file.h"
#include "lib/core/text.h"
#include "lib/lpp/boat_inputs.h"
#include "lib/lpp/lpp.h"
#include "lib/offsets/off_parser.h"
#include "lib/rig/lpp_adapter.h"
#include "lib/rig/riganal.h"
#include "lib/rig/sail_inventory.h"
#include "lib/rules/rules.h"

namespace orc::testing {

const SampleStages& SampleBoatStages(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, SampleStages> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const auto& rules = rules::DefaultRules().rules;
  const std::string dir = std::string(ORC_SOURCE_DIR) + "/pipelines/sample-fleet/" + name + "/";
  SampleStages s;
  s.boat = boat::ReadBoat(dir + "boat.txtpb", rules).boat;
  std::vector<std::string> warnings;
  const orc::v1::Hull hull =
      offsets::ParseOffsetFile(ReadFileBytes(dir + "boat.off"), dir + "boat.off", &warnings);
  const lpp::LppInputs in =
      lpp::InputsFromBoat(s.boat, rig::InventoryAreasOf(s.boat, rules.rig()), name, rules.lpp());
  s.lpp = lpp::RunLpp(hull, dir + "boat.off", in, lpp::LppOptions{}, rules.lpp()).lpp;
  const rig::HullInputs h = rig::HullInputsFromLpp(s.lpp, rig::MizzenMastX(s.boat));
  s.rig = rig::RunRiganal({}, s.boat, h, rules.rig()).rig;
  return cache.emplace(name, std::move(s)).first->second;
}

}  // namespace orc::testing
