// The hydro model of every sample-fleet yacht, built from lpp.pb (RunLpp on
// its offsets and boat file), the boat file and rig.pb (RunRiganal), for
// each VPP run of 3.4 the boat has.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"
#include "lib/hydro/adapter.h"
#include "lib/hydro/hydro_model.h"
#include "lib/rules/rules.h"
#include "tests/support/sample_stages.h"

namespace orc::hydro {
namespace {

using Stages = orc::testing::SampleStages;
const Stages& RunStages(const std::string& name) { return orc::testing::SampleBoatStages(name); }

class Fleet : public ::testing::TestWithParam<const char*> {};

TEST_P(Fleet, ModelOfEveryRunIsSound) {
  const Stages& s = RunStages(GetParam());
  const auto& rules = rules::DefaultRules().rules;
  std::vector<HydroRun> runs = {{false, false}};
  if (s.boat.movable_ballast().has_canting_keel()) runs.push_back({true, false});
  for (const auto& b : s.boat.appendages().boards()) {
    if (b.retractable()) runs.push_back({s.boat.movable_ballast().has_canting_keel(), true});
  }
  for (const HydroRun& run : runs) {
    const HydroParameters p = HydroParametersFrom(s.lpp, s.boat, s.rig, run);
    const HydroModel m(p, rules);
    const HullCondition& up = p.conditions.front();
    const double weight =
        rules.hydro().viscous().water_density_kgm3() * units::kGravity * up.canoe_volume_m3;
    SCOPED_TRACE(std::string(GetParam()) + (run.keel_canted ? " canted" : "") +
                 (run.boards_down ? " boards down" : ""));
    // Canoe-body residuary resistance per weight at Fn 0.3, 0.4, 0.5 (LSM1):
    // within the range of the Delft series (0.1-1.5 %, 0.5-5 %, 2-15 %).
    const double bands[][3] = {{0.30, 0.001, 0.015}, {0.40, 0.005, 0.05}, {0.50, 0.02, 0.15}};
    for (const auto& [fn, low, high] : bands) {
      HydroState st;
      st.speed_ms = fn * std::sqrt(units::kGravity * up.lsm1_m);
      st.tws_ms = units::KnotsToMs(12);
      st.twa_rad = units::Radians(90);
      const double rr = m.Evaluate(st).residuary_canoe_n / weight;
      EXPECT_GT(rr, low) << "Fn " << fn;
      EXPECT_LT(rr, high) << "Fn " << fn;
    }
    // Beating at Fn 0.35 with a side force of 6 % of the weight (the
    // righting moment at 22 degrees over the heeling arm of a typical rig):
    // finite, positive components, leeway a few degrees.
    HydroState beat;
    beat.speed_ms = 0.35 * std::sqrt(units::kGravity * up.lsm1_m);
    beat.heel_rad = units::Radians(22);
    beat.side_force_n = 0.06 * weight;
    beat.drive_force_n = 0.3 * beat.side_force_n;
    beat.tws_ms = units::KnotsToMs(14);
    beat.twa_rad = units::Radians(42);
    beat.upwind = true;
    const HydroForces f = m.Evaluate(beat);
    EXPECT_TRUE(std::isfinite(f.total_n));
    EXPECT_GT(f.viscous_canoe_n, 0);
    EXPECT_GT(f.viscous_appendages_n, 0);
    EXPECT_GT(f.induced_n, 0);
    EXPECT_GT(f.added_waves_n, 0);
    EXPECT_GT(units::Degrees(f.induced.leeway_rad), 1);
    EXPECT_LT(units::Degrees(f.induced.leeway_rad), 8);
    EXPECT_GT(f.total_n / weight, 0.01);
    EXPECT_LT(f.total_n / weight, 0.08);
    // Drag rises with speed, upright and heeled, below the RR blending zone
    // of 6.3.2. Inside it the network's share fades to the surfaces' (Figure
    // 6.7, a stand-in), and where the network gives more than the surfaces
    // the total can dip: by 3 % of the drag at most on the sample fleet
    // (rc12, 2.8 % at Fn 0.72 since its offsets carry the true LWL).
    for (double heel : {0.0, 20.0}) {
      HydroState st = beat;
      st.heel_rad = units::Radians(heel);
      st.side_force_n = 0;
      double previous = 0, highest = 0;
      for (double fn = 0.05; fn < 0.8; fn += 0.01) {
        st.speed_ms = fn * std::sqrt(units::kGravity * up.lsm1_m);
        const HydroForces at = m.Evaluate(st);
        const bool blending = at.network_share > 0 && at.network_share < 0.5;
        if (!blending && fn < 0.6) {
          EXPECT_GT(at.total_n, previous) << "heel " << heel << " Fn " << fn;
        }
        EXPECT_GT(at.total_n, 0.97 * highest) << "heel " << heel << " Fn " << fn;
        previous = at.total_n;
        highest = std::max(highest, at.total_n);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SampleFleet, Fleet,
                         ::testing::Values("cb11", "ck15", "cr10", "maxi20", "rc12", "sb8"));

}  // namespace
}  // namespace orc::hydro
