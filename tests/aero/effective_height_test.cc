// The effective rig height of 5.4.3 (eqs 5.42-5.45) with kheff of Figure
// 5.15 (the public 2023 trace, a stand-in).
#include "lib/aero/effective_height.h"

#include <gtest/gtest.h>

#include "lib/core/units.h"
#include "tests/aero/test_configurations.h"

namespace orc::aero {
namespace {

using units::Radians;

using testing::Constants;

TEST(EffectiveSpan, Eq542HandWorked) {
  const auto& r = Constants().effective_span;
  // "Approximately 1.10 with a masthead rig, 150 % overlap and roach 0.2":
  // 1.1 + 0.5 (0.68 + 0.31 + 0.1125 - 1.1) = 1.10125.
  EXPECT_NEAR(EffectiveSpanCorrection(0.2, 1.0, 1.5, r), 1.10125, 1e-15);
  // Fractional (0.9), no headsail, roach 0.2: 1.1 + 0.5 (0.68 + 0.279 - 1.1).
  EXPECT_NEAR(EffectiveSpanCorrection(0.2, 0.9, 0.0, r), 1.0295, 1e-15);
  // Roach: 0.08 per unit.
  EXPECT_NEAR(EffectiveSpanCorrection(0.45, 1.0, 1.5, r), 1.10125 + 0.02, 1e-15);
}

TEST(EffectiveSpan, KheffTrace) {
  const Table1D& k = Constants().kheff;
  EXPECT_DOUBLE_EQ(k(Radians(20)), 1.4513);  // the text's 1.45 at 20 degrees
  EXPECT_DOUBLE_EQ(k(Radians(80)), 0.800);   // and 0.80 at 80
  EXPECT_DOUBLE_EQ(k(Radians(120)), 0.800);  // held beyond
  EXPECT_DOUBLE_EQ(k(0), 1.0);
  // Between the points the monotone cubic (Fritsch and Carlson): at 22.5,
  // halfway from the peak at 20 (slope 0) to 1.365 at 25, whose slope is the
  // harmonic mean of its chords to 20 and to 30 (1.248), per degree.
  const double c1 = (1.365 - 1.4513) / 5, c2 = (1.248 - 1.365) / 5;
  const double m25 = 2 / (1 / c1 + 1 / c2);
  EXPECT_NEAR(k(Radians(22.5)), 0.5 * (1.4513 + 1.365) - 0.125 * 5 * m25, 1e-14);
}

TEST(EffectiveHeight, JibSpinnakerAndBlend) {
  AeroConfiguration c = testing::SingleSail();
  c.effective_height = {0, 0.2, 1.5, 14};
  c.rig = {12, 1.5, 13.5, 1};  // masthead: fractionality 1
  const ReducedPlan full = ReducePlan(c, 2, Constants().min_jib_overlap);
  // Jib model at 20 degrees: 1.10125 x 1.4513 x (13.5 + 1).
  const double jib = 1.10125 * 1.4513 * 14.5;
  EXPECT_NEAR(EffectiveHeight(c, full, Radians(20), Constants()), jib, 1e-12);
  // Spinnaker model: heff_height_max_spi x reef.
  c.effective_height.spinnaker_weight = 1;
  c.depowering = Depowering::kReef;
  c.min_reef = 0.7;
  const ReducedPlan reefed = ReducePlan(c, 0.9, Constants().min_jib_overlap);
  EXPECT_NEAR(EffectiveHeight(c, reefed, Radians(20), Constants()), 14 * 0.9, 1e-13);
  EXPECT_NEAR(EffectiveHeight(c, reefed, Radians(150), Constants()), 14 * 0.9, 1e-13);
  // A headsail set flying halfway between: the mean of the two models, the
  // jib model on the reefed plan (b x reef + HBI).
  c.effective_height.spinnaker_weight = 0.5;
  const double jib_reefed = 1.10125 * 1.4513 * (0.9 * 13.5 + 1);
  EXPECT_NEAR(EffectiveHeight(c, reefed, Radians(20), Constants()),
              0.5 * jib_reefed + 0.5 * 14 * 0.9, 1e-12);
}

}  // namespace
}  // namespace orc::aero
