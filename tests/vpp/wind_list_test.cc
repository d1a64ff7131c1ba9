// The polar does not depend on where the optimiser started: not on which
// other wind speeds are solved with it (each wind's survey starts from the
// one before), nor on the neighbour an angle was started from. A slower
// equilibrium or a slower branch of optima that one start lands on is
// mended from the angles around it (the polar solver's RetryDips).
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "lib/solver/optimizer.h"
#include "lib/vpp/models.h"
#include "lib/vpp/vpp_solve.h"
#include "tests/support/sample_stages.h"

namespace orc::vpp {
namespace {

using units::Degrees;
using units::KnotsToMs;
using units::MsToKnots;
using units::Radians;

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

// The wind speeds 10, 20 and 24 kt against the whole list: every speed of
// the best polar to 1e-5 (0.1 s/NM is 2e-4 at 500 s/NM), the beat and run
// VMG to 1e-5. Found with the sail tables piecewise linear: dss10 at 24 kt
// after 10 and 20 kt (not 22) at 10-13 kt at 92-94 deg, its neighbours at
// 19-20 kt (mended by RetryDips); cr10 at 24 kt 66 deg 6.7e-4 slower, an
// optimum at a kink of its tables (gone with the monotone cubic); dss10's
// run VMG at 24 kt 3.6e-4 slower (7.6e-3 at 22 kt after 14 kt), where its
// DSS foil's lift righted the boat downwind and the heeled problem held it
// at zero heel with the crew to leeward and the lift cut (mended by the
// optimiser's upright problem there). foil9 is left out: at 12-14 kt it
// still depends on the start by up to 1e-3 (issue 8).
TEST(WindList, TheOtherWindSpeedsDoNotMoveAPolar) {
  for (const char* name : {"cr10", "wb12", "sb8", "dss10"}) {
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
        EXPECT_NEAR(w.speed_ms(i), same->speed_ms(i), 1e-5 * same->speed_ms(i))
            << name << " " << MsToKnots(w.tws_ms()) << " kt " << Degrees(w.twa_rad(i)) << " deg";
      }
      EXPECT_NEAR(w.beat().vmg_ms(), same->beat().vmg_ms(), 1e-5 * same->beat().vmg_ms());
      EXPECT_NEAR(w.run().vmg_ms(), same->run().vmg_ms(), 1e-5 * same->run().vmg_ms());
    }
  }
}

// Upwind in a breeze the optimum has two branches (cb11 at 22 kt: heel
// 20.8 and 23.2 deg, reef 0.69 and 0.79); the polar's point at 42 deg had
// been on the slower, 3.3e-3 below the optimum continued from 40 deg. Each
// point of the main and jib at 20 and 22 kt, 38-60 deg, is at least as fast
// as the optimum continued along the angles from 38 deg, to 1e-5.
TEST(WindList, NoAngleIsSlowerThanItsNeighbourFindsIt) {
  for (const char* name : {"cb11", "fw11"}) {
    const auto& s = orc::testing::SampleBoatStages(name);
    const VppSolveInputs in{&s.lpp, &s.rig, &s.boat, "lpp.pb", "rig.pb"};
    const VppModels models(in, rules::DefaultRules().rules, {});
    const orc::v1::Polar polar = Solve(name, {20, 22});
    for (const auto& w : polar.winds()) {
      const double tws_kt = MsToKnots(w.tws_ms());
      solver::Optimum last;
      for (double deg = 38; deg <= 60 + 1e-9; deg += 2) {
        const solver::Optimum o = solver::MaximizeSpeed(
            models.model(0, 0), {w.tws_ms(), Radians(deg)}, last.ok() ? &last : nullptr);
        if (!o.ok()) continue;
        last = o;
        for (const auto& cp : w.configurations()) {
          if (cp.configuration() != 0) continue;
          for (const auto& p : cp.points()) {
            if (std::fabs(Degrees(p.twa_rad()) - deg) > 1e-9) continue;
            EXPECT_GE(p.speed_ms(), (1 - 1e-5) * o.equilibrium.motion.speed_ms)
                << name << " " << tws_kt << " kt " << deg << " deg";
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace orc::vpp
