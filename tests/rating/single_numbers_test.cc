#include "lib/rating/single_numbers.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/rating/courses.h"
#include "lib/rating/rules_check.h"
#include "lib/rules/rules.h"
#include "tests/rating/test_rules.h"

namespace orc::rating {
namespace {

// The allowance table of FIN 04140004VE8 as ORC publishes it (2026 feed).
orc::v1::TimeAllowances PublishedTable() {
  orc::v1::TimeAllowances t;
  for (double w : {4, 6, 8, 10, 12, 14, 16, 20, 24}) t.add_wind_speed_kt(w);
  auto set = [](google::protobuf::RepeatedField<double>* row, const std::vector<double>& v) {
    row->Assign(v.begin(), v.end());
  };
  set(t.mutable_beat_angle_deg(), {47, 43.9, 41.5, 40.2, 39.6, 39, 38.9, 39.2, 40.4});
  set(t.mutable_beat_s_per_nm(), {1464.4, 1039.4, 864.3, 780.1, 743.4, 727.8, 720.8, 720, 733.9});
  set(t.mutable_run_s_per_nm(), {1457.5, 992.7, 781.4, 660.7, 584.9, 535.9, 503.6, 460.4, 421.9});
  set(t.mutable_gybe_angle_deg(), {139.8, 145.6, 150.1, 153.4, 160.2, 167.1, 175.4, 177.4, 175.4});
  set(t.mutable_cr_s_per_nm(), {1098.1, 783.3, 649.4, 583.7, 549.4, 529.4, 516, 497.5, 485.5});
  const std::pair<double, std::vector<double>> rows[] = {
      {52, {924.8, 679.3, 581, 537.5, 518.9, 511.1, 507.3, 503.6, 504.8}},
      {60, {853.4, 644.1, 558.7, 522.2, 505.5, 497.4, 493.3, 488.6, 487.8}},
      {75, {806.1, 620.3, 543.9, 510.9, 493.5, 482.3, 474.8, 465.9, 460.6}},
      {90, {828.1, 630.2, 547.1, 510.6, 490.6, 476, 464.2, 447, 436.3}},
      {110, {888, 641.5, 540.7, 500.3, 478.3, 461.6, 450.4, 433.3, 419.9}},
      {120, {918.6, 659.5, 550.9, 504.1, 478.6, 458, 440, 414.7, 398.6}},
      {135, {1050.1, 731.8, 593.6, 525.2, 491.6, 468, 446.1, 405.5, 369.1}},
      {150, {1262.2, 859.7, 676.9, 574.6, 519.3, 489.5, 467.1, 424.7, 384.5}}};
  for (const auto& [angle, values] : rows) {
    auto* row = t.add_fixed_angles();
    row->set_twa_deg(angle);
    set(row->mutable_s_per_nm(), values);
  }
  ComputeCourses(Rules(), &t);
  return t;
}

TEST(RatingRules, DefaultRulesPassTheirCheck) { EXPECT_NO_THROW(CheckRatingRules(Rules())); }

TEST(RatingRules, UnknownColumnIsNamedWithItsField) {
  orc::v1::RatingRules rules = Rules();
  rules.mutable_coastal_single()->mutable_terms(1)->set_column("R61");
  try {
    CheckRatingRules(rules);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rating.coastal_single.terms[1].column"),
              std::string::npos)
        << e.what();
  }
}

TEST(Courses, WindwardLeewardIsTheMeanOfBeatAndRun) {
  const auto t = PublishedTable();
  EXPECT_DOUBLE_EQ(t.wl_s_per_nm(0), (1464.4 + 1457.5) / 2);  // published 1460.9
  EXPECT_DOUBLE_EQ(t.wl_s_per_nm(4), (743.4 + 584.9) / 2);    // published 664.2
}

TEST(Courses, CoastalWeightsOfTheFeed) {
  const auto t = PublishedTable();
  // 12 kt: .30 Beat + .15 R60 + .10 R90 + .15 R120 + .15 R150 + .15 Run; published 585.3.
  EXPECT_NEAR(t.oc_s_per_nm(4),
              .30 * 743.4 + .15 * 505.5 + .10 * 490.6 + .15 * 478.6 + .15 * 519.3 + .15 * 584.9,
              1e-9);
  EXPECT_NEAR(t.oc_s_per_nm(4), 585.3, 0.1);
}

TEST(SingleNumbers, HandWorkedValuesOfAPublishedCertificate) {
  const auto s = ScoringFromAllowances(Rules(), PublishedTable(), 9.373);
  // APHD = .05 CR6 + .10 CR8 + .20 CR10 + .30 CR12 + .20 CR14 + .10 CR16 + .05 CR20.
  const double aphd =
      .05 * 783.3 + .10 * 649.4 + .20 * 583.7 + .30 * 549.4 + .20 * 529.4 + .10 * 516 + .05 * 497.5;
  EXPECT_NEAR(s.all_purpose().tod_s_per_nm(), aphd, 1e-9);
  EXPECT_NEAR(s.all_purpose().tod_s_per_nm(), 568.0, 0.05);  // published APHD
  EXPECT_NEAR(s.all_purpose().tot(), 600 / aphd, 1e-12);
  EXPECT_NEAR(s.all_purpose().tot(), 1.0563, 0.00005);           // published APHT
  EXPECT_NEAR(s.coastal().tod_s_per_nm(), 616.6, 0.1);           // published OSN
  EXPECT_NEAR(s.windward_leeward().tod_s_per_nm(), 693.5, 0.1);  // published ILCWA
  EXPECT_NEAR(s.predominantly_upwind().tod_s_per_nm(), 614.7, 0.1);
  EXPECT_NEAR(s.predominantly_downwind().tod_s_per_nm(), 572.2, 0.1);
  // Low = 1/2 CR6 + 1/2 CR8; Medium = 1/12 CR8 + 1/3 CR10 + 1/3 CR12 + 1/4 CR14.
  EXPECT_NEAR(s.triple_offshore().low().tod_s_per_nm(), (783.3 + 649.4) / 2, 1e-9);
  EXPECT_NEAR(s.triple_offshore().medium().tod_s_per_nm(),
              649.4 / 12 + 583.7 / 3 + 549.4 / 3 + 529.4 / 4, 1e-9);
  EXPECT_NEAR(s.triple_offshore().high().tod_s_per_nm(), 512.4, 0.1);
}

TEST(SingleNumbers, ClassDivisionLengthByHand) {
  // VMG = 3600/743.4 kt x 1852/3600 = 2.49126 m/s; RL = VMG^2 / (0.28^2 x 9.81).
  const double vmg = 1852.0 / 743.4;
  const double rl = vmg * vmg / (0.28 * 0.28 * 9.81);
  EXPECT_NEAR(ClassDivisionLength(Rules(), PublishedTable(), 9.373), (9.373 + rl) / 2, 1e-12);
  EXPECT_NEAR(ClassDivisionLength(Rules(), PublishedTable(), 9.373), 8.721, 0.0005);  // published
}

TEST(Gph, LinearSpeedCurveGivesTheClosedForm) {
  // v_CR(w) = w/2 kt: the symmetric weights average to v(c), so A8 = 3600/4
  // = 900 and A12 = 3600/6 = 600 s/NM, GPH = 750. (Averaging times instead
  // would meet the infinite time at 0 kt.)
  std::vector<WindAllowance> cr;
  for (double w = 2; w <= 20; w += 2) cr.push_back({w, 3600.0 / (w / 2)});
  EXPECT_NEAR(GeneralPurposeHandicap(Rules().gph(), cr), 750, 1e-9);
}

TEST(Gph, MissingWindIsAnInputError) {
  std::vector<WindAllowance> cr;
  for (double w = 2; w <= 20; w += 2) {
    if (w != 18) cr.push_back({w, 3600.0 / (w / 2)});
  }
  EXPECT_THROW(GeneralPurposeHandicap(Rules().gph(), cr), InputError);
  const auto winds = GphWinds(Rules().gph());
  EXPECT_EQ(winds.front(), 2);
  EXPECT_EQ(winds.back(), 20);
  EXPECT_EQ(winds.size(), 10u);
}

}  // namespace
}  // namespace orc::rating
