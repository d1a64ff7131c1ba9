// The polar at one wind speed does not depend on which other wind speeds
// are solved with it (each wind's survey starts from the one before): a
// false, slower equilibrium that one start lands on is mended from the
// angles around it (the polar solver's RetryDips).
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "lib/vpp/vpp_solve.h"
#include "tests/support/sample_stages.h"

namespace orc::vpp {
namespace {

using units::Degrees;
using units::KnotsToMs;
using units::MsToKnots;

orc::v1::Polar Solve(const std::string& name, std::vector<double> tws_kt) {
  const auto& s = orc::testing::SampleBoatStages(name);
  VppSolveOptions options;
  if (!tws_kt.empty()) {
    options.polar.tws_ms.clear();
    for (double t : tws_kt) options.polar.tws_ms.push_back(KnotsToMs(t));
  }
  return RunVppSolve(options, {&s.lpp, &s.rig, &s.boat, "lpp.pb", "rig.pb"},
                     rules::DefaultRules().rules)
      .polar;
}

// dss10 at 24 kt after 10 and 20 kt (not 22) found 10-13 kt at 92-94 deg,
// its neighbours 19-20 kt. 2e-3: a second equilibrium is tens of per cent
// away, while the optima at the models' kinks still differ by up to 7e-4
// with the start (cr10 at 24 kt, 66 deg), short of the 1e-5 the optimiser
// aims at.
TEST(WindList, TheOtherWindSpeedsDoNotMoveAPolar) {
  for (const char* name : {"dss10", "cr10"}) {
    const orc::v1::Polar all = Solve(name, {});
    const orc::v1::Polar some = Solve(name, {10, 20, 24});
    for (const auto& w : some.winds()) {
      const orc::v1::WindPolar* same = nullptr;
      for (const auto& a : all.winds()) {
        if (std::fabs(a.tws_ms() - w.tws_ms()) < 1e-9) same = &a;
      }
      ASSERT_NE(same, nullptr);
      ASSERT_EQ(same->twa_rad_size(), w.twa_rad_size()) << name << " " << MsToKnots(w.tws_ms());
      for (int i = 0; i < w.twa_rad_size(); ++i) {
        EXPECT_NEAR(w.speed_ms(i), same->speed_ms(i), 2e-3 * same->speed_ms(i))
            << name << " " << MsToKnots(w.tws_ms()) << " kt " << Degrees(w.twa_rad(i)) << " deg";
      }
      EXPECT_NEAR(w.beat().vmg_ms(), same->beat().vmg_ms(), 1e-5 * same->beat().vmg_ms());
      EXPECT_NEAR(w.run().vmg_ms(), same->run().vmg_ms(), 1e-5 * same->run().vmg_ms());
    }
  }
}

}  // namespace
}  // namespace orc::vpp
