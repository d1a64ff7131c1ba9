#include "lib/solver/polar_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "lib/core/error.h"
#include "lib/core/solve1d.h"
#include "lib/core/units.h"
#include "tests/solver/toy_boat.h"

namespace orc::solver {
namespace {

using orc::units::Radians;
using testing::ToyBoat;

// The fastest speed of the closed form at a wind, over flat (unimodal), crew
// full to windward.
double ExactBest(const ToyBoat& boat, double tws, double twa) {
  return MaximizeGolden([&](double flat) { return boat.ExactSpeed(tws, twa, flat, 1.0); }, 0.3, 1.0,
                        1e-9)
      .f;
}

struct TwoConfigurations {
  ToyBoat upwind, downwind;
  std::vector<Configuration> configurations;
  TwoConfigurations() {
    downwind.a = 70;      // more sail area...
    downwind.twa0 = 1.2;  // ...that only draws off the wind
    downwind.lift = 0.05;
    configurations = {{"main + jib",
                       orc::v1::SAIL_SET_KIND_UPWIND,
                       Radians(30),
                       Radians(120),
                       true,
                       {{"", &upwind, {}}}},
                      {"main + spinnaker",
                       orc::v1::SAIL_SET_KIND_SYMMETRIC_SPINNAKER,
                       Radians(80),
                       Radians(180),
                       false,
                       {{"", &downwind, {}}}}};
  }
};

PolarOptions FewWinds() {
  PolarOptions options;
  options.tws_ms = {units::KnotsToMs(6), units::KnotsToMs(16)};
  return options;
}

TEST(PolarSolver, EveryGridPointMatchesTheClosedForm) {
  TwoConfigurations boat;
  PolarSummary summary;
  const PolarOptions options = FewWinds();
  orc::v1::Polar polar = SolvePolar(boat.configurations, options, &summary);
  ASSERT_EQ(polar.configurations_size(), 2);
  ASSERT_EQ(polar.winds_size(), 2);
  EXPECT_EQ(summary.not_converged, 0) << summary.warnings.front();
  EXPECT_EQ(summary.not_optimal, 0);
  for (const auto& wind : polar.winds()) {
    std::set<long> solved;
    for (const auto& cp : wind.configurations()) {
      const ToyBoat& model = cp.configuration() == 0 ? boat.upwind : boat.downwind;
      for (const auto& p : cp.points()) {
        ASSERT_TRUE(p.converged());
        // The SQP ends with steps below 1e-8 of its scaled variables.
        EXPECT_NEAR(p.speed_ms(), ExactBest(model, wind.tws_ms(), p.twa_rad()), 1e-7);
        solved.insert(std::lround(units::Degrees(p.twa_rad()) * 1000));
      }
    }
    // Every grid angle from 30 to 180 degrees and the certificate's angles
    // are solved by some configuration.
    for (int deg = 30; deg <= 180; deg += 2) EXPECT_TRUE(solved.count(deg * 1000)) << deg;
    for (double a : options.fixed_twa_rad) {
      EXPECT_TRUE(solved.count(std::lround(units::Degrees(a) * 1000))) << units::Degrees(a);
    }
  }
}

TEST(PolarSolver, VmgOptimaAndTheBestPolar) {
  TwoConfigurations boat;
  PolarSummary summary;
  orc::v1::Polar polar = SolvePolar(boat.configurations, FewWinds(), &summary);
  for (const auto& wind : polar.winds()) {
    const double tws = wind.tws_ms();
    // Beat: the best v cos(TWA) by a 0.05-degree scan of the closed form.
    double beat = 0, run = 0;
    for (double deg = 25; deg <= 65; deg += 0.05) {
      beat = std::max(beat, ExactBest(boat.upwind, tws, Radians(deg)) * std::cos(Radians(deg)));
    }
    for (double deg = 120; deg <= 180; deg += 0.05) {
      for (const ToyBoat* m : {&boat.upwind, &boat.downwind}) {
        if (m == &boat.upwind && deg > 120) continue;
        run = std::max(run, -ExactBest(*m, tws, Radians(deg)) * std::cos(Radians(deg)));
      }
    }
    // VMG is flat at its optimum: the scan's 0.05 degree step costs ~1e-7
    // relative; the solver finds the optimum with the angle free.
    EXPECT_NEAR(wind.beat().vmg_ms(), beat, 1e-6 * beat);
    EXPECT_NEAR(wind.run().vmg_ms(), run, 1e-6 * run);
    EXPECT_EQ(wind.beat().configuration(), 0);
    EXPECT_EQ(wind.run().configuration(), 1);
    // The best polar runs from the beat to the run angle, increasing, each
    // speed the faster configuration's.
    ASSERT_GE(wind.twa_rad_size(), 40);
    EXPECT_DOUBLE_EQ(wind.twa_rad(0), wind.beat().twa_rad());
    EXPECT_DOUBLE_EQ(wind.twa_rad(wind.twa_rad_size() - 1), wind.run().twa_rad());
    for (int i = 1; i < wind.twa_rad_size(); ++i) {
      EXPECT_GT(wind.twa_rad(i), wind.twa_rad(i - 1));
      EXPECT_LE(wind.twa_rad(i) - wind.twa_rad(i - 1), Radians(2) + 1e-9);
    }
    for (int i = 1; i + 1 < wind.twa_rad_size(); ++i) {
      const double twa = wind.twa_rad(i);
      double best = 0;
      int winner = -1;
      if (twa <= Radians(120) + 1e-9) {
        best = ExactBest(boat.upwind, tws, twa);
        winner = 0;
      }
      if (twa >= Radians(80) - 1e-9 && ExactBest(boat.downwind, tws, twa) > best) {
        best = ExactBest(boat.downwind, tws, twa);
        winner = 1;
      }
      EXPECT_NEAR(wind.speed_ms(i), best, 1e-5);
      EXPECT_EQ(wind.configuration(i), winner);
    }
  }
}

// The toy boat as a main and jib sailing from 30 degrees to max_deg, on its
// own, solved at 10 kt.
orc::v1::Polar MainAndJibAt10Knots(const ToyBoat& boat, double max_deg, PolarSummary* summary) {
  const std::vector<Configuration> configurations{{"main + jib",
                                                   orc::v1::SAIL_SET_KIND_UPWIND,
                                                   Radians(30),
                                                   Radians(max_deg),
                                                   true,
                                                   {{"", &boat, {}}}}};
  PolarOptions options = FewWinds();
  options.tws_ms = {units::KnotsToMs(10)};
  return SolvePolar(configurations, options, summary);
}

TEST(PolarSolver, AConfigurationIsSailedOnlyWhereItDrives) {
  ToyBoat boat;
  boat.twa0 = Radians(40);  // no drive closer than 40 degrees
  PolarSummary summary;
  const orc::v1::Polar polar = MainAndJibAt10Knots(boat, 90, &summary);
  const auto& points = polar.winds(0).configurations(0).points();
  ASSERT_FALSE(points.empty());
  EXPECT_GT(points[0].twa_rad(), Radians(40));
  EXPECT_LE(points[0].twa_rad(), Radians(42) + 1e-9);
  EXPECT_EQ(summary.not_converged, 0);
  EXPECT_GT(polar.winds(0).twa_rad(0), Radians(40));
}

// A boat that cannot point (a tender boat in 24 kt, say) still has a beat:
// its best VMG, wherever it lies below the beam. The closed form's speed
// grows with sin(TWA - twa0), so v cos(TWA) peaks above twa0.
TEST(PolarSolver, ABoatThatCannotPointHasItsBeatWhereItsVmgIsBest) {
  ToyBoat boat;
  boat.twa0 = Radians(66);  // no drive closer than 66 degrees
  PolarSummary summary;
  const orc::v1::Polar polar = MainAndJibAt10Knots(boat, 120, &summary);
  const double tws = polar.winds(0).tws_ms();
  double beat = 0, at = 0;
  for (double deg = 66; deg <= 85; deg += 0.05) {
    const double vmg = ExactBest(boat, tws, Radians(deg)) * std::cos(Radians(deg));
    if (vmg > beat) beat = vmg, at = deg;
  }
  ASSERT_GT(at, 66);
  ASSERT_LT(at, 85);  // an optimum inside the range, not at its end
  // As VmgOptimaAndTheBestPolar: the scan's 0.05 degree step costs ~1e-7.
  EXPECT_NEAR(polar.winds(0).beat().vmg_ms(), beat, 1e-6 * beat);
  EXPECT_NEAR(units::Degrees(polar.winds(0).beat().twa_rad()), at, 0.1);
}

// Of two runs of one configuration (3.4), a run slower than the other by
// more than the run margin everywhere on the survey is sailed on the survey
// only; one within the margin is solved on the fine grid too. The polar is
// the faster run's either way.
TEST(PolarSolver, ARunClearlySlowerOnTheSurveyIsNotSolvedFinely) {
  ToyBoat fast, close, slow;
  close.b = fast.b * 1.0203;  // 1 % slower: sqrt(1.0203) = 1.010
  slow.b = fast.b * 1.108;    // 5 % slower
  auto polar_of = [&](const ToyBoat* other, PolarSummary* summary) {
    std::vector<solver::Run> runs{{"fast", &fast, {}}};
    if (other) runs.push_back({"other", other, {}});
    std::vector<Configuration> configurations{
        {"main + jib", orc::v1::SAIL_SET_KIND_UPWIND, Radians(30), Radians(150), true, runs}};
    PolarOptions options = FewWinds();
    options.tws_ms = {units::KnotsToMs(10)};
    return SolvePolar(configurations, options, summary);
  };
  PolarSummary alone, with_slow, with_close;
  const orc::v1::Polar a = polar_of(nullptr, &alone);
  const orc::v1::Polar b = polar_of(&slow, &with_slow);
  polar_of(&close, &with_close);
  // The survey's angles, 30-150 every 10 degrees, and a beat and a run VMG.
  const long survey = 13 + 2;
  EXPECT_LE(with_slow.points - alone.points, survey);
  EXPECT_GT(with_close.points - alone.points, survey);
  const auto& pa = a.winds(0).configurations(0).points();
  const auto& pb = b.winds(0).configurations(0).points();
  ASSERT_EQ(pa.size(), pb.size());
  for (int i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pb[i].run(), 0) << units::Degrees(pb[i].twa_rad());
    EXPECT_EQ(pb[i].speed_ms(), pa[i].speed_ms()) << units::Degrees(pb[i].twa_rad());
  }
}

// A model that throws at some angles: those points are kept, marked and
// named; the rest of the polar is solved.
class FaultyBoat : public ToyBoat {
 public:
  Residuals Evaluate(const Wind& wind, const Motion& m, std::span<const double> u) const override {
    if (wind.twa_rad > Radians(69) && wind.twa_rad < Radians(71))
      throw InternalError("table lookup out of range");
    return ToyBoat::Evaluate(wind, m, u);
  }
};

TEST(PolarSolver, OneBadPointNeverAbortsThePolar) {
  FaultyBoat boat;
  std::vector<Configuration> configurations{{"main + jib",
                                             orc::v1::SAIL_SET_KIND_UPWIND,
                                             Radians(30),
                                             Radians(150),
                                             true,
                                             {{"", &boat, {}}}}};
  PolarSummary summary;
  PolarOptions options = FewWinds();
  options.tws_ms = {units::KnotsToMs(10)};
  orc::v1::Polar polar = SolvePolar(configurations, options, &summary);
  int bad = 0, good = 0;
  for (const auto& p : polar.winds(0).configurations(0).points()) {
    (p.converged() ? good : bad) += 1;
    if (!p.converged()) {
      EXPECT_NEAR(units::Degrees(p.twa_rad()), 70, 1e-9);
    }
  }
  EXPECT_EQ(bad, 1);
  EXPECT_GT(good, 40);
  ASSERT_EQ(summary.warnings.size(), 1u) << summary.warnings[1];
  EXPECT_NE(summary.warnings[0].find("TWA 70.0 deg: "), std::string::npos) << summary.warnings[0];
  EXPECT_NE(summary.warnings[0].find("table lookup out of range"), std::string::npos)
      << summary.warnings[0];
}

TEST(PolarOptions, DefaultsCoverTheCertificateWinds) {
  PolarOptions options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  ASSERT_EQ(options.tws_ms.size(), 12u);  // 2, 4, ..., 24 kt, with 18 and 2 for GPH
  EXPECT_NEAR(options.tws_ms[8], units::KnotsToMs(18), 1e-12);
  options.twa_step_rad = Radians(5);
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("twa_step_rad"), std::string::npos);
}

}  // namespace
}  // namespace orc::solver
