// rating-sensitivity through the real pipeline: the sample sportboat and
// four variants through Makefile.fleet and the stage binaries of this
// build (about 15 s on one core: vpp-solve dominates).
#include "lib/fleet/sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "tests/support/test_data.h"

namespace orc::fleet {
namespace {

namespace fs = std::filesystem;

SensitivityOptions Options(const std::string& work) {
  SensitivityOptions o;
  o.boat_dir = std::string(ORC_SOURCE_DIR) + "/pipelines/sample-fleet/sb8";
  o.makefile = std::string(ORC_SOURCE_DIR) + "/Makefile.fleet";
  o.bin_dir = ORC_BIN_DIR;
  o.work_dir = work;
  o.jobs = 2;
  // The last one beyond what a boat file may hold: lpp refuses it, quickly.
  for (const char* v : {"P=2%", "crew=5%", "displacement=2%", "crew=+6000"}) {
    o.variations.push_back(ParseVariation(v));
  }
  return o;
}

const SensitivityRow& RowOf(const SensitivityResult& r, const std::string& measurement) {
  for (const SensitivityRow& row : r.rows) {
    if (row.measurement == measurement) return row;
  }
  throw InternalError("no row " + measurement);
}

fs::file_time_type Written(const std::string& work, const std::string& file) {
  return fs::last_write_time(fs::path(work) / "out" / file);
}

// The signs a designer expects, on every rating: more sail and more crew
// weight rate the boat faster (fewer s/NM), more displacement slower. Each
// change stands above 0.1 s/NM, the certificate's rounding, which the
// unrounded ratings used here do not have.
TEST(RatingSensitivity, TheSignsADesignerExpects) {
  const std::string work = testing::TempDir("sensitivity");
  const SensitivityResult r = RunSensitivity(Options(work));
  EXPECT_EQ(r.boat, "Skipjack FRA 808");
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_EQ(r.failed, 1);
  // A variant the pipeline refuses is a row with the stage and its message, last.
  EXPECT_FALSE(r.rows.back().ok);
  EXPECT_EQ(r.rows.back().failure.rfind("lpp.pb: ", 0), 0u) << r.rows.back().failure;
  EXPECT_NE(r.rows.back().failure.find("crew.crew_weight_kg"), std::string::npos)
      << r.rows.back().failure;
  // Above 400 s/NM (9 kt on average): no 8 m sportboat rates faster.
  for (double base : r.base) EXPECT_GT(base, 400);
  const SensitivityRow& p = RowOf(r, "P");
  const SensitivityRow& crew = RowOf(r, "crew");
  const SensitivityRow& dspl = RowOf(r, "displacement");
  for (int k = 0; k < kRatings; ++k) {
    SCOPED_TRACE(kRatingNames[k]);
    EXPECT_LT(p.change[k], -0.1);
    EXPECT_LT(crew.change[k], -0.1);
    EXPECT_GT(dspl.change[k], 0.1);
    // The columns' definitions; 1e-9 s/NM is rounding alone.
    for (const SensitivityRow* row : {&p, &crew, &dspl}) {
      EXPECT_NEAR(row->change[k], row->rating[k] - r.base[k], 1e-9);
      EXPECT_NEAR(row->per_percent[k], row->per_unit[k] * row->base_value / 100, 1e-9);
    }
  }
  // As asked: 2 % of P, 5 % of the default crew; displacement as lpp found
  // it, within 1 % of the 2 % asked (the waterplane grows as the boat sinks).
  // The written changes are exact but for rounding (1e-12 m, 1e-9 kg).
  EXPECT_NEAR(p.delta, 0.186, 1e-12);  // 2 % of sb8's P of 9.30 m
  EXPECT_NEAR(crew.delta, 0.05 * crew.base_value, 1e-9);
  EXPECT_NEAR(dspl.delta, 0.02 * dspl.base_value, 0.0002 * dspl.base_value);
  for (size_t i = 1; i + 1 < r.rows.size(); ++i) {
    EXPECT_GE(std::abs(r.rows[i - 1].per_percent[0]), std::abs(r.rows[i].per_percent[0]));
  }
  // The variants' hull.pb is the base's: off2hull ran once.
  EXPECT_EQ(ReadFileBytes(work + "/out/base/hull.pb"), ReadFileBytes(work + "/out/v01-P/hull.pb"));
  EXPECT_FALSE(fs::exists(work + "/out/v01-P/hull.pb.log"));

  // The same work folder with one more variant: only that one runs.
  const auto cert_p = Written(work, "v01-P/cert.pb"), cert_base = Written(work, "base/cert.pb");
  SensitivityOptions more = Options(work);
  more.variations.push_back(ParseVariation("E=2%"));
  const SensitivityResult again = RunSensitivity(more);
  EXPECT_EQ(Written(work, "v01-P/cert.pb"), cert_p);
  EXPECT_EQ(Written(work, "base/cert.pb"), cert_base);
  EXPECT_LT(RowOf(again, "E").change[0], -0.1);
  EXPECT_EQ(RowOf(again, "P").per_unit, p.per_unit);

  const std::string html = SensitivityHtml(again), csv = SensitivityCsv(again);
  EXPECT_NE(html.find("<meta name=\"viewport\""), std::string::npos);
  EXPECT_NE(html.find("per 1 % of the measurement"), std::string::npos);
  EXPECT_EQ(html.find("nan"), std::string::npos);
  EXPECT_EQ(SplitLines(csv).size(), 2u + 5u);  // header, base, 5 variants
  // The refused variant is a row with lpp's message (the base crew weight
  // is whatever lpp made of sb8's boat file).
  bool refused_row = false;
  for (std::string_view line : SplitLines(csv)) {
    refused_row |=
        line.rfind("crew,kg,", 0) == 0 && line.find(",6000,failed: lpp.pb:") != std::string::npos;
  }
  EXPECT_TRUE(refused_row) << csv;
  EXPECT_NE(html.find("failed: lpp.pb:"), std::string::npos);
  EXPECT_EQ(csv.rfind("measurement,unit,base_value,delta,status,GPH_s_per_nm,", 0), 0u);
}

TEST(RatingSensitivity, BadFoldersAndBaseFailuresSayWhy) {
  SensitivityOptions o = Options(testing::TempDir("sensitivity-bad"));
  o.boat_dir = testing::TempDir("no-boat");
  try {
    RunSensitivity(o);
    FAIL() << "ran a folder without a boat";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("boat.off: missing"), std::string::npos) << e.what();
  }
  // A boat the pipeline refuses: the base run's failure, with its stage.
  const std::string broken = testing::TempDir("broken-boat");
  fs::copy_file(std::string(ORC_SOURCE_DIR) + "/pipelines/sample-fleet/sb8/boat.off",
                broken + "/boat.off");
  std::ofstream(broken + "/boat.txtpb") << "identity { name: \"Broken\" }\n";
  o.boat_dir = broken;
  try {
    RunSensitivity(o);
    FAIL() << "ran a broken boat";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no certificate: lpp.pb:"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace orc::fleet
