#include "lib/feed/recompute.h"

#include <gtest/gtest.h>

#include "lib/feed/import.h"
#include "lib/rules/rules.h"
#include "tests/support/test_data.h"

namespace orc::feed {
namespace {

const FieldComparison& Find(const CertificateComparison& c, const std::string& field) {
  for (const auto& f : c.fields) {
    if (f.field == field) return f;
  }
  throw std::runtime_error("no field " + field);
}

CertificateComparison First(const RecomputeOptions& options = {}) {
  const ImportResult result =
      RunImport({orc::testing::FixturePath("feed/fin-excerpt.json")}, rules::DefaultRules());
  return Recompute(rules::DefaultRules().rules.rating(), result.certificates.at(0).certificate,
                   options);
}

TEST(Recompute, FieldsInTheIssueOrder) {
  std::vector<std::string> names;
  for (const auto& f : First().fields) names.push_back(f.field);
  const std::vector<std::string> expected = {"WL",
                                             "OC",
                                             "APHD",
                                             "APHT",
                                             "ILCWA",
                                             "TMF_Inshore",
                                             "OSN",
                                             "TMF_Offshore",
                                             "Pred_Up_TOD",
                                             "Pred_Up_TOT",
                                             "Pred_Down_TOD",
                                             "Pred_Down_TOT",
                                             "TND_Offshore_Low",
                                             "TN_Offshore_Low",
                                             "TND_Offshore_Medium",
                                             "TN_Offshore_Medium",
                                             "TND_Offshore_High",
                                             "TN_Offshore_High",
                                             "TND_Inshore_Low",
                                             "TN_Inshore_Low",
                                             "TND_Inshore_Medium",
                                             "TN_Inshore_Medium",
                                             "TND_Inshore_High",
                                             "TN_Inshore_High",
                                             "CDL"};
  EXPECT_EQ(names, expected);
}

TEST(Recompute, ComputedFromTheAllowancesNotFromThePublishedField) {
  const auto c = First();
  const auto& wl = Find(c, "WL");
  ASSERT_EQ(wl.computed.size(), 9u);
  EXPECT_DOUBLE_EQ(wl.computed[0], (1464.4 + 1457.5) / 2);  // not the published 1460.9
  EXPECT_EQ(wl.published[0], 1460.9);
  // ILCWA uses the recomputed WL: .05 WL6 + .10 WL8 + ... on (Beat + Run)/2.
  const double ilcwa = .05 * (1039.4 + 992.7) / 2 + .10 * (864.3 + 781.4) / 2 +
                       .20 * (780.1 + 660.7) / 2 + .30 * (743.4 + 584.9) / 2 +
                       .20 * (727.8 + 535.9) / 2 + .10 * (720.8 + 503.6) / 2 +
                       .05 * (720 + 460.4) / 2;
  EXPECT_NEAR(Find(c, "ILCWA").computed[0], ilcwa, 1e-9);
  EXPECT_EQ(Find(c, "ILCWA").published[0], 693.5);
  // The rounding bound of a weighted sum: half of 0.1 on each input, carried
  // by weights summing to 1, plus half of 0.1 on the output.
  EXPECT_NEAR(Find(c, "ILCWA").bound[0], 0.1, 1e-6);
}

TEST(Recompute, JsonLineFormat) {
  CertificateComparison c;
  c.ref_no = "X\"1";
  c.fields.push_back({"WL", true, {1, 2.5}, {1.25, 2}, {0.1, 0.1}});
  c.fields.push_back({"CDL", false, {8.721}, {8.72134}, {0.001}});
  EXPECT_EQ(
      ComparisonJson(c),
      "{\"RefNo\":\"X\\\"1\",\"values\":{\"WL\":{\"published\":[1,2.5],\"computed\":[1.25,2]},"
      "\"CDL\":{\"published\":8.721,\"computed\":8.72134}}}");
}

TEST(Recompute, CrRebuildIsOptional) {
  RecomputeOptions options;
  options.with_cr = true;
  const auto c = First(options);
  const auto& cr = Find(c, "CR");
  for (size_t i = 0; i < cr.computed.size(); ++i) {
    EXPECT_NEAR(cr.computed[i], cr.published[i], 1.0) << i;  // a spline of the published points
  }
}

}  // namespace
}  // namespace orc::feed
