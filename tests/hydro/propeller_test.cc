#include "lib/hydro/propeller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "tests/hydro/sysser_boat.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroPropellerRules& PropellerRules() {
  return rules::DefaultRules().rules.hydro().propeller();
}

constexpr double kPropellerExact = 1e-12;  // m^2: the same arithmetic by hand

// The fixture's folding two-blade propeller on a shaft: PRD 0.40, PHD 0.08,
// PHL 0.15, PSD 0.025, ESL 0.60, PSA 10 deg, ST1 0.25, ST2 0.10, ST4 0.05,
// ST5 0.20 (m).
PropellerData Shaft() { return testing::SysserLike().propeller; }

// Eq 6.17 by hand: sin 10 deg = 0.173648, sin^3 = 0.0052361;
// IPA = 0.0452361 x [0.025 (0.60 - 0.10 - 0.15) + 0.05 (0.10 + 0.15)]
//     + 0.03 x 0.25 x (0.20 - 0.025) = 0.0452361 x 0.02125 + 0.0013125
//     = 0.00227377.
const double kIpa = (0.04 + std::pow(std::sin(units::Radians(10)), 3)) *
                        (0.025 * (0.60 - 0.10 - 0.15) + 0.05 * (0.10 + 0.15)) +
                    0.03 * 0.25 * (0.20 - 0.025);

TEST(Pipa, ShaftFoldingTwoBlades) {
  // Eq 6.18: IPA + 0.65 (0.9 x 0.08)^2 = IPA + 0.0033696 (PHD below 3.5 PSD).
  EXPECT_NEAR(Pipa(Shaft(), 10, PropellerRules()), kIpa + 0.0033696, kPropellerExact);
}

TEST(Pipa, ShaftFeatheringThreeBladesHubCapped) {
  PropellerData p = Shaft();
  p.type = PropellerType::kFeathering;
  p.blades = 3;
  p.phd_m = 0.20;  // above 4.0 PSD = 0.10: taken as 0.10
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), kIpa + 0.70 * 0.09 * 0.09,
              kPropellerExact);      // eq 6.19
  p.type = PropellerType::kFolding;  // folding: 3.5 PSD = 0.0875
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), kIpa + 0.70 * std::pow(0.9 * 0.0875, 2),
              kPropellerExact);
}

TEST(Pipa, ShaftFoldingFourBlades) {
  PropellerData p = Shaft();
  p.blades = 5;  // "4 blade" line for four or more
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), kIpa + 0.754 * 0.072 * 0.072,
              kPropellerExact);  // eq 6.20
}

TEST(Pipa, ShaftSolidAndShortShaft) {
  PropellerData p = Shaft();
  p.type = PropellerType::kSolid;
  p.blades = 3;
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), kIpa + 0.12 * 0.16, kPropellerExact);  // eq 6.22
  p.blades = 2;
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), kIpa + 0.10 * 0.16, kPropellerExact);  // eq 6.21
  p.blades = 4;
  p.esl_m = 0.35;  // ESL < PRD: halved; IPA changes with ESL
  const double s3 = std::pow(std::sin(units::Radians(10)), 3);
  const double ipa = (0.04 + s3) * (0.025 * (0.35 - 0.25) + 0.05 * 0.25) + 0.0013125;
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), 0.5 * (ipa + 0.144 * 0.16),
              kPropellerExact);  // eq 6.23
}

TEST(Pipa, St4LimitOfEq630) {
  // 4e-5 L^3 - 0.0011 L^2 + 0.0125 L + 0.05: 0.105 at 10 m, 0.125 at 15 m;
  // never below 0.1 nor above 0.2.
  EXPECT_NEAR(St4Limit(10, PropellerRules()), 0.105, kPropellerExact);
  EXPECT_NEAR(St4Limit(15, PropellerRules()), 0.125, kPropellerExact);
  EXPECT_NEAR(St4Limit(2, PropellerRules()), 0.1, kPropellerExact);
  EXPECT_NEAR(St4Limit(25, PropellerRules()), 0.2, kPropellerExact);
}

TEST(Pipa, StrutDrive) {
  PropellerData p = Shaft();
  p.installation = PropellerInstallation::kStrutDrive;
  p.st4_m = 0.15;  // above the limit 0.105 at L = 10 m
  p.blades = 3;
  // Eq 6.25: 0.06 x 0.25 x (0.20 - 0.5 x 0.105) + 0.42 (0.8 x 0.105)^2.
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), 0.06 * 0.25 * (0.2 - 0.0525) + 0.42 * 0.084 * 0.084,
              kPropellerExact);
  p.type = PropellerType::kSolid;
  p.blades = 2;
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), 0.06 * 0.25 * (0.2 - 0.0525) + 0.10 * 0.16,
              kPropellerExact);  // eq 6.27
  p.blades = 4;
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), 0.06 * 0.25 * (0.2 - 0.0525) + 0.144 * 0.16,
              kPropellerExact);  // eq 6.29
  p.type = PropellerType::kFeathering;
  p.blades = 2;
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), 0.06 * 0.25 * (0.2 - 0.0525) + 0.40 * 0.084 * 0.084,
              kPropellerExact);  // eq 6.24
}

TEST(Pipa, ApertureTakesTheLeast) {
  PropellerData p = Shaft();
  p.installation = PropellerInstallation::kInAperture;
  p.apt_m = 0.15;  // 0.15 / 0.4 = 0.375 < PRD 0.40
  p.aph_m = 0.50;  // 0.444
  p.apb_m = 0.20;  // 0.5
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), 0.07 * 0.375 * 0.375, kPropellerExact);  // eq 6.32
  p.apt_m = 0.30;
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), 0.07 * 0.16, kPropellerExact);  // eq 6.31: PRD
}

TEST(Pipa, TractorNoneAndTwin) {
  PropellerData p = Shaft();
  p.installation = PropellerInstallation::kTractor;
  EXPECT_EQ(Pipa(p, 10, PropellerRules()), 0);
  p.installation = PropellerInstallation::kNone;
  EXPECT_EQ(Pipa(p, 10, PropellerRules()), 0);
  p = Shaft();
  p.twin = true;
  EXPECT_NEAR(Pipa(p, 10, PropellerRules()), 2 * (kIpa + 0.0033696), kPropellerExact);  // 6.2.5
}

}  // namespace
}  // namespace orc::hydro
