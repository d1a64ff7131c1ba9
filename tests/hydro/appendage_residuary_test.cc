#include "lib/hydro/appendage_residuary.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "lib/rules/rules.h"
#include "tests/hydro/sysser_boat.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroAppendageResiduaryRules& AppendageRules() {
  return rules::DefaultRules().rules.hydro().appendage_residuary();
}

constexpr double kRhoG = 1025 * 9.81;

// Line values of the Figure 6.8 stand-in at Fn 0.4: keel 0.22, bulb 0.11.
TEST(AppendageResiduary, LinesAttenuateLinearlyWithDepth) {
  const AppendageResiduary a(AppendageRules());
  EXPECT_DOUBLE_EQ(a.Line(false, 0.4, 0.945, 9.45), 0.22);  // standard depth 0.1 LSM1
  EXPECT_DOUBLE_EQ(a.Line(true, 0.4, 1.89, 9.45), 0.11);    // 0.2 LSM1
  // 2.5 per LSM1: half at 0.2 LSM1 below the standard depth, zero at 0.4.
  EXPECT_NEAR(a.Line(false, 0.4, 0.945 + 1.89, 9.45), 0.11, 1e-15);
  EXPECT_EQ(a.Line(false, 0.4, 0.945 + 3.8, 9.45), 0.0);
  EXPECT_NEAR(a.Line(false, 0.4, 0.0, 9.45), 0.22 * 1.25, 1e-15);  // shallower: more
}

// The fixture's keel at Fn 0.4, LSM1 9.45 m, strip by strip (depth d,
// chord c, volume V, long-chord reduction r = (1.4175 - c) / 0.945):
//   bulb  d 1.95 c 2.00 V 0.30     bulb line 0.11 (1 - 2.5 x 0.06 / 9.45) = 0.108254   52.249 N
//   2     d 1.71 c 0.95 V 0.017155 keel 0.22 x 0.797619 x r 0.494709 = 0.086810         2.3959 N
//   3     d 1.47 c 1.05 V 0.020956 0.073673                                              2.4839 N
//   4     d 1.23 c 1.15 V 0.025138 0.057580                                              2.3287 N
//   top   d 0.99 c 1.25 V 0.0297   0.038530 (1.25 < 1.5 x 1.05: keel line)               1.8411 N
// each rho g V Fn^2 x line: 61.2986 N.
TEST(AppendageResiduary, KeelByHand) {
  const AppendageResiduary a(AppendageRules());
  const HydroParameters p = testing::SysserLike();
  const auto& keel = p.conditions.front().appendages[0].strips;
  // 6.3.3 strip by strip from the fixture's strips: the bottom strip is a
  // bulb (chord ratio 2.00 / 0.95 >= 1.5), the others take the keel line
  // with the long-chord reduction; the lines of the Figure 6.8 stand-in
  // (0.22 at 0.1 LSM1, 0.11 at 0.2 LSM1) fall by 2.5 per LSM1 of depth (a
  // stand-in). 1e-9 N: the same arithmetic.
  ASSERT_EQ(keel.size(), 5u);
  const double lsm1 = 9.45, fn = 0.4;
  double rr = 0;
  for (size_t i = 0; i < keel.size(); ++i) {
    const AppendageStrip& s = keel[i];
    const bool bulb = i == 0;
    const double standard = (bulb ? 0.2 : 0.1) * lsm1;
    double line = (bulb ? 0.11 : 0.22) * (1 - 2.5 * (s.depth_m - standard) / lsm1);
    if (!bulb) line *= std::clamp((0.15 * lsm1 - s.chord_m) / (0.10 * lsm1), 0.0, 1.0);
    rr += kRhoG * s.volume_m3 * fn * fn * line;
  }
  EXPECT_NEAR(a.KeelRr(keel, fn, lsm1, kRhoG), rr, 1e-9);
  EXPECT_NEAR(rr, 61.2986, 1e-4);
}

TEST(AppendageResiduary, BulbByChordRatio) {
  // LSM1 20 m: chords below 0.05 LSM1 = 1 m are free of the long-chord reduction.
  const AppendageResiduary a(AppendageRules());
  std::vector<AppendageStrip> keel(2);
  for (auto& s : keel) {
    s.volume_m3 = 0.1;
    s.depth_m = 1.0;
    s.chord_m = 0.4;
  }
  const double as_keel = kRhoG * 0.1 * 0.16 * a.Line(false, 0.4, 1.0, 20);
  const double as_bulb = kRhoG * 0.1 * 0.16 * a.Line(true, 0.4, 1.0, 20);
  EXPECT_NEAR(a.KeelRr(keel, 0.4, 20, kRhoG), 2 * as_keel, 1e-9);  // ratio 1.0: keel
  keel[0].chord_m = 0.5;                                           // ratio 1.25: halfway
  EXPECT_NEAR(a.KeelRr(keel, 0.4, 20, kRhoG), 0.5 * as_keel + 0.5 * as_bulb + as_keel, 1e-9);
  keel[0].chord_m = 0.6;  // ratio 1.5: bulb
  EXPECT_NEAR(a.KeelRr(keel, 0.4, 20, kRhoG), as_bulb + as_keel, 1e-9);
  // The long-chord reduction takes the keel line only: a 2.5 m bulb (above
  // 0.15 x 9.45) keeps its bulb line.
  keel[0].chord_m = 2.5;
  EXPECT_NEAR(a.KeelRr(keel, 0.4, 9.45, kRhoG),
              kRhoG * 0.016 * (a.Line(true, 0.4, 1.0, 9.45) + a.Line(false, 0.4, 1.0, 9.45)), 1e-9);
}

TEST(AppendageResiduary, TopStrakeOnTheBulbLine) {
  const AppendageResiduary a(AppendageRules());
  std::vector<AppendageStrip> keel(5);
  for (auto& s : keel) {
    s.volume_m3 = 0.02;
    s.depth_m = 1.0;
    s.chord_m = 0.3;
  }
  const double strip_keel = kRhoG * 0.02 * 0.16 * a.Line(false, 0.4, 1.0, 9.45);
  const double strip_bulb = kRhoG * 0.02 * 0.16 * a.Line(true, 0.4, 1.0, 9.45);
  EXPECT_NEAR(a.KeelRr(keel, 0.4, 9.45, kRhoG), 5 * strip_keel, 1e-9);
  keel[4].chord_m = 0.46;  // above 1.5 x 0.3, still below 0.05 LSM1
  EXPECT_NEAR(a.KeelRr(keel, 0.4, 9.45, kRhoG), 4 * strip_keel + strip_bulb, 1e-9);
}

TEST(AppendageResiduary, LongKeelHasNoneOfItsOwn) {
  const AppendageResiduary a(AppendageRules());
  std::vector<AppendageStrip> keel(5);
  for (auto& s : keel) {
    s.volume_m3 = 0.2;
    s.depth_m = 1.0;
    s.chord_m = 3.0;
  }
  EXPECT_FALSE(a.IsLongKeel(keel, 9.45));          // 3.0 < 0.5 x 9.45
  EXPECT_EQ(a.KeelRr(keel, 0.4, 9.45, kRhoG), 0);  // chord > 0.15 LSM1: negligible
  keel[4].chord_m = 5.0;
  EXPECT_TRUE(a.IsLongKeel(keel, 9.45));
  EXPECT_EQ(a.KeelRr(keel, 0.4, 9.45, kRhoG), 0);
}

}  // namespace
}  // namespace orc::hydro
