// The sail-set coefficients (eqs 5.36-5.41), the twist function (eq 5.40)
// and the total coefficients with f_cdmult (eqs 5.46-5.48), hand-worked.
#include "lib/aero/sail_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/aero/aero_constants.h"
#include "lib/core/units.h"
#include "tests/aero/test_configurations.h"

namespace orc::aero {
namespace {

using testing::Constants;

// A mainsail (30 m^2, CL 1.3, CD0 0.03, KPP 0.0138, 6 m) and a jib (35 m^2,
// CL 1.45, CD0 0.04, KPP 0.016, 4 m), unblanketed; A_ref 65.
std::vector<SailTerm> Pair() {
  return {{1.3, 0.03, 0.0138, 30, 6, false}, {1.45, 0.04, 0.016, 35, 4, true}};
}

TEST(SailSet, CollectiveCoefficientsHandWorked) {
  const SailSetCoefficients s = CombineSails(Pair(), 65);
  EXPECT_NEAR(s.cl_max, (1.3 * 30 + 1.45 * 35) / 65, 1e-15);    // eq 5.36: 1.38077
  EXPECT_NEAR(s.cd0_max, (0.03 * 30 + 0.04 * 35) / 65, 1e-15);  // eq 5.37: 0.035385
  // eq 5.41: KPP = sum KPP_i CL_i^2 A_i / (A_ref CL_max^2) = 0.0151469.
  const double cl_max = (1.3 * 30 + 1.45 * 35) / 65;
  EXPECT_NEAR(s.Kpp(),
              (0.0138 * 1.3 * 1.3 * 30 + 0.016 * 1.45 * 1.45 * 35) / (65 * cl_max * cl_max), 1e-15);
  // eq 5.39: heights weighted by |(CL_i, CD_i)| A_i: 4.86902.
  const double w_main = std::hypot(1.3, 0.03) * 30, w_jib = std::hypot(1.45, 0.04) * 35;
  EXPECT_NEAR(s.zce_m, (6 * w_main + 4 * w_jib) / (w_main + w_jib), 1e-14);
  // f_cdj: the jib's share of the parasitic drag, 1.4 / 2.3.
  EXPECT_NEAR(s.fcdj, 1.4 / 2.3, 1e-15);
}

TEST(SailSet, BlanketingAndAreaWeightTheSails) {
  // Halving the jib's weight (bk 0.5) is the same as halving its area.
  std::vector<SailTerm> half = Pair();
  half[1].weight_m2 = 17.5;
  const SailSetCoefficients s = CombineSails(half, 65);
  EXPECT_NEAR(s.cl_max, (1.3 * 30 + 1.45 * 17.5) / 65, 1e-15);
  EXPECT_NEAR(s.fcdj, 0.7 / 1.6, 1e-15);
}

TEST(SailSet, CentreOfEffortIsAWeightedMeanOfTheHeights) {
  // A sail with negative lift (the mainsail at 180 degrees) and one with
  // positive: the printed denominator of eq 5.39, A_ref |(CL_max, CD0_max)|,
  // would give a height above both sails; the weighted mean stays between.
  const std::vector<SailTerm> opposed = {{-0.8, 0.2, 0, 30, 6, false}, {1.0, 0.1, 0, 30, 4, false}};
  const SailSetCoefficients s = CombineSails(opposed, 60);
  EXPECT_GT(s.zce_m, 4);
  EXPECT_LT(s.zce_m, 6);
  const double w1 = std::hypot(-0.8, 0.2) * 30, w2 = std::hypot(1.0, 0.1) * 30;
  EXPECT_NEAR(s.zce_m, (6 * w1 + 4 * w2) / (w1 + w2), 1e-14);
  // With parallel forces the two readings agree.
  const std::vector<SailTerm> parallel = {{1.0, 0.1, 0, 30, 6, false}, {2.0, 0.2, 0, 10, 4, false}};
  const SailSetCoefficients p = CombineSails(parallel, 40);
  const double printed = (6 * std::hypot(1.0, 0.1) * 30 + 4 * std::hypot(2.0, 0.2) * 10) /
                         (40 * std::hypot(p.cl_max, p.cd0_max));
  EXPECT_NEAR(p.zce_m, printed, 1e-14);
}

TEST(SailSet, NoLiftNoWeight) {
  const std::vector<SailTerm> bare = {{0, 0, 0.01, 0, 6, false}, {0, 0, 0.01, 0, 4, false}};
  const SailSetCoefficients s = CombineSails(bare, 60);
  EXPECT_EQ(s.cl_max, 0);
  EXPECT_EQ(s.Kpp(), 0);
  EXPECT_EQ(s.fcdj, 0);
  EXPECT_DOUBLE_EQ(s.zce_m, 5);
  const SailSetTotals t = TotalCoefficients(s, 0.7, 0, 60, 1.035);
  EXPECT_EQ(t.cl, 0);
  EXPECT_EQ(t.cd, 0);
}

TEST(TwistFunction, EndpointsAndHandValue) {
  const auto& r = Constants().twist;
  // flat = 1: no lowering, whatever the rig.
  for (double frac : {0.7, 0.9, 1.0}) {
    for (double overlap : {0.0, 0.9, 1.2, 1.5, 2.0}) EXPECT_EQ(TwistFactor(1, frac, overlap, r), 1);
  }
  // flat 0.6, fractionality 0.9, overlap 1.2:
  // 1 - [0.5 x 0.4 + 0.902 x 0.4 x 0.1] [1 - (1.2 - 0.9) / 0.6] = 0.88196.
  EXPECT_NEAR(TwistFactor(0.6, 0.9, 1.2, r), 0.88196, 1e-15);
  // No overlap (0.9): the full lowering 1 - 0.23608; a 150 % genoa: none.
  EXPECT_NEAR(TwistFactor(0.6, 0.9, 0.9, r), 0.76392, 1e-15);
  EXPECT_EQ(TwistFactor(0.6, 0.9, 1.5, r), 1);
  // The overlap bracket is held within [0, 1].
  EXPECT_NEAR(TwistFactor(0.6, 0.9, 0.0, r), 0.76392, 1e-15);
  EXPECT_EQ(TwistFactor(0.6, 0.9, 2.0, r), 1);
  // A masthead rig (fractionality 1) loses only the flat term.
  EXPECT_NEAR(TwistFactor(0.5, 1.0, 0.9, r), 0.75, 1e-15);
}

TEST(TwistFunction, LowersTheCentreOfEffortAsTheSailsFlatten) {
  const auto& r = Constants().twist;
  double last = 2;
  for (int k = 100; k >= 10; --k) {
    const double t = TwistFactor(k / 100.0, 0.85, 1.1, r);
    EXPECT_LT(t, last);
    last = t;
  }
}

TEST(SailDrag, FcdmultReproducesItsTable) {
  const Table1D& f = Constants().fcdmult;
  const double flat[] = {0.10, 0.20, 0.30, 0.40, 0.50, 0.55, 0.60, 0.65,
                         0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00};
  const double mult[] = {1.06,  1.06,  1.06,  1.06,  1.06,  1.06,  1.055, 1.048,
                         1.035, 1.020, 1.008, 1.002, 1.000, 1.004, 1.06};
  for (size_t i = 0; i < std::size(flat); ++i) EXPECT_DOUBLE_EQ(f(flat[i]), mult[i]) << flat[i];
  // Between its points a monotone cubic: at 0.925 the slopes are 0 at 0.90
  // (the data turn there) and 2 / (1 / 0.08 + 1 / 1.12) at 0.95 (the
  // harmonic mean of the chords), so f = 0.5 (1.000 + 1.004) - 0.125 x
  // 0.05 x 0.149333.
  EXPECT_NEAR(f(0.925), 1.002 - 0.125 * 0.05 * 2 / (1 / 0.08 + 1 / 1.12), 1e-12);
  EXPECT_DOUBLE_EQ(f(0.05), 1.06);  // held below 0.1
}

TEST(SailDrag, TotalCoefficientsHandWorked) {
  const SailSetCoefficients s = CombineSails(Pair(), 65);
  // flat 0.8 (f_cdmult 1.008), heff 12 m:
  // CL = 0.8 CL_max; CD = CD0max [0.8 x 1.008 f_cdj + (1 - f_cdj)]
  //   + (KPP + 65 / (pi 144)) CL_max^2 0.64 x 1.008.
  const SailSetTotals t = TotalCoefficients(s, 0.8, 12, 65, 1.008);
  const double cl_max = (1.3 * 30 + 1.45 * 35) / 65, cd0_max = (0.03 * 30 + 0.04 * 35) / 65;
  const double kpp = (0.0138 * 1.3 * 1.3 * 30 + 0.016 * 1.45 * 1.45 * 35) / (65 * cl_max * cl_max);
  const double fcdj = 1.4 / 2.3, efficiency = kpp + 65 / (units::kPi * 144);  // eq 5.46
  // 1e-15: the same arithmetic (1.10462, 0.226564, 0.158828).
  EXPECT_NEAR(t.cl, 0.8 * cl_max, 1e-15);
  EXPECT_NEAR(
      t.cd,
      cd0_max * (0.8 * 1.008 * fcdj + (1 - fcdj)) + efficiency * cl_max * cl_max * 0.64 * 1.008,
      1e-15);
  EXPECT_NEAR(t.efficiency, efficiency, 1e-15);
  // Induced drag of eq 5.35 is the efficiency's span term times CL^2.
  const double cdi = s.cl_max * s.cl_max * 65 / (units::kPi * 144);
  EXPECT_NEAR(t.efficiency * s.cl_max * s.cl_max, s.kpp_cl2 + cdi, 1e-15);
}

TEST(SailDrag, DragFallsWithFlatAlongTheDepoweringCurve) {
  // Below full power the drag falls as the sails flatten (the f_cdmult
  // rise at flat 1 is the penalty of full power, 5.4.3).
  const SailSetCoefficients s = CombineSails(Pair(), 65);
  double last = 1e9;
  for (int k = 100; k >= 10; --k) {
    const double flat = k / 100.0;
    const double cd = TotalCoefficients(s, flat, 12, 65, Constants().fcdmult(flat)).cd;
    EXPECT_LT(cd, last) << flat;
    last = cd;
  }
}

}  // namespace
}  // namespace orc::aero
