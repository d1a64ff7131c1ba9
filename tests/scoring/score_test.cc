#include "lib/scoring/score.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/rules/rules.h"
#include "lib/scoring/course_curve.h"
#include "lib/scoring/elapsed_time.h"
#include "lib/scoring/results_render.h"
#include "tests/support/test_data.h"

namespace orc::scoring {
namespace {

using orc::v1::Certificate;
using orc::v1::Race;

const orc::v1::RatingRules& Rules() { return rules::DefaultRules().rules.rating(); }

// A certificate whose polar at each wind is an arc of constant speed v(w)
// from a 40 deg beat to a 150 deg gybe: Beat = 3600 / (v cos 40), every
// fixed angle 3600 / v (R150 at the gybe angle itself), Run = 3600 / (v
// |cos 150|). WL, CR and OC are given by wl(w) so that the course curves
// are known exactly.
Certificate Arc(const std::string& ref, const std::function<double(double)>& v_kt,
                const std::function<double(double)>& wl, double gph) {
  Certificate c;
  c.mutable_identity()->set_ref_no(ref);
  c.mutable_identity()->set_sail_no("S-" + ref);
  c.mutable_identity()->set_yacht_name("Yacht " + ref);
  c.mutable_scoring()->set_gph_s_per_nm(gph);
  auto* t = c.mutable_allowances();
  for (double a : Rules().fixed_angles_deg()) t->add_fixed_angles()->set_twa_deg(a);
  for (double w : Rules().certificate_wind_speeds_kt()) {
    const double v = v_kt(w);
    t->add_wind_speed_kt(w);
    t->add_beat_angle_deg(40);
    t->add_gybe_angle_deg(150);
    t->add_beat_s_per_nm(3600 / (v * std::cos(units::Radians(40))));
    t->add_run_s_per_nm(3600 / (v * std::abs(std::cos(units::Radians(150)))));
    for (auto& row : *t->mutable_fixed_angles()) row.add_s_per_nm(3600 / v);
    t->add_wl_s_per_nm(wl(w));
    t->add_cr_s_per_nm(wl(w) * 0.8);
    t->add_oc_s_per_nm(wl(w) * 0.9);
  }
  return c;
}

void SetSingle(Certificate* c, double ilcwa) {
  c->mutable_scoring()->mutable_windward_leeward()->set_tod_s_per_nm(ilcwa);
  c->mutable_scoring()->mutable_windward_leeward()->set_tot(600 / ilcwa);
}

std::vector<RaceCertificate> Fleet() {
  std::vector<RaceCertificate> fleet;
  auto add = [&](Certificate c) {
    const std::string path = c.identity().ref_no() + ".pb";
    fleet.push_back({std::move(c), path});
  };
  add(Arc(
      "A", [](double w) { return 2 + 0.2 * w; }, [](double w) { return 1200 - 30 * w; }, 700));
  add(Arc(
      "B", [](double w) { return 2.5 + 0.2 * w; }, [](double w) { return 1000 - 25 * w; }, 600));
  add(Arc(
      "C", [](double w) { return 1.5 + 0.2 * w; }, [](double w) { return 1400 - 30 * w; }, 800));
  SetSingle(&fleet[0].certificate, 700);
  SetSingle(&fleet[1].certificate, 600);
  SetSingle(&fleet[2].certificate, 750);
  return fleet;
}

orc::v1::Entry* Enter(Race* race, const std::string& ref, double elapsed_s) {
  auto* e = race->add_entries();
  e->set_certificate(ref);
  if (elapsed_s > 0) e->set_elapsed_s(elapsed_s);
  return e;
}

const orc::v1::Result& Of(const orc::v1::Results& results, const std::string& ref) {
  for (const auto& r : results.results()) {
    if (r.ref_no() == ref) return r;
  }
  throw std::runtime_error("no result for " + ref);
}

TEST(Score, TimeOnDistanceAgainstTheLowestToD) {
  Race race;
  race.mutable_course()->set_kind(orc::v1::COURSE_KIND_WINDWARD_LEEWARD);
  race.mutable_course()->set_distance_nm(5);
  race.set_method(orc::v1::SCORING_METHOD_TIME_ON_DISTANCE);
  Enter(&race, "A", 4000);
  Enter(&race, "B", 3600);
  Enter(&race, "C", 4400);
  const auto results = RunScore(Rules(), race, Fleet());
  // eq 8.1-8.2: CT = ET - (ToD - 600) x 5.
  EXPECT_DOUBLE_EQ(Of(results, "A").corrected_s(), 4000 - 100 * 5);
  EXPECT_DOUBLE_EQ(Of(results, "B").corrected_s(), 3600);
  EXPECT_DOUBLE_EQ(Of(results, "C").corrected_s(), 4400 - 150 * 5);
  EXPECT_EQ(Of(results, "A").place(), 1);  // 3500
  EXPECT_EQ(Of(results, "B").place(), 2);  // 3600
  EXPECT_EQ(Of(results, "C").place(), 3);  // 3650
  EXPECT_EQ(results.results(0).ref_no(), "A");
}

TEST(Score, TimeOnTimeAtAWindTakesTheCourseCurve) {
  Race race;
  race.mutable_course()->set_kind(orc::v1::COURSE_KIND_WINDWARD_LEEWARD);
  race.set_method(orc::v1::SCORING_METHOD_TIME_ON_TIME);
  race.set_wind_speed_kt(11);  // between table winds: the spline of a line is the line
  Enter(&race, "A", 4000);
  const auto results = RunScore(Rules(), race, Fleet());
  EXPECT_NEAR(Of(results, "A").coefficient(), 600 / (1200 - 30 * 11.0), 1e-12);
  EXPECT_NEAR(Of(results, "A").corrected_s(), 4000 * 600 / 870.0, 1e-9);
}

TEST(Score, TripleNumberRangeFromTheWind) {
  std::vector<RaceCertificate> fleet = Fleet();
  auto* triple = fleet[0].certificate.mutable_scoring()->mutable_triple_offshore();
  triple->mutable_low()->set_tot(0.8);
  triple->mutable_medium()->set_tot(0.9);
  triple->mutable_high()->set_tot(1.0);
  fleet[0].certificate.mutable_scoring()->mutable_triple_inshore()->mutable_low()->set_tot(0.7);
  Race race;
  race.mutable_course()->set_kind(orc::v1::COURSE_KIND_ALL_PURPOSE);
  race.set_method(orc::v1::SCORING_METHOD_TRIPLE_NUMBER);
  Enter(&race, "A", 1000);
  // 8.2.3: low below 9 kt, medium from 9 to below 14, high from 14.
  for (auto [wind, tot] : {std::pair{8.9, 0.8}, {9.0, 0.9}, {13.9, 0.9}, {14.0, 1.0}}) {
    race.set_wind_speed_kt(wind);
    EXPECT_DOUBLE_EQ(Of(RunScore(Rules(), race, fleet), "A").corrected_s(), 1000 * tot) << wind;
  }
  race.mutable_course()->set_kind(orc::v1::COURSE_KIND_WINDWARD_LEEWARD);  // inshore
  race.set_wind_speed_kt(0);
  race.set_triple(orc::v1::TRIPLE_RANGE_LOW);
  EXPECT_DOUBLE_EQ(Of(RunScore(Rules(), race, fleet), "A").corrected_s(), 700);
}

TEST(Score, PerformanceCurveImpliedWindAndScratch) {
  Race race;
  race.mutable_course()->set_kind(orc::v1::COURSE_KIND_WINDWARD_LEEWARD);
  race.mutable_course()->set_distance_nm(5);
  race.set_method(orc::v1::SCORING_METHOD_PERFORMANCE_CURVE);
  Enter(&race, "A", 5 * (1200 - 30 * 10.0));  // sailed to its 10 kt allowance
  Enter(&race, "B", 5 * (1000 - 25 * 12.0));  // to its 12 kt allowance
  Enter(&race, "C", 5 * (1400 - 30 * 5.0));   // slower than its 6 kt allowance
  const auto results = RunScore(Rules(), race, Fleet());
  EXPECT_EQ(results.scratch_ref_no(), "B");  // lowest GPH
  const auto& a = Of(results, "A");
  EXPECT_NEAR(a.implied_wind_kt(), 10, 1e-9);
  // CT = A_scratch(w) x distance = 5 (1000 - 25 x 10).
  EXPECT_NEAR(a.corrected_s(), 5 * 750.0, 1e-6);
  EXPECT_NEAR(Of(results, "B").implied_wind_kt(), 12, 1e-9);
  EXPECT_NEAR(Of(results, "B").corrected_s(), 3500, 1e-6);
  const auto& c = Of(results, "C");
  EXPECT_TRUE(c.implied_wind_held());
  EXPECT_EQ(c.implied_wind_kt(), 6);
  EXPECT_NEAR(c.corrected_s(), c.elapsed_s() * (1000 - 25 * 6.0) / (1400 - 30 * 6.0), 1e-6);
  EXPECT_NE(c.note().find("held at 6 kt"), std::string::npos) << c.note();
  EXPECT_EQ(Of(results, "B").place(), 1);
  EXPECT_EQ(a.place(), 2);
  EXPECT_EQ(c.place(), 3);

  race.set_scratch("A");
  const auto other = RunScore(Rules(), race, Fleet());
  EXPECT_NEAR(Of(other, "A").corrected_s(), Of(other, "A").elapsed_s(), 1e-6);
}

TEST(Score, TiesShareAPlaceAndNonFinishersComeLast) {
  Race race;
  race.mutable_course()->set_kind(orc::v1::COURSE_KIND_WINDWARD_LEEWARD);
  race.mutable_course()->set_distance_nm(5);
  race.set_method(orc::v1::SCORING_METHOD_TIME_ON_DISTANCE);
  Enter(&race, "C", 0)->set_status(orc::v1::ENTRY_STATUS_DNF);
  Enter(&race, "A", 4000.2);  // 3500.2 corrected
  Enter(&race, "B", 3499.9);  // 3499.9: the same second
  const auto results = RunScore(Rules(), race, Fleet());
  EXPECT_EQ(Of(results, "A").place(), 1);
  EXPECT_EQ(Of(results, "B").place(), 1);
  EXPECT_TRUE(Of(results, "A").tied());
  EXPECT_EQ(results.results(2).ref_no(), "C");
  EXPECT_EQ(Of(results, "C").place(), 0);
  EXPECT_EQ(Of(results, "C").points(), 4);
  const std::string text = ResultsText(results);
  EXPECT_NE(text.find("1="), std::string::npos) << text;
  EXPECT_NE(text.find("DNF"), std::string::npos) << text;
}

TEST(Score, ConstructedCourseOfABeatAndARunIsWindwardLeeward) {
  const auto fleet = Fleet();
  orc::v1::Course course;
  course.set_kind(orc::v1::COURSE_KIND_CONSTRUCTED);
  auto* up = course.add_legs();
  up->set_twa_deg(0);
  up->set_distance_nm(2);
  auto* down = course.add_legs();
  down->set_twa_deg(180);
  down->set_distance_nm(2);
  const CourseCurve curve(Rules(), fleet[0].certificate, course);
  const auto& t = fleet[0].certificate.allowances();
  for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
    EXPECT_NEAR(curve.allowances()[size_t(i)], (t.beat_s_per_nm(i) + t.run_s_per_nm(i)) / 2, 1e-6);
  }
  // A reach at 90 on the arc is sailed straight: 3600 / v.
  course.clear_legs();
  auto* reach = course.add_legs();
  reach->set_twa_deg(90);
  reach->set_distance_nm(3);
  const CourseCurve reaching(Rules(), fleet[0].certificate, course);
  EXPECT_NEAR(reaching.allowances()[2], 3600 / (2 + 0.2 * 8), 3600 / 3.6 * 2e-6);
}

TEST(Score, NamedSingleNumberConvertsBetweenToDAndToT) {
  std::vector<RaceCertificate> fleet = Fleet();
  auto* n = fleet[0].certificate.add_national_scores();
  n->set_field("FIN_FinRating_TOD");
  n->set_value(500);
  n->set_kind("TOD");
  Race race;
  race.mutable_course()->set_kind(orc::v1::COURSE_KIND_SINGLE_NUMBER);
  race.mutable_course()->set_single_number("FIN_FinRating_TOD");
  race.set_method(orc::v1::SCORING_METHOD_TIME_ON_TIME);
  Enter(&race, "A", 3000);
  EXPECT_DOUBLE_EQ(Of(RunScore(Rules(), race, fleet), "A").corrected_s(), 3000 * 600 / 500.0);
  EXPECT_EQ(FindNumber(fleet[0].certificate, "GPH")->value, 700);
  EXPECT_FALSE(FindNumber(fleet[0].certificate, "NOPE").has_value());
}

TEST(ElapsedTime, ParsesAndFormats) {
  EXPECT_EQ(*ParseElapsed("1:12:30"), 4350);
  EXPECT_EQ(*ParseElapsed("58:40"), 3520);
  EXPECT_EQ(*ParseElapsed("26:00:00.5"), 93600.5);
  EXPECT_FALSE(ParseElapsed("1:60:00"));
  EXPECT_FALSE(ParseElapsed("-1:00:00"));
  EXPECT_FALSE(ParseElapsed("4350"));
  EXPECT_FALSE(ParseElapsed("1:2x:00"));
  EXPECT_EQ(FormatHms(4349.6), "1:12:30");
  EXPECT_EQ(FormatHms(-61), "-0:01:01");
}

// Bad race files: the error names the file, the line and the field.
class BadRace : public ::testing::Test {
 protected:
  std::string Error(const std::string& text) {
    const std::string path = orc::testing::TempDir("race") + "/race.txtpb";
    std::ofstream(path) << text;
    Race race;
    io::TextInput input(path, &race);
    try {
      CheckRace(input, race, Fleet(), Rules());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  const std::string head_ =
      "name: \"x\"\ncourse { kind: COURSE_KIND_WINDWARD_LEEWARD distance_nm: 5 }\n"
      "method: SCORING_METHOD_TIME_ON_DISTANCE\n";
};

TEST_F(BadRace, UnknownCertificate) {
  const std::string e = Error(head_ +
                              "entries { certificate: \"A\" elapsed_s: 10 }\n"
                              "entries { certificate: \"ZZ\" elapsed_s: 10 }\n");
  EXPECT_NE(e.find("race.txtpb:5: entries[1].certificate: \"ZZ\" is not among the 3 certificates"),
            std::string::npos)
      << e;
}

TEST_F(BadRace, NegativeTime) {
  const std::string e = Error(head_ + "entries { certificate: \"A\" elapsed_s: -10 }\n");
  EXPECT_NE(e.find("race.txtpb:4: entries[0].elapsed_s: -10 — expected a positive"),
            std::string::npos)
      << e;
}

TEST_F(BadRace, LegWithNoAngle) {
  const std::string e = Error(
      "course {\n  kind: COURSE_KIND_CONSTRUCTED\n  legs { twa_deg: 40 distance_nm: 2 }\n"
      "  legs { distance_nm: 2 }\n}\nmethod: SCORING_METHOD_PERFORMANCE_CURVE\n"
      "entries { certificate: \"A\" elapsed: \"1:00:00\" }\n");
  EXPECT_NE(e.find("race.txtpb:4: course.legs[1]: a leg with no angle"), std::string::npos) << e;
}

TEST_F(BadRace, FinisherWithoutTimeAndUnreadableTime) {
  EXPECT_NE(Error(head_ + "entries { certificate: \"A\" }\n").find("needs exactly one of elapsed"),
            std::string::npos);
  EXPECT_NE(Error(head_ + "entries { certificate: \"A\" elapsed: \"1h20\" }\n")
                .find("entries[0].elapsed: \"1h20\" — expected \"h:mm:ss\""),
            std::string::npos);
}

TEST_F(BadRace, WhatTheMethodNeeds) {
  EXPECT_NE(
      Error("course { kind: COURSE_KIND_CONSTRUCTED legs { twa_deg: 0 distance_nm: 1 } }\n"
            "method: SCORING_METHOD_TIME_ON_TIME\nentries { certificate: \"A\" elapsed_s: 9 }\n")
          .find("wind_speed_kt: missing"),
      std::string::npos);
  EXPECT_NE(Error("course { kind: COURSE_KIND_WINDWARD_LEEWARD }\n"
                  "entries { certificate: \"A\" elapsed_s: 9 }\n")
                .find("method: missing"),
            std::string::npos);
  EXPECT_NE(
      Error("course { kind: COURSE_KIND_SINGLE_NUMBER single_number: \"XYZ\" }\n"
            "method: SCORING_METHOD_TIME_ON_TIME\nentries { certificate: \"A\" elapsed_s: 9 }\n")
          .find("\"XYZ\" is not a number of the certificate of A"),
      std::string::npos);
}

}  // namespace
}  // namespace orc::scoring
