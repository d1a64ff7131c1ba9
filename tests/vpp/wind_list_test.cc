// The polar does not depend on where the optimiser started: not on which
// other wind speeds are solved with it (each wind's survey starts from the
// one before), nor on the neighbour an angle was started from. A slower
// equilibrium or a slower branch of optima that one start lands on is
// mended from the angles around it (the polar solver's RetryDips).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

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

// Every knot from 2 to 24: each even wind speed starts from the odd one
// below it.
std::vector<double> EveryKnot() {
  std::vector<double> out;
  for (int kt = 2; kt <= 24; ++kt) out.push_back(kt);
  return out;
}

// Other wind lists against the whole one: every speed of the best polar
// at the wind speeds they share to 1e-5 (0.1 s/NM is 2e-4 at 500 s/NM),
// the beat and run VMG to 1e-5. Found with the sail tables piecewise
// linear: dss10 at 24 kt after 10 and 20 kt (not 22) at 10-13 kt at 92-94
// deg, its neighbours at 19-20 kt (mended by RetryDips); cr10 at 24 kt 66
// deg 6.7e-4 slower, an optimum at a kink of its tables (gone with the
// monotone cubic); dss10's run VMG at 24 kt 3.6e-4 slower (7.6e-3 at 22 kt
// after 14 kt), where its DSS foil's lift righted the boat downwind and the
// heeled problem held it at zero heel with the crew to leeward and the
// lift cut (mended by the optimiser's upright problem there). Then rc12's
// Code 0 at 16 kt after 15 kt, 90-96 deg, 5e-4, and maxi20 at 20 kt after
// 10 kt, 78-80 deg, 4.2e-4: an optimum on each side of the heel where the
// keel root meets the wave's trough (mended by solving across the kink,
// BoatModel::HeelKinks); foil9 every knot, at 14 kt 72 deg 1.9e-5, an
// SQP stopped short on a flat ridge of crew and foil lift (mended by the
// SQP's stationarity test). After the hull side area of eq 5.28 was read as
// its integral, foil9 every knot at 12 kt 100 deg on the asymmetric was 0.8
// % slow, between neighbours that were not both faster (mended by taking a
// dip below the chord of the neighbours, not below both), and 4e-5 to 1e-4
// apart at 12 kt 100 and 114 deg and 14 kt 76 deg, every point optimal: held
// upright, its crew is free and the foil's lift alone sets the speed, on a
// maximum so flat that 0.015 of foil CL moves it by 4e-5. foil9 is held to
// 2e-4, the rounding of a certificate's 0.1 s/NM at 500 s/NM; the others to
// 1e-5.
TEST(WindList, TheOtherWindSpeedsDoNotMoveAPolar) {
  struct Case {
    const char* name;
    std::vector<double> list;
    double tolerance = 1e-5;
  };
  const std::vector<Case> cases = {{"cr10", {10, 20, 24}},      {"wb12", {10, 20, 24}},
                                   {"sb8", {10, 20, 24}},       {"dss10", {10, 20, 24}},
                                   {"maxi20", {10, 20, 24}},    {"rc12", {15, 16, 17, 18}},
                                   {"foil9", EveryKnot(), 2e-4}};
  for (const auto& [name, list, tolerance] : cases) {
    const orc::v1::Polar all = Solve(name, {});
    const orc::v1::Polar some = Solve(name, list);
    int compared = 0;
    for (const auto& w : some.winds()) {
      const orc::v1::WindPolar* same = nullptr;
      for (const auto& a : all.winds()) {
        if (std::fabs(a.tws_ms() - w.tws_ms()) < 1e-9) same = &a;
      }
      if (!same) continue;  // not a wind speed of the whole list
      ++compared;
      ASSERT_EQ(same->twa_rad_size(), w.twa_rad_size()) << name << " " << MsToKnots(w.tws_ms());
      for (int i = 0; i < w.twa_rad_size(); ++i) {
        EXPECT_NEAR(w.speed_ms(i), same->speed_ms(i), tolerance * same->speed_ms(i))
            << name << " " << MsToKnots(w.tws_ms()) << " kt " << Degrees(w.twa_rad(i)) << " deg";
      }
      EXPECT_NEAR(w.beat().vmg_ms(), same->beat().vmg_ms(), tolerance * same->beat().vmg_ms())
          << name;
      EXPECT_NEAR(w.run().vmg_ms(), same->run().vmg_ms(), tolerance * same->run().vmg_ms()) << name;
    }
    EXPECT_GE(compared, 1) << name;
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
