#include "lib/rating/da_nmp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/rating/dynamic_allowance.h"
#include "lib/rating/non_manual_power.h"
#include "lib/rating/rated_polar.h"
#include "lib/rules/rules.h"
#include "tests/rating/synthetic_boat.h"
#include "tests/rating/synthetic_polar.h"
#include "tests/rating/test_rules.h"

namespace orc::rating {
namespace {

using units::Radians;

DaNmpInput CruiserRacer() { return orc::testing::SyntheticCruiserRacer(); }

DaMeasures Measures(const DaNmpInput& in) {
  return {in.imsl_m,
          in.volume_m3,
          in.wetted_surface_m2,
          in.beating_sail_area_m2,
          in.running_sail_area_m2,
          in.main_foretriangle_area_m2};
}

double CreditOf(const std::vector<orc::v1::DaRatioCredit>& credits, const std::string& name) {
  for (const auto& c : credits) {
    if (c.name() == name) return c.credit_percent();
  }
  throw std::runtime_error("no credit " + name);
}

TEST(NonManualPower, PenaltyByLengthAndKind) {
  const auto& r = Rules().nmp();
  EXPECT_DOUBLE_EQ(NonManualPowerPenalty(r, 8, true, true).penalty_percent(), 0.3);
  EXPECT_DOUBLE_EQ(NonManualPowerPenalty(r, 10, true, true).penalty_percent(), 0.3);
  EXPECT_DOUBLE_EQ(NonManualPowerPenalty(r, 14, true, true).penalty_percent(), 0.45);
  EXPECT_DOUBLE_EQ(NonManualPowerPenalty(r, 18, true, true).penalty_percent(), 0.6);
  EXPECT_DOUBLE_EQ(NonManualPowerPenalty(r, 25, true, true).penalty_percent(), 0.6);
  EXPECT_DOUBLE_EQ(NonManualPowerPenalty(r, 14, true, false).penalty_percent(), 0.35 * 0.45);
  EXPECT_DOUBLE_EQ(NonManualPowerPenalty(r, 14, false, true).penalty_percent(), 0.65 * 0.45);
  EXPECT_DOUBLE_EQ(NonManualPowerPenalty(r, 14, false, false).penalty_percent(), 0);
}

TEST(DynamicAllowance, CreditsOfEquation320ByHand) {
  const auto credits = DaCredits(Rules().da(), Measures(CruiserRacer()));
  const double vol23 = std::pow(6.0, 2.0 / 3), vol13 = std::pow(6.0, 1.0 / 3);
  auto expected = [](double racer_slope, double racer_incpt, double cruiser_slope,
                     double cruiser_incpt, double max, double ratio) {
    const double racer = racer_slope * 9 + racer_incpt, cruiser = cruiser_slope * 9 + cruiser_incpt;
    return std::clamp(max * (racer - ratio) / (racer - cruiser), 0.0, max);
  };
  EXPECT_NEAR(CreditOf(credits, "btgsa/vol"),
              expected(0.620, 19.0, 0.392, 15.238, 0.75, 62 / vol23), 1e-12);
  EXPECT_NEAR(CreditOf(credits, "runsa/vol"),
              expected(1.000, 32.0, 0.727, 25.093, 0.30, 125 / vol23), 1e-12);
  EXPECT_NEAR(CreditOf(credits, "btgsa/ws"), expected(0.058, 2.39, 0.0294, 2.38, 0.75, 70 / 26.0),
              1e-12);
  EXPECT_NEAR(CreditOf(credits, "runsa/ws"), expected(0.089, 4.10, 0.059, 3.924, 0.30, 125 / 26.0),
              1e-12);
  EXPECT_NEAR(CreditOf(credits, "L/vol"), expected(0.062, 4.45, 0.055, 3.985, 0.30, 9 / vol13),
              1e-12);
  // This boat sits between the lines on sail area over volume: a partial credit.
  EXPECT_GT(CreditOf(credits, "btgsa/vol"), 0);
  EXPECT_LT(CreditOf(credits, "btgsa/vol"), 0.75);
}

TEST(DynamicAllowance, BlendAndFadeOfEquations321And322) {
  const auto credits = DaCredits(Rules().da(), Measures(CruiserRacer()));
  const DaCreditField field(Rules().da(), credits);
  const double ws = CreditOf(credits, "btgsa/ws"), vol = CreditOf(credits, "btgsa/vol");
  // The rules' reading: the volume term (TWS - 6)/14 takes over from the
  // wetted-area term (20 - TWS)/14.
  EXPECT_NEAR(field.Beating(6), ws, 1e-12);
  EXPECT_NEAR(field.Beating(13), ws * 7 / 14 + vol * 7 / 14, 1e-12);
  EXPECT_NEAR(field.Beating(20), vol, 1e-12);
  EXPECT_NEAR(field.Beating(24), field.Beating(20), 1e-12);  // held at 20 kt
  EXPECT_NEAR(field.Beating(4), field.Beating(6), 1e-12);    // held at 6 kt
  const double l = CreditOf(credits, "L/vol");
  const double beat = Radians(40), run = Radians(150);
  EXPECT_NEAR(field.At(12, Radians(35), beat, run), field.Beating(12) + l, 1e-12);
  EXPECT_NEAR(field.At(12, beat, beat, run), field.Beating(12) + l, 1e-12);
  EXPECT_NEAR(field.At(12, Radians(55), beat, run), field.Beating(12) / 2 + l, 1e-12);
  EXPECT_NEAR(field.At(12, Radians(70), beat, run), l, 1e-12);
  EXPECT_NEAR(field.At(12, Radians(90), beat, run), l, 1e-12);
  EXPECT_NEAR(field.At(12, Radians(120), beat, run), field.Running(12) / 2 + l, 1e-12);
  EXPECT_NEAR(field.At(12, Radians(165), beat, run), field.Running(12) + l, 1e-12);
}

TEST(DynamicAllowance, AppliedToAppendixOneCruiserRacersAndOldBoats) {
  DaNmpInput in = CruiserRacer();
  EXPECT_EQ(DaApplicationOf(in, Rules()), orc::v1::DA_APPLICATION_CRUISER_RACER_APPENDIX_1);
  in.cruiser_racer_appendix1 = false;
  EXPECT_EQ(DaApplicationOf(in, Rules()), orc::v1::DA_APPLICATION_NOT_APPLIED);
  in.division = orc::v1::DIVISION_RACER;
  in.age_year = 1995;  // 31 years in 2026: the feed shows DA from 1995, none from 1996
  EXPECT_EQ(DaApplicationOf(in, Rules()), orc::v1::DA_APPLICATION_OLDER_THAN_LIMIT);
  in.age_year = 1996;
  EXPECT_EQ(DaApplicationOf(in, Rules()), orc::v1::DA_APPLICATION_NOT_APPLIED);
}

TEST(DaNmp, RatedSpeedsAreTheCorrectedPolar) {
  DaNmpInput in = CruiserRacer();
  in.nmp_rig = true;
  in.rs_percent = 0.5;
  const orc::v1::Polar polar = orc::testing::SyntheticPolar();
  std::vector<std::string> warnings;
  const orc::v1::Rated rated = RunDaNmp({}, in, polar, Rules(), "polar.pb", &warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(rated.winds_size(), polar.winds_size());
  const double nmp = 0.35 * (0.3 + 0.3 * 0.5 / 8);  // rig only, LOA 10.5 m
  EXPECT_NEAR(rated.nmp().penalty_percent(), nmp, 1e-12);
  const auto credits = DaCredits(Rules().da(), Measures(in));
  const DaCreditField field(Rules().da(), credits);
  for (int w : {2, 5, 11}) {
    const auto& pw = polar.winds(w);
    const auto& rw = rated.winds(w);
    const double kt = units::MsToKnots(pw.tws_ms());
    for (int i = 0; i < rw.twa_rad_size(); i += 7) {
      const double a = rw.twa_rad(i);
      const double solved = units::KnotsToMs(orc::testing::SyntheticSpeedKt(kt, units::Degrees(a)));
      const double credit = field.At(kt, a, pw.beat().twa_rad(), pw.run().twa_rad());
      EXPECT_NEAR(rw.speed_ms(i), solved * 1.005 * (1 + nmp / 100) / (1 + credit / 100), 1e-12);
      EXPECT_NEAR(rw.da_credit_percent(i), credit, 1e-12);
    }
    EXPECT_NEAR(rw.beat_speed_ms(),
                pw.beat().speed_ms() * 1.005 * (1 + nmp / 100) /
                    (1 + (field.Beating(kt) + CreditOf(credits, "L/vol")) / 100),
                1e-12);
  }
  // 3.6.2: the displayed DA is the GPH ratio, within the range of the credits.
  const auto& da = rated.da();
  EXPECT_TRUE(da.applied());
  EXPECT_GT(da.gph_credited_s_per_nm(), da.gph_uncredited_s_per_nm());
  EXPECT_NEAR(da.displayed_percent(),
              100 * (da.gph_credited_s_per_nm() / da.gph_uncredited_s_per_nm() - 1), 1e-12);
  EXPECT_GT(da.displayed_percent(), CreditOf(credits, "L/vol"));
  EXPECT_LT(da.displayed_percent(),
            field.Beating(6) + field.Running(6) + CreditOf(credits, "L/vol"));
}

// The certificate says on its face which tool predicted the speeds and
// what that tool warned about: da-nmp carries both on.
TEST(DaNmp, KeepsThePredictionsToolAndWarnings) {
  orc::v1::Polar polar = orc::testing::SyntheticPolar();
  polar.mutable_provenance()->set_tool("vpp-solve");
  polar.mutable_provenance()->add_warnings("10 kt: upwind sails reefed to the limit");
  std::vector<std::string> warnings;
  const orc::v1::Rated rated = RunDaNmp({}, CruiserRacer(), polar, Rules(), "polar.pb", &warnings);
  EXPECT_EQ(rated.polar_tool(), "vpp-solve");
  ASSERT_EQ(rated.polar_warnings_size(), 1);
  EXPECT_EQ(rated.polar_warnings(0), "10 kt: upwind sails reefed to the limit");
  EXPECT_TRUE(warnings.empty());  // the prediction's own warnings are not da-nmp's
}

TEST(DaNmp, RatedCurveContinuesPastTheRunOptimumToDeadDownwind) {
  const orc::v1::Polar polar = orc::testing::SyntheticPolar();
  std::vector<std::string> warnings;
  const orc::v1::Rated rated = RunDaNmp({}, CruiserRacer(), polar, Rules(), "polar.pb", &warnings);
  for (int w = 0; w < polar.winds_size(); ++w) {
    const auto& pw = polar.winds(w);
    const auto& rw = rated.winds(w);
    EXPECT_LT(pw.twa_rad(pw.twa_rad_size() - 1), Radians(175));  // the solver's best polar stops
    EXPECT_NEAR(rw.twa_rad(rw.twa_rad_size() - 1), units::kPi, 1e-12);
    EXPECT_EQ(rw.configuration(rw.configuration_size() - 1), 1);
    EXPECT_GT(rw.twa_rad_size(), pw.twa_rad_size());
  }
}

TEST(DaNmp, NotAppliedLeavesOnlyRsAndNmp) {
  DaNmpInput in = CruiserRacer();
  in.division = orc::v1::DIVISION_RACER;
  in.cruiser_racer_appendix1 = false;
  const orc::v1::Polar polar = orc::testing::SyntheticPolar();
  std::vector<std::string> warnings;
  const orc::v1::Rated rated = RunDaNmp({}, in, polar, Rules(), "polar.pb", &warnings);
  EXPECT_FALSE(rated.da().applied());
  EXPECT_EQ(rated.da().displayed_percent(), 0);
  EXPECT_EQ(rated.winds(4).speed_ms(20), polar.winds(4).speed_ms(20));
  // A uniformly faster polar gives a GPH shorter by the same factor.
  std::vector<std::string> w2;
  const orc::v1::Rated fast =
      RunDaNmp({}, in, orc::testing::SyntheticPolar(1.01), Rules(), "polar.pb", &w2);
  EXPECT_NEAR(fast.da().gph_uncredited_s_per_nm() * 1.01, rated.da().gph_uncredited_s_per_nm(),
              1e-6);
}

TEST(DaNmp, BadPolarsAreNamed) {
  const DaNmpInput in = CruiserRacer();
  std::vector<std::string> warnings;
  auto error = [&](orc::v1::Polar polar) {
    try {
      RunDaNmp({}, in, polar, Rules(), "polar.pb", &warnings);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  orc::v1::Polar p = orc::testing::SyntheticPolar();
  p.mutable_winds()->DeleteSubrange(8, 1);  // 18 kt
  EXPECT_NE(error(p).find("polar.pb: winds: no 18 kt"), std::string::npos) << error(p);
  p = orc::testing::SyntheticPolar();
  p.mutable_winds(3)->mutable_twa_rad()->Set(3, p.winds(3).twa_rad(4) - Radians(0.5));
  p.mutable_winds(3)->mutable_twa_rad()->Set(2, p.winds(3).twa_rad(1) + Radians(0.5));
  EXPECT_NE(error(p).find("winds[3] (8 kt): twa_rad[3]: step of"), std::string::npos) << error(p);
  // An optimum a few millionths of a degree past the grid is no coarser polar.
  p = orc::testing::SyntheticPolar();
  p.mutable_winds(3)->mutable_twa_rad()->Set(3, p.winds(3).twa_rad(2) + Radians(2.00003));
  EXPECT_EQ(error(p), "");
  p = orc::testing::SyntheticPolar();
  p.mutable_winds(0)->mutable_speed_ms()->Set(7, std::nan(""));
  EXPECT_NE(error(p).find("speed_ms[7]"), std::string::npos) << error(p);
  p = orc::testing::SyntheticPolar();
  p.mutable_winds(2)->mutable_configurations(1)->mutable_points()->RemoveLast();  // 180 deg
  EXPECT_NE(error(p).find("ends at 178 deg"), std::string::npos) << error(p);
  p = orc::testing::SyntheticPolar();
  p.mutable_winds(1)->mutable_configurations(0)->mutable_points(4)->set_converged(false);
  EXPECT_NO_THROW(RunDaNmp({}, in, p, Rules(), "polar.pb", &warnings));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("did not converge"), std::string::npos);
}

TEST(DaNmp, BadInputIsNamed) {
  DaNmpInput in = CruiserRacer();
  in.volume_m3 = 0;
  std::vector<std::string> warnings;
  try {
    RunDaNmp({}, in, orc::testing::SyntheticPolar(), Rules(), "polar.pb", &warnings);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("volume_m3: 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orc::rating
