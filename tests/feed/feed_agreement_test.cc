// Recomputes every shared feed file (../shared/data/orc-feed-2026) and
// asserts the agreement its README states: the published values are
// reproduced from each certificate's own allowances within rounding, except
// the inshore triple numbers of some slow boats with DA, where ORC's
// internal WL is not the rounded one (up to 0.2 s/NM).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "lib/core/units.h"
#include "lib/feed/import.h"
#include "lib/feed/recompute.h"
#include "lib/rating/allowance_table.h"
#include "lib/rules/rules.h"
#include "tests/feed/same_certificate.h"
#include "tests/support/test_data.h"

namespace orc::feed {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> FeedFiles(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".json" || ext == ".csv") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Least fraction of values within the rounding bound, per field. The
// README: these "reproduce essentially every certificate" (CDL: 99.94 % of
// the whole feed, the misses canting-keel and water-ballast racers), except
// that about 0.7 % of Inshore Low values differ by up to 0.2 s/NM. The
// shared files hold one-design fleets of such boats (CRO, EST), which makes
// that share larger here: measured 96.6 % within rounding for Inshore Low
// and 99.7 % for Inshore Medium, every other field 100 %.
double Required(const std::string& field) {
  if (field == "TND_Inshore_Low") return 0.96;
  if (field == "TND_Inshore_Medium") return 0.995;
  return 0.999;
}

TEST(FeedAgreement, EveryFileEveryFieldWithinRounding) {
  SHARED_OR_SKIP(dir, "data/orc-feed-2026");
  const rules::LoadedRules& rules = rules::DefaultRules();
  Agreement all;
  for (const std::string& path : FeedFiles(dir)) {
    const ImportResult feed = RunImport({path}, rules);
    EXPECT_TRUE(feed.bad.empty()) << path << ": " << feed.bad.size() << " bad records, first "
                                  << (feed.bad.empty() ? "" : feed.bad[0].Describe());
    ASSERT_GT(feed.certificates.size(), 50u) << path;
    Agreement agreement;
    for (const auto& c : feed.certificates) {
      const CertificateComparison comparison = Recompute(rules.rules.rating(), c.certificate, {});
      agreement.Add(comparison);
      all.Add(comparison);
    }
    std::cout << fs::path(path).filename().string() << ": " << feed.certificates.size()
              << " certificates\n"
              << agreement.Table();
  }
  std::cout << "all files (FIN counted in both forms): " << all.certificates() << " certificates\n"
            << all.Table();
  ASSERT_EQ(all.fields().size(), 25u);
  for (const auto& f : all.fields()) {
    EXPECT_GE(f.Fraction(), Required(f.field)) << f.field << ": " << f.within << " of " << f.values;
    // Outside rounding only by ORC's internal WL: up to 0.2 s/NM (README).
    EXPECT_LE(f.max_abs, 0.2) << f.field;
  }
}

// The fixed-angle facts of the README, which the hull of ContinuousPolar
// implements (tests/rating/continuous_polar_test.cc): below the beat angle
// R52 is Beat x cos 52 (tacking), above the gybe angle R150 is Run x |cos
// 150| (gybing), within the rounding of R, Beat or Run and the angle.
TEST(FeedAgreement, FixedAnglesAreTackingAndGybingTimesBeyondTheOptima) {
  SHARED_OR_SKIP(dir, "data/orc-feed-2026");
  const rules::LoadedRules& rules = rules::DefaultRules();
  long tacking = 0, gybing = 0;
  for (const std::string& path : FeedFiles(dir)) {
    for (const auto& c : RunImport({path}, rules).certificates) {
      const auto& t = c.certificate.allowances();
      for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
        const double tws = t.wind_speed_kt(i);
        const std::string where = c.certificate.identity().ref_no() + " at " + std::to_string(tws);
        if (t.beat_angle_deg(i) > 52.05) {
          ++tacking;
          EXPECT_NEAR(rating::At(t, *rating::ParseColumn("R52"), tws),
                      t.beat_s_per_nm(i) * std::cos(units::Radians(52)), 0.05 + 0.05 * 0.62)
              << where;
        }
        if (t.gybe_angle_deg(i) < 149.95) {
          ++gybing;
          EXPECT_NEAR(rating::At(t, *rating::ParseColumn("R150"), tws),
                      t.run_s_per_nm(i) * std::abs(std::cos(units::Radians(150))),
                      0.05 + 0.05 * 0.87)
              << where;
        }
      }
    }
  }
  EXPECT_GT(tacking, 0);  // beat angles above 52 are rare: light air only
  EXPECT_GT(gybing, 1000);
  std::cout << tacking << " tacking and " << gybing << " gybing cells checked\n";
}

// FIN is published in both forms: the same certificates either way.
TEST(FeedAgreement, FinJsonAndCsvAgree) {
  SHARED_OR_SKIP(dir, "data/orc-feed-2026");
  const rules::LoadedRules& rules = rules::DefaultRules();
  const ImportResult json = RunImport({dir + "/FIN.json"}, rules);
  const ImportResult csv = RunImport({dir + "/FIN.csv"}, rules);
  ASSERT_EQ(json.certificates.size(), csv.certificates.size());
  std::map<std::string, const orc::v1::Certificate*> by_ref;
  for (const auto& c : csv.certificates) by_ref[c.certificate.identity().ref_no()] = &c.certificate;
  for (const auto& c : json.certificates) {
    const auto* other = by_ref[c.certificate.identity().ref_no()];
    ASSERT_NE(other, nullptr) << c.certificate.identity().ref_no();
    orc::v1::Certificate a = c.certificate, b = *other;
    a.clear_provenance();
    b.clear_provenance();
    ExpectSameCertificate(a, b);
  }
}

}  // namespace
}  // namespace orc::feed
