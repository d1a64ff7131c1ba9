// A boat without spinnakers (5.2.2's "No Spinnaker" configuration): the
// sample cr10 with its spinnaker taken off the boat file. riganal gives it
// the jib downwind, and vpp-solve sails it from 60 degrees TWA and chooses
// it where it is faster than the main and genoa.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/rig/lpp_adapter.h"
#include "lib/rig/riganal.h"
#include "lib/rig/sail_inventory.h"
#include "lib/rules/rules.h"
#include "lib/vpp/vpp_solve.h"
#include "tests/support/sample_stages.h"

namespace orc::vpp {
namespace {

using units::Degrees;
using units::KnotsToMs;

TEST(NoSpinnaker, TheJibDownwindIsSailedOffTheWind) {
  const auto& rules = rules::DefaultRules().rules;
  const auto& cr10 = orc::testing::SampleBoatStages("cr10");
  orc::v1::Boat boat = cr10.boat;
  boat.mutable_sails()->clear_spinnakers();
  const rig::HullInputs hull = rig::HullInputsFromLpp(cr10.lpp, rig::MizzenMastX(boat));
  const orc::v1::RigAnalysis rig = rig::RunRiganal({}, boat, hull, rules.rig()).rig;
  ASSERT_EQ(rig.configurations_size(), 2);
  ASSERT_EQ(rig.configurations(1).kind(), orc::v1::CONFIGURATION_KIND_JIB_DOWNWIND);

  VppSolveOptions options;
  options.polar.tws_ms = {KnotsToMs(8), KnotsToMs(12)};
  const VppSolveResult r =
      RunVppSolve(options, {&cr10.lpp, &rig, &boat, "lpp.pb", "rig.pb"}, rules);
  ASSERT_EQ(r.polar.configurations_size(), 2);
  EXPECT_TRUE(r.polar.configurations(1).non_spinnaker());
  for (const auto& wind : r.polar.winds()) {
    const double tws_kt = units::MsToKnots(wind.tws_ms());
    // Sailed only from 60 degrees (rules jib.jib_downwind_min_twa_deg).
    for (const auto& cp : wind.configurations()) {
      if (cp.configuration() != 1) continue;
      ASSERT_GT(cp.points_size(), 0) << tws_kt;
      for (const auto& p : cp.points()) EXPECT_GE(Degrees(p.twa_rad()), 60 - 1e-9) << tws_kt;
    }
    // The best polar: main and genoa close-hauled, the jib downwind on the
    // run, where the genoa sheeted in blankets behind the main.
    EXPECT_EQ(wind.configuration(0), 0) << tws_kt;
    EXPECT_EQ(wind.configuration(wind.twa_rad_size() - 1), 1) << tws_kt;
    EXPECT_GT(wind.run().vmg_ms(), 0) << tws_kt;
  }
}

}  // namespace
}  // namespace orc::vpp
