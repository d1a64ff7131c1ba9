#include "lib/feed/feed_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "lib/core/error.h"
#include "lib/feed/import.h"
#include "lib/rating/allowance_table.h"
#include "lib/rules/rules.h"
#include "tests/feed/same_certificate.h"
#include "tests/support/test_data.h"

namespace orc::feed {
namespace {

using orc::testing::FixturePath;

const orc::v1::RatingRules& Rules() { return rules::DefaultRules().rules.rating(); }

FeedContents Read(const std::string& name) {
  return ReadFeedFile(io::LoadFile(FixturePath("feed/" + name)), Rules());
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = orc::testing::TempDir("feed") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(FeedReader, JsonRecordsAsPublished) {
  const FeedContents feed = Read("fin-excerpt.json");
  ASSERT_EQ(feed.certificates.size(), 2u);
  const auto& c = feed.certificates[0].certificate;
  EXPECT_EQ(feed.certificates[0].line, 2);
  EXPECT_EQ(c.source(), orc::v1::CERTIFICATE_SOURCE_ORC_FEED);
  EXPECT_EQ(c.identity().ref_no(), "04140004VE8");
  EXPECT_EQ(c.identity().yacht_name(), "Satusaari");
  EXPECT_EQ(c.identity().cert_type(), "CLUB");
  EXPECT_EQ(c.identity().family(), "ORC");
  EXPECT_EQ(c.identity().division(), "C");
  EXPECT_EQ(c.identity().age_year(), 2012);
  EXPECT_EQ(c.data().imsl_m(), 9.373);
  EXPECT_EQ(c.data().area_asymmetric_m2(), 0);  // null in the feed
  EXPECT_EQ(c.data().dynamic_allowance_percent(), 0.13);
  EXPECT_EQ(c.scoring().gph_s_per_nm(), 634.5);
  EXPECT_EQ(c.scoring().triple_inshore().low().tod_s_per_nm(), 919.4);
  EXPECT_EQ(c.scoring().cdl_m(), 8.721);
  const auto& t = c.allowances();
  EXPECT_EQ(t.wind_speed_kt_size(), 9);
  EXPECT_EQ(t.beat_s_per_nm(0), 1464.4);
  EXPECT_EQ(rating::At(t, *rating::ParseColumn("R150"), 24), 384.5);
  EXPECT_EQ(rating::At(t, *rating::ParseColumn("DW180"), 4), 1701.6);
  EXPECT_EQ(t.gybe_angle_deg(8), 175.4);
  ASSERT_EQ(c.national_scores_size(), 2);
  EXPECT_EQ(c.national_scores(0).field(), "FIN_FinRating_TOD");
  EXPECT_EQ(c.national_scores(0).value(), 616.6);
  EXPECT_EQ(c.national_scores(0).kind(), "TOD");
}

TEST(FeedReader, JsonBadRecordIsListedWithItsLineAndTheRestRead) {
  const FeedContents feed = Read("fin-excerpt.json");
  ASSERT_EQ(feed.bad.size(), 1u);
  EXPECT_EQ(feed.bad[0].ref_no, "BADIMSL01");
  EXPECT_EQ(feed.bad[0].line, 4);
  EXPECT_NE(feed.bad[0].Describe().find("fin-excerpt.json:4: record RefNo BADIMSL01: field IMSL: "
                                        "null — expected a number"),
            std::string::npos)
      << feed.bad[0].Describe();
}

TEST(FeedReader, CsvAddressedByHeaderName) {
  const FeedContents csv = Read("fin-excerpt.csv");
  ASSERT_EQ(csv.certificates.size(), 2u);
  ASSERT_EQ(csv.bad.size(), 1u);
  EXPECT_EQ(csv.bad[0].ref_no, "BADUP1201");
  EXPECT_EQ(csv.bad[0].line, 4);
  EXPECT_NE(csv.bad[0].message.find("UP12"), std::string::npos) << csv.bad[0].message;
  const auto& c = csv.certificates[0].certificate;
  EXPECT_EQ(c.identity().issue_date(), "2026-07-20T05:58:07");
  EXPECT_EQ(c.identity().cert_type(), "CLUB");  // the CSV's "Family" column
  EXPECT_EQ(c.identity().family(), "ORC");
  EXPECT_EQ(c.allowances().straight_line_size(), 0);  // the CSV has no DW rows
}

TEST(FeedReader, CsvAndJsonGiveTheSameCertificate) {
  const FeedContents json = Read("fin-excerpt.json"), csv = Read("fin-excerpt.csv");
  ASSERT_EQ(json.certificates.size(), csv.certificates.size());
  for (size_t i = 0; i < json.certificates.size(); ++i) {
    ExpectSameCertificate(json.certificates[i].certificate, csv.certificates[i].certificate);
  }
}

TEST(FeedReader, FileThatIsNotAFeedIsAnInputError) {
  const rules::LoadedRules& rules = rules::DefaultRules();
  EXPECT_THROW(RunImport({WriteTemp("x.json", "{\"rms\": [")}, rules), InputError);
  EXPECT_THROW(RunImport({WriteTemp("y.json", "{\"certificates\": []}")}, rules), InputError);
  EXPECT_THROW(RunImport({WriteTemp("z.csv", "NAT,ReferenceNo\nFIN,1\n")}, rules), InputError);
  EXPECT_THROW(RunImport({WriteTemp("w.txt", "")}, rules), InputError);
}

TEST(FeedReader, MalformedValuesAreNamed) {
  const std::string path = WriteTemp(
      "m.json", "{\"rms\": [{\"RefNo\": \"A1\", \"IMSL\": \"long\"}, 7, {\"RefNo\": \"a/b\"}]}");
  const FeedContents feed = ReadFeedFile(io::LoadFile(path), Rules());
  EXPECT_TRUE(feed.certificates.empty());
  ASSERT_EQ(feed.bad.size(), 3u);
  EXPECT_NE(feed.bad[1].message.find("expected an object"), std::string::npos);
  EXPECT_EQ(feed.bad[0].ref_no, "A1");
  // Not one record readable: nothing imported, exit 1 with the first named.
  try {
    RunImport({path}, rules::DefaultRules());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.json:1: record RefNo A1: field"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("and 2 more bad records"), std::string::npos) << e.what();
  }
}

TEST(Import, DuplicateRefNoKeepsTheFirst) {
  const ImportResult result =
      RunImport({FixturePath("feed/fin-excerpt.json"), FixturePath("feed/fin-excerpt.csv")},
                rules::DefaultRules());
  EXPECT_EQ(result.certificates.size(), 2u);
  ASSERT_EQ(result.bad.size(), 4u);  // one bad record in each file, two duplicates
  int duplicates = 0;
  for (const auto& b : result.bad) duplicates += b.message.find("duplicate RefNo") == 0;
  EXPECT_EQ(duplicates, 2);
  for (const auto& c : result.certificates) {
    EXPECT_EQ(c.certificate.provenance().tool(), "orcfeed");
    EXPECT_EQ(c.certificate.provenance().inputs(0).role(), "feed");
    EXPECT_EQ(c.certificate.provenance().rules_id(), rules::DefaultRules().id);
  }
}

}  // namespace
}  // namespace orc::feed
