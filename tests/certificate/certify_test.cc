#include "lib/certificate/certify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lib/certificate/certificate_html.h"
#include "lib/certificate/certificate_text.h"
#include "lib/certificate/certificate_view.h"
#include "lib/certificate/dates.h"
#include "lib/certificate/html_escape.h"
#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/feed/import.h"
#include "lib/feed/recompute.h"
#include "lib/io/stage_file.h"
#include "lib/rating/da_nmp.h"
#include "lib/rating/rated_polar.h"
#include "lib/rules/rules.h"
#include "tests/rating/synthetic_boat.h"
#include "tests/rating/synthetic_polar.h"
#include "tests/rating/test_rules.h"
#include "tests/support/test_data.h"

namespace orc::certificate {
namespace {

using rating::Rules;  // the compiled-in rating rules
using units::Radians;

orc::v1::Rated Rated() {
  rating::DaNmpInput in = orc::testing::SyntheticCruiserRacer();
  in.rs_percent = 0.3;
  std::vector<std::string> warnings;
  return rating::RunDaNmp({}, in, orc::testing::SyntheticPolar(), Rules(), "polar.pb", &warnings);
}

CertifyInput Boat() {
  CertifyInput in;
  in.yacht_name = "Synthetic <Test> & Co";
  in.sail_no = "GER 4711";
  in.nat_auth = "GER";
  in.class_name = "Synth 35";
  in.designer = "A. Designer";
  in.builder = "B. Builder";
  in.owner = "C. Owner";
  in.cert_type = "INTL";
  in.division = "C";
  in.age_year = 2010;
  in.loa_m = 10.5;
  in.imsl_m = 9.0;
  in.draft_m = 1.9;
  in.max_beam_m = 3.4;
  in.displacement_kg = 5600;
  in.sailing_displacement_kg = 6150;
  in.crew_weight_kg = 520;
  in.wetted_surface_m2 = 26.0;
  in.area_main_m2 = 34.5;
  in.area_jib_m2 = 35.5;
  in.area_symmetric_m2 = 90.5;
  return in;
}

orc::v1::Certificate Certify(const orc::v1::Rated& rated = Rated()) {
  return RunCertify({}, Boat(), rated, Rules(), "rated.pb");
}

TEST(Certify, TableFromTheRatedContinuousPolar) {
  const orc::v1::Rated rated = Rated();
  const orc::v1::Certificate c = Certify(rated);
  const auto& t = c.allowances();
  ASSERT_EQ(t.wind_speed_kt_size(), 9);
  const double step = Radians(Rules().continuous_polar_step_deg());
  for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
    const double tws = t.wind_speed_kt(i);
    const orc::v1::RatedWind* wind = nullptr;
    for (const auto& w : rated.winds()) {
      if (std::abs(units::MsToKnots(w.tws_ms()) - tws) < 1e-9) wind = &w;
    }
    ASSERT_NE(wind, nullptr);
    // Beat VMG: the solver's optimum, rated (the hull may find a hair more
    // where the credit fades): within the 0.05 of rounding and 0.01 %.
    const double vmg = wind->beat_speed_ms() * std::cos(wind->beat_twa_rad());
    EXPECT_NEAR(t.beat_s_per_nm(i), 1852 / vmg, 0.05 + 1852 / vmg * 1e-4) << tws;
    EXPECT_NEAR(t.beat_angle_deg(i), units::Degrees(wind->beat_twa_rad()), 0.5) << tws;
    const double run = wind->run_speed_ms() * -std::cos(wind->run_twa_rad());
    EXPECT_NEAR(t.run_s_per_nm(i), 1852 / run, 0.05 + 1852 / run * 1e-4) << tws;
    // Straight line at 180 is the rated speed there.
    const rating::ContinuousPolar polar = rating::PolarOfRatedWind(*wind, step);
    EXPECT_NEAR(t.straight_line(2).s_per_nm(i), 1852 / polar.Speed(units::kPi), 0.05) << tws;
    // R150 beyond the gybe angle is gybing.
    if (t.gybe_angle_deg(i) < 149.9) {
      EXPECT_NEAR(t.fixed_angles(7).s_per_nm(i), t.run_s_per_nm(i) * std::cos(Radians(30)), 0.1)
          << tws;
    }
    EXPECT_NEAR(t.wl_s_per_nm(i), (t.beat_s_per_nm(i) + t.run_s_per_nm(i)) / 2, 0.1) << tws;
    EXPECT_EQ(t.cr_s_per_nm(i), std::round(t.cr_s_per_nm(i) * 10) / 10);  // published to 0.1
  }
  EXPECT_NEAR(c.scoring().gph_s_per_nm(), rating::GphOfRated(Rules(), rated), 0.05);
  EXPECT_NEAR(c.data().dynamic_allowance_percent(), rated.da().displayed_percent(), 0.005);
  EXPECT_GT(c.data().dynamic_allowance_percent(), 0);
  EXPECT_EQ(c.identity().ref_no(), "GER4711");
  EXPECT_EQ(c.source(), orc::v1::CERTIFICATE_SOURCE_CERTIFY);
  EXPECT_EQ(c.polar_size(), 9);
}

// The certificate's rounded values reproduce from its own allowances as
// ORC's published ones do (lib/feed recompute, the same rounding bounds).
TEST(Certify, PublishedValuesRecomputeLikeOrcs) {
  const orc::v1::Certificate c = Certify();
  const feed::CertificateComparison comparison = feed::Recompute(Rules(), c, {});
  ASSERT_EQ(comparison.fields.size(), 25u);
  for (const auto& f : comparison.fields) {
    for (size_t i = 0; i < f.published.size(); ++i) {
      EXPECT_LE(std::abs(f.published[i] - f.computed[i]), f.bound[i]) << f.field << "[" << i << "]";
    }
  }
}

TEST(Certify, SameInputsSameBytes) {
  const orc::v1::Certificate a = Certify(), b = Certify();
  EXPECT_EQ(io::Serialize(a, io::Format::kBinary), io::Serialize(b, io::Format::kBinary));
  EXPECT_EQ(CertificateHtml(a, Rules()), CertificateHtml(b, Rules()));
}

TEST(Certify, RatedPolarLackingAWindIsAnInputError) {
  orc::v1::Rated rated = Rated();
  rated.mutable_winds()->DeleteSubrange(0, 1);  // 2 kt
  try {
    Certify(rated);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rated.pb: winds: no 2 kt"), std::string::npos)
        << e.what();
  }
}

TEST(CertificateHtml, SelfContainedWithTablesAndPlots) {
  const orc::v1::Certificate c = Certify();
  const std::string html = CertificateHtml(c, Rules());
  EXPECT_EQ(html.find("http://"),
            html.find("http://www.w3.org/2000/svg"));  // only the SVG namespace
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_NE(html.find("Synthetic &lt;Test&gt; &amp; Co"), std::string::npos);
  for (const char* part : {"Rated boat velocities in knots", "Time allowances in secs/NM",
                           "Single number scoring options", "Triple number", "Windward / Leeward",
                           "All purpose", "<svg", "polyline"}) {
    EXPECT_NE(html.find(part), std::string::npos) << part;
  }
  const std::string text = CertificateText(c, Rules());
  EXPECT_NE(text.find("Time allowances in secs/NM"), std::string::npos);
  EXPECT_NE(text.find("GER 4711"), std::string::npos);
  // For looking at: the test's temporary folder keeps the pages.
  const std::string dir = orc::testing::TempDir("certificate");
  std::ofstream(dir + "/cert.html") << html;
  std::ofstream(dir + "/cert.txt") << text;
  std::cout << "certificate written to " << dir << "/cert.html\n";
}

// Table 8.1 comes from the unrounded allowances, to ORC's 0.01 kt: within
// half an increment of 3600 / the published allowance, give or take what
// the allowance's own rounding (0.05 s/NM) moves it.
TEST(Certify, RatedVelocitiesFromTheUnroundedAllowances) {
  const orc::v1::Certificate c = Certify();
  const auto& t = c.allowances();
  const auto& v = c.velocities();
  ASSERT_EQ(v.wind_speed_kt_size(), t.wind_speed_kt_size());
  ASSERT_EQ(v.fixed_angles_size(), t.fixed_angles_size());
  auto check = [](double kt, double s_per_nm, const std::string& what) {
    const double exact = 3600 / s_per_nm;
    EXPECT_NEAR(kt, exact, 0.005 + exact * 0.05 / s_per_nm + 1e-9) << what;
    EXPECT_NEAR(kt * 100, std::round(kt * 100), 1e-6) << what;  // printed to 0.01
  };
  for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
    check(v.beat_vmg_kt(i), t.beat_s_per_nm(i), "beat " + std::to_string(i));
    check(v.run_vmg_kt(i), t.run_s_per_nm(i), "run " + std::to_string(i));
    for (int a = 0; a < t.fixed_angles_size(); ++a) {
      check(v.fixed_angles(a).speed_kt(i), t.fixed_angles(a).s_per_nm(i),
            "angle " + std::to_string(a));
    }
  }
  // The page prints these, not 3600 / the rounded allowance.
  const CertificateView view = ViewOf(c, Rules());
  EXPECT_EQ(view.velocities.rows[1][1], Decimals(v.beat_vmg_kt(0), 2));
  EXPECT_TRUE(view.velocities.note.empty());
}

TEST(Certify, TheFaceSaysWhatThePredictionAndInputsAre) {
  orc::v1::Rated rated = Rated();
  rated.set_polar_tool("write_synthetic_polar");
  rated.add_polar_warnings("12 kt: 2 points did not converge");
  CertifyInput in = Boat();
  in.input_warnings.push_back("lpp.pb: righting arm at 95 deg did not converge");
  orc::v1::Certificate c = RunCertify({}, in, rated, Rules(), "rated.pb");
  EXPECT_EQ(c.polar_tool(), "write_synthetic_polar");
  ASSERT_EQ(c.notes_size(), 3);
  EXPECT_EQ(
      c.notes(0),
      "Not a rating of this boat: the velocity prediction was written by write_synthetic_polar, "
      "not by vpp-solve.");
  EXPECT_EQ(c.notes(1), "Warning, velocity prediction: 12 kt: 2 points did not converge");
  EXPECT_EQ(c.notes(2), "Warning, lpp.pb: righting arm at 95 deg did not converge");
  const std::string html = CertificateHtml(c, Rules());
  EXPECT_LT(html.find("Read before use"), html.find("Rated boat velocities"));
  EXPECT_NE(html.find("written by write_synthetic_polar, not by vpp-solve"), std::string::npos);
  EXPECT_NE(CertificateText(c, Rules()).find("12 kt: 2 points did not converge"),
            std::string::npos);

  rated.set_polar_tool("vpp-solve");
  rated.clear_polar_warnings();
  EXPECT_EQ(RunCertify({}, Boat(), rated, Rules(), "rated.pb").notes_size(), 0);
  rated.clear_polar_tool();  // a rated.pb from before schema 1.1
  c = RunCertify({}, Boat(), rated, Rules(), "rated.pb");
  ASSERT_EQ(c.notes_size(), 1);
  EXPECT_NE(c.notes(0).find("does not record which tool"), std::string::npos);
  // Many warnings: the page shows five and counts the rest; the file has all.
  in = Boat();
  for (int i = 0; i < 9; ++i) in.input_warnings.push_back("rig.pb: warning " + std::to_string(i));
  c = RunCertify({}, in, rated, Rules(), "rated.pb");
  EXPECT_EQ(c.notes_size(), 10);  // the unknown prediction and nine warnings
  const CertificateView many = ViewOf(c, Rules());
  ASSERT_EQ(many.notes.size(), 6u);
  EXPECT_EQ(many.notes[5].substr(0, 20), "And 5 more warnings ");
  in = Boat();
  in.hull_from_lpp = false;
  rated.set_polar_tool("vpp-solve");
  c = RunCertify({}, in, rated, Rules(), "rated.pb");
  ASSERT_EQ(c.notes_size(), 1);
  EXPECT_NE(c.notes(0).find("RatingHullInputs"), std::string::npos);
}

TEST(Certify, ValidityDates) {
  CertifyOptions options;
  options.issue_date = "2026-03-14";
  orc::v1::Certificate c = RunCertify(options, Boat(), Rated(), Rules(), "rated.pb");
  EXPECT_EQ(c.identity().issue_date(), "2026-03-14");
  EXPECT_EQ(c.identity().valid_until(), "2026-12-31");  // the rating year's end
  const CertificateView v = ViewOf(c, Rules());
  ASSERT_GE(v.validity.size(), 3u);
  EXPECT_EQ(v.validity[1].value, "14 Mar 2026");
  EXPECT_EQ(v.validity[2].value, "31 Dec 2026");
  options.valid_until = "2027-06-30";
  EXPECT_EQ(RunCertify(options, Boat(), Rated(), Rules(), "rated.pb").identity().valid_until(),
            "2027-06-30");

  std::string why;
  options.valid_until = "2026-01-01";
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "valid_until 2026-01-01 is before issue_date 2026-03-14");
  options.valid_until.clear();
  options.issue_date = "14.3.2026";
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why, "issue_date \"14.3.2026\": expected a date YYYY-MM-DD");
  options.issue_date = "2027-01-05";  // after the default end of validity
  EXPECT_THROW(RunCertify(options, Boat(), Rated(), Rules(), "rated.pb"), InputError);
}

TEST(Dates, IsoDatesPrintedAsCertificatesPrintThem) {
  Date d;
  EXPECT_TRUE(ParseIsoDate("2026-07-20T05:58:07.189Z", &d));  // ORC's feed
  EXPECT_EQ(IsoDate(d), "2026-07-20");
  EXPECT_EQ(PrintedDate("2026-07-20T05:58:07.189Z"), "20 Jul 2026");
  EXPECT_EQ(PrintedDate("2024-02-29"), "29 Feb 2024");
  EXPECT_FALSE(ParseIsoDate("2026-02-29", &d));  // not a leap year
  EXPECT_FALSE(ParseIsoDate("2026-13-01", &d));
  EXPECT_FALSE(ParseIsoDate("2026-07-20 05:58", &d));
  EXPECT_EQ(PrintedDate("next spring"), "next spring");
  orc::v1::YearMonth ym;
  EXPECT_EQ(PrintedYearMonth(ym), "");
  ym.set_year(2023);
  EXPECT_EQ(PrintedYearMonth(ym), "2023");
  ym.set_month(5);
  EXPECT_EQ(PrintedYearMonth(ym), "May 2023");
}

// The page prints to two A4 pages: a print stylesheet, two page blocks,
// the first with the boat, its measurements and the velocities, the second
// with the ratings and allowances. Only the rated wind speeds are columns
// (2 and 18 kt serve GPH alone).
TEST(CertificateHtml, TwoA4PagesWithTheBlocksOfAnOrcCertificate) {
  const orc::v1::Certificate c = Certify();
  const std::string html = CertificateHtml(c, Rules());
  EXPECT_NE(html.find("@page { size: A4;"), std::string::npos);
  EXPECT_NE(html.find("@media print"), std::string::npos);
  EXPECT_NE(html.find("break-after: page"), std::string::npos);
  const size_t first = html.find("<div class=\"page\">");
  const size_t second = html.find("<div class=\"page\">", first + 1);
  ASSERT_NE(second, std::string::npos);
  EXPECT_EQ(html.find("<div class=\"page\">", second + 1), std::string::npos);
  for (const char* part : {"Yacht", "Hull", "Stability and crew", "Rig", "Propeller", "Ratings",
                           "Sails", "Rated boat velocities in knots"}) {
    const size_t at = html.find("<h2>" + std::string(part) + "</h2>");
    EXPECT_LT(at, second) << part;
  }
  for (const char* part : {"Single number scoring options", "Triple number",
                           "Time allowances in secs/NM", "Polar curves"}) {
    const size_t at = html.find("<h2>" + std::string(part) + "</h2>");
    EXPECT_NE(at, std::string::npos) << part;
    EXPECT_GT(at, second) << part;
  }
  const CertificateView v = ViewOf(c, Rules());
  std::vector<std::string> header = {"Wind velocity"};
  for (double w : Rules().certificate_wind_speeds_kt()) header.push_back(Decimals(w, 0) + " kt");
  EXPECT_EQ(v.velocities.header, header);
  EXPECT_EQ(v.allowances.header, header);
  EXPECT_EQ(html.find(">2 kt<"), std::string::npos);
  EXPECT_EQ(html.find(">18 kt<"), std::string::npos);
  // ORC's rounding: angles to 0.1 deg, speeds to 0.01 kt, allowances to 0.1 s/NM.
  EXPECT_EQ(v.velocities.rows[0][1], Decimals(c.allowances().beat_angle_deg(0), 1) + "\u00b0");
  EXPECT_EQ(v.allowances.rows[0][1], Decimals(c.allowances().beat_s_per_nm(0), 1));
}

// An imported certificate shows what ORC's feed publishes, says what it
// lacks, and invents nothing: no measurement beyond the feed's, no expiry.
TEST(CertificateHtml, ImportedCertificateShowsTheFeedAndSaysWhatItLacks) {
  const feed::ImportResult imported =
      feed::RunImport({orc::testing::FixturePath("feed/fin-excerpt.json")}, rules::DefaultRules());
  ASSERT_FALSE(imported.certificates.empty());
  const orc::v1::Certificate& c = imported.certificates[0].certificate;
  ASSERT_EQ(c.identity().ref_no(), "04140004VE8");
  const CertificateView v = ViewOf(c, Rules());
  EXPECT_TRUE(v.notes.empty());
  EXPECT_NE(v.about.find("not in it"), std::string::npos);
  EXPECT_TRUE(v.rig.items.empty());
  EXPECT_NE(v.rig.note.find("Not in ORC's feed"), std::string::npos);
  EXPECT_TRUE(v.propeller.items.empty());
  EXPECT_NE(v.stability.note.find("limit of positive stability"), std::string::npos);
  EXPECT_TRUE(v.righting.heel_deg.empty());
  EXPECT_EQ(v.sails.header, (std::vector<std::string>{"Sail", "Area"}));
  EXPECT_EQ(v.sails.rows.size(), 3u);  // main, jib, symmetric: the feed has no asymmetric
  EXPECT_EQ(v.validity[1].value, "20 Jul 2026");
  EXPECT_EQ(v.validity[2].value, "not in ORC's feed");
  EXPECT_FALSE(v.velocities.note.empty());  // derived from the published allowances
  ASSERT_EQ(v.national.rows.size(), 1u);
  EXPECT_EQ(v.national.rows[0], (std::vector<std::string>{"FinRating", "616.6", "0.9730"}));
  for (const auto& item : v.hull.items) EXPECT_NE(item.label, "LSM0");
  const std::string html = CertificateHtml(c, Rules());
  const std::string text = CertificateText(c, Rules());
  for (const char* part :
       {"Satusaari", "Not in ORC's feed", "Scoring options of FIN", "20 Jul 2026"}) {
    EXPECT_NE(html.find(HtmlEscape(part)), std::string::npos) << part;
    EXPECT_NE(text.find(part), std::string::npos) << part;
  }
  EXPECT_EQ(html.find("Read before use"), std::string::npos);
  const std::string dir = orc::testing::TempDir("feed-certificate");
  std::ofstream(dir + "/cert.html") << html;
}

}  // namespace
}  // namespace orc::certificate
