// Coefficient sets (5.2.1, 5.2.2, 5.2.5): eq 5.5, the matrices of Tables 5.3
// and 5.6, the credits of Tables 5.4 and 5.7, and Table 5.11.
#include "lib/rig/coefficients.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "tests/rig/test_rules.h"

namespace orc::rig {
namespace {

orc::v1::Stays Stays(orc::v1::Adjustment backstay, int runners, orc::v1::Adjustment forestay,
                     orc::v1::ForestayEnd end = orc::v1::FORESTAY_END_UNSPECIFIED) {
  orc::v1::Stays s;
  s.set_backstay(backstay);
  s.set_running_backstay_pairs(runners);
  if (runners > 0) s.set_running_backstays(orc::v1::ADJUSTMENT_ADJUSTABLE);
  s.mutable_forestay()->set_adjustment(forestay);
  s.mutable_forestay()->set_adjusted_at(end);
  return s;
}

TEST(Coefficients, FractionalityCoefficient) {
  const auto& m = Rules().mainsail();
  EXPECT_DOUBLE_EQ(Fcoef(1.0, m), 0);        // masthead
  EXPECT_DOUBLE_EQ(Fcoef(1.05, m), 0);       // jib head above the mainsail: max(0, ...)
  EXPECT_NEAR(Fcoef(1 / 1.3, m), 1, 1e-12);  // sin(pi/0.6 x 0.3) = 1
  EXPECT_NEAR(Fcoef(0.6, m), 1, 1e-12);      // capped at 0.3
  // eq 5.5 at fractionality 0.9: sqrt(sin(pi / 0.6 x (1/0.9 - 1))) = 0.741289.
  EXPECT_NEAR(Fcoef(0.9, m), std::sqrt(std::sin(std::numbers::pi / 0.6 * (1 / 0.9 - 1))), 1e-12);
}

TEST(Coefficients, MatricesOfTables53And56) {
  using orc::v1::ADJUSTMENT_ADJUSTABLE;
  using orc::v1::ADJUSTMENT_FIXED;
  using orc::v1::ADJUSTMENT_NONE;
  const auto L = orc::v1::MATRIX_SET_LOW, M = orc::v1::MATRIX_SET_MEDIUM,
             H = orc::v1::MATRIX_SET_HIGH;
  // No backstay: L, L; with the forestay adjustable forward: main L, jib H.
  EXPECT_EQ(MainsailMatrixSet(Stays(ADJUSTMENT_NONE, 0, ADJUSTMENT_FIXED)).set, L);
  EXPECT_EQ(JibMatrixSet(Stays(ADJUSTMENT_NONE, 0, ADJUSTMENT_FIXED)).set, L);
  const auto fwd = Stays(ADJUSTMENT_NONE, 0, ADJUSTMENT_ADJUSTABLE, orc::v1::FORESTAY_END_FORWARD);
  EXPECT_EQ(MainsailMatrixSet(fwd).set, L);
  EXPECT_EQ(JibMatrixSet(fwd).set, H);
  // Backstay only, forestay from aft: M, M; from aft and forward: main M, jib H.
  const auto aft =
      Stays(ADJUSTMENT_ADJUSTABLE, 0, ADJUSTMENT_ADJUSTABLE, orc::v1::FORESTAY_END_AFT);
  EXPECT_EQ(MainsailMatrixSet(aft).set, M);
  EXPECT_EQ(JibMatrixSet(aft).set, M);
  const auto both =
      Stays(ADJUSTMENT_ADJUSTABLE, 0, ADJUSTMENT_ADJUSTABLE, orc::v1::FORESTAY_END_FORWARD_AND_AFT);
  EXPECT_EQ(MainsailMatrixSet(both).set, M);
  EXPECT_EQ(JibMatrixSet(both).set, H);
  // Running backstays only with a fixed forestay: the warning cells (L, H).
  const auto runners = Stays(ADJUSTMENT_NONE, 1, ADJUSTMENT_FIXED);
  EXPECT_EQ(MainsailMatrixSet(runners).set, L);
  EXPECT_FALSE(MainsailMatrixSet(runners).warning.empty());
  EXPECT_EQ(JibMatrixSet(runners).set, H);
  // Two or more backstays: H, H; an adjustable inner forestay makes the
  // mainsail H on its own.
  EXPECT_EQ(MainsailMatrixSet(Stays(ADJUSTMENT_FIXED, 1, ADJUSTMENT_FIXED)).set, H);
  EXPECT_EQ(JibMatrixSet(Stays(ADJUSTMENT_FIXED, 1, ADJUSTMENT_FIXED)).set, H);
  auto inner = Stays(ADJUSTMENT_NONE, 0, ADJUSTMENT_FIXED);
  inner.set_inner_forestay(ADJUSTMENT_ADJUSTABLE);
  EXPECT_EQ(MainsailMatrixSet(inner).set, H);
  EXPECT_EQ(JibMatrixSet(inner).set, L);
}

TEST(Coefficients, MainsailSets) {
  const auto& m = Rules().mainsail();
  // 2026: the low set whatever the rig, here at 28 degrees (index 4).
  const auto rs = MainsailCoefficients(m, orc::v1::COEFFICIENT_SCHEME_RS_2026,
                                       orc::v1::MATRIX_SET_HIGH, 1, false);
  EXPECT_DOUBLE_EQ(rs.cl(4), 1.34698);
  EXPECT_DOUBLE_EQ(rs.cd(4), 0.03259);
  EXPECT_NEAR(rs.awa_rad(4), units::Radians(28), 1e-15);
  EXPECT_DOUBLE_EQ(rs.kp(), 0.01379);
  // Rig matrix: H = (low + high_old)/2, M = low (1 - f/2) + H f/2.
  const auto h = MainsailCoefficients(m, orc::v1::COEFFICIENT_SCHEME_RIG_MATRIX,
                                      orc::v1::MATRIX_SET_HIGH, 1, false);
  EXPECT_NEAR(h.cl(4), 0.5 * (1.34698 + 1.42681), 1e-12);
  const auto med = MainsailCoefficients(m, orc::v1::COEFFICIENT_SCHEME_RIG_MATRIX,
                                        orc::v1::MATRIX_SET_MEDIUM, 0.5, false);
  EXPECT_NEAR(med.cl(4), 1.34698 * 0.75 + 0.5 * (1.34698 + 1.42681) * 0.25, 1e-12);
  // Table 5.4: low-tech cloth takes 0.0284 off CL and adds 0.0028 to CD0 at 28 degrees.
  const auto lt = MainsailCoefficients(m, orc::v1::COEFFICIENT_SCHEME_RS_2026,
                                       orc::v1::MATRIX_SET_LOW, 0, true);
  EXPECT_NEAR(lt.cl(4), 1.34698 - 0.0284, 1e-12);
  EXPECT_NEAR(lt.cd(4), 0.03259 + 0.0028, 1e-12);
  EXPECT_NEAR(lt.cl(6), 1.26724, 1e-12);  // no credit at 90 degrees
}

TEST(Coefficients, JibSetsAndRollerFurling) {
  const auto& j = Rules().jib();
  // eq 5.9: medium = low fcoef + high (1 - fcoef), at 15 degrees (index 1).
  const auto med = JibCoefficients(j, orc::v1::COEFFICIENT_SCHEME_RIG_MATRIX,
                                   orc::v1::MATRIX_SET_MEDIUM, 0.25, false, false);
  EXPECT_NEAR(med.cl(1), 1.0 * 0.25 + 1.1 * 0.75, 1e-12);
  // Table 5.7: roller furling takes 0.10 off CL at 15 degrees; a low-tech
  // jib 33 % of that.
  const auto rf = JibCoefficients(j, orc::v1::COEFFICIENT_SCHEME_RS_2026, orc::v1::MATRIX_SET_HIGH,
                                  0, true, true);
  EXPECT_NEAR(rf.cl(1), 1.0 - 0.10 - 0.33 * 0.10, 1e-12);
  EXPECT_DOUBLE_EQ(rf.cd(1), 0.032);  // the drag part is eq 5.10's, in vpp-solve
  const auto drag = RollerFurlingDrag(j, true, true, 1.4);
  EXPECT_NEAR(drag.dcd0_max(4), 1.33 * 0.0051, 1e-12);
  EXPECT_DOUBLE_EQ(drag.overlap_full(), 1.4);
  EXPECT_DOUBLE_EQ(drag.overlap_span(), 0.6);
  EXPECT_EQ(RollerFurlingDrag(j, false, false, 1.4).dcd0_max_size(), 0);
}

TEST(Coefficients, FlyingHeadsailTable) {
  const auto& f = Rules().flying_headsail();
  // At a column, the column (27 degrees, index 3: cl_500 1.500, cd0_500 0.037).
  const auto c500 = FlyingHeadsailCoefficients(f, 0.5, false);
  EXPECT_NEAR(c500.cl(3), 1.500, 1e-12);
  EXPECT_NEAR(c500.cd(3), 0.037, 1e-12);
  EXPECT_NEAR(c500.kp(), 0.016, 1e-12);
  // Half way between 0.675 and 0.800 at 90 degrees (index 14): cl 0.960 and 1.077.
  const auto mid = FlyingHeadsailCoefficients(f, 0.7375, false);
  EXPECT_NEAR(mid.cl(14), 0.5 * (0.960 + 1.077), 1e-12);
  // Held outside the table; battens multiply by kcl, kcd (1.055, 0.830 at 27).
  EXPECT_NEAR(FlyingHeadsailCoefficients(f, 0.40, false).cl(3), 1.500, 1e-12);
  const auto battened = FlyingHeadsailCoefficients(f, 0.5, true);
  EXPECT_NEAR(battened.cl(3), 1.055 * 1.500, 1e-12);
  EXPECT_NEAR(battened.cd(3), 0.830 * 0.037, 1e-12);
}

}  // namespace
}  // namespace orc::rig
