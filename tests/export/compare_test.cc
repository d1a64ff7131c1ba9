#include "lib/export/polar_compare.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "tests/export/test_polars.h"
#include "tests/rating/synthetic_polar.h"

namespace orc::polars {
namespace {

using units::MsToKnots;

size_t Occurrences(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(PolarCompare, SideBySideAtTheSharedWinds) {
  const std::vector<SailingPolar> boats = testing::EverySource();
  const Comparison c = CompareOf(boats, {});
  ASSERT_EQ(c.labels.size(), 3u);
  EXPECT_EQ(c.labels[1], "Synthetic \"Test\" GER 4711");
  // The VPP has 2..24 kt, the certificates 4..24 kt without 2, 18, 22.
  ASSERT_EQ(c.winds.size(), 9u);
  EXPECT_NEAR(MsToKnots(c.winds[0].tws_ms), 4, 1e-9);
  for (const WindComparison& w : c.winds) {
    ASSERT_EQ(w.curves.size(), 3u);
    ASSERT_EQ(w.speeds.size(), 12u);  // beat VMG and angle, 8 fixed angles, run VMG and angle
    EXPECT_EQ(w.speeds[0].label, "Beat VMG");
    EXPECT_EQ(w.speeds[3].label, "60\u00b0");
    EXPECT_EQ(w.speeds[0].decimals, 2);  // knots to 0.01
    EXPECT_EQ(w.speeds[1].decimals, 1);  // degrees to 0.1
    // The same arithmetic on the same curves: exact.
    for (size_t b = 0; b < 3; ++b) {
      EXPECT_EQ(*w.speeds[0].values[b], MsToKnots(w.curves[b]->beat().vmg_ms()));
      EXPECT_EQ(*w.speeds[3].values[b], MsToKnots(w.curves[b]->Speed(units::Radians(60)).speed_ms));
    }
  }
  // 40 deg in 4 kt is upwind of the published certificate's beat angle: no
  // speed there; the velocity prediction has one.
  const Comparison at40 = CompareOf(boats, {{40, 90}});
  EXPECT_GT(boats[2].winds[0].beat().twa_rad, units::Radians(40));
  EXPECT_EQ(at40.winds[0].speeds[2].label, "40\u00b0");
  EXPECT_FALSE(at40.winds[0].speeds[2].values[2].has_value());
  EXPECT_TRUE(at40.winds[0].speeds[2].values[0].has_value());
  // The single numbers: no GPH from a velocity prediction.
  EXPECT_EQ(c.single_numbers[0].label, "GPH");
  EXPECT_FALSE(c.single_numbers[0].values[0].has_value());
  EXPECT_EQ(*c.single_numbers[0].values[1], boats[1].scoring.gph_s_per_nm());
  EXPECT_EQ(*c.single_numbers[2].values[2], boats[2].scoring.windward_leeward().tod_s_per_nm());
  // The courses at the certificate's wind speeds, as each table has them.
  ASSERT_EQ(c.course_winds_kt.size(), 9u);
  ASSERT_EQ(c.courses.size(), 3u);
  EXPECT_EQ(c.courses[0].first, "Windward / Leeward");
  EXPECT_EQ(*c.courses[0].second[4].values[1], boats[1].allowances.wl_s_per_nm(4));
  EXPECT_EQ(*c.courses[1].second[8].values[2], boats[2].allowances.cr_s_per_nm(8));
  EXPECT_EQ(*c.courses[2].second[0].values[0], boats[0].allowances.oc_s_per_nm(0));
}

TEST(PolarCompare, RefusesWhatCannotBeCompared) {
  const std::vector<SailingPolar> boats = testing::EverySource();
  try {
    CompareOf({boats[0]}, {});
    FAIL() << "compared one polar";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "polar-compare: 1 polar — expected two or more to compare");
  }
  orc::v1::Certificate odd = testing::PublishedCertificate();
  for (double& w : *odd.mutable_allowances()->mutable_wind_speed_kt()) w += 0.5;
  try {
    CompareOf({boats[1], SailingPolarOf(odd, "odd.pb")}, {});
    FAIL() << "compared polars without a shared wind speed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("share no wind speed"), std::string::npos) << e.what();
  }
  // A velocity prediction without the certificate's winds has no courses,
  // and compares at the winds it has.
  orc::v1::Polar partial = testing::SyntheticPolar();
  partial.mutable_winds()->DeleteSubrange(1, 1);  // no 4 kt
  const SailingPolar p = SailingPolarOf(partial, testing::Rules(), "partial/polar.pb");
  EXPECT_EQ(p.allowances.wind_speed_kt_size(), 0);
  const Comparison c = CompareOf({boats[1], p}, {});
  EXPECT_EQ(c.winds.size(), 8u);
  EXPECT_TRUE(c.course_winds_kt.empty());
  CompareOptions bad;
  bad.angles_deg = {60, 200, 300};
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_EQ(why, "angle 200 deg — expected (0, 180]");  // the first bad one
  EXPECT_THROW(CompareOf(boats, bad), InputError);
}

TEST(PolarCompare, PageForPhoneAndDesktop) {
  const std::vector<SailingPolar> boats = testing::EverySource();
  const Comparison c = CompareOf(boats, {});
  const std::string html = ComparisonHtml(c);
  EXPECT_NE(html.find("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"),
            std::string::npos);
  EXPECT_EQ(Occurrences(html, "<polyline"), 3 * c.winds.size());  // a curve per boat per wind
  EXPECT_EQ(Occurrences(html, "id=\"tws-"), c.winds.size());
  EXPECT_NE(html.find("Synthetic &quot;Test&quot; GER 4711"), std::string::npos);  // escaped
  EXPECT_EQ(html.find("Synthetic \"Test\""), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  // No NaN printed as a cell or an attribute ("Predominantly" holds "nan" as text).
  EXPECT_EQ(html.find("nan<"), std::string::npos);
  EXPECT_EQ(html.find("nan\""), std::string::npos);
  EXPECT_EQ(html, ComparisonHtml(CompareOf(testing::EverySource(), {})));  // same bytes
}

// The difference printed is B less A, with its sign; one that rounds to zero
// is printed +0.0, never -0.0.
TEST(PolarCompare, DifferencesCarryTheirSign) {
  orc::v1::Polar faster = testing::SyntheticPolar(1.05);
  const std::vector<SailingPolar> boats = {
      testing::SyntheticVpp(), SailingPolarOf(faster, testing::Rules(), "fast/polar.pb")};
  const Comparison c = CompareOf(boats, {});
  const std::string svg = OverlaySvg(c.winds[4]);
  EXPECT_EQ(Occurrences(svg, "<circle"), 4u);                  // beat and run of each boat
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);  // B dashed
  const std::string html = ComparisonHtml(c);
  const double beat = *c.winds[4].speeds[0].values[1] - *c.winds[4].speeds[0].values[0];
  EXPECT_GT(beat, 0);
  char want[64];
  std::snprintf(want, sizeof(want), "<small>+%.2f</small>", beat);
  EXPECT_NE(html.find(want), std::string::npos) << want;
  // Angles do not change with speed: +0.0.
  EXPECT_NE(html.find("<small>+0.0</small>"), std::string::npos);
  EXPECT_EQ(html.find("<small>-0.0"), std::string::npos);
  // Times are shorter: negative.
  EXPECT_NE(html.find("<small>-"), std::string::npos);
}

}  // namespace
}  // namespace orc::polars
