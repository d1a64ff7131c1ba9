#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/feed/import.h"
#include "lib/fleet/diff.h"
#include "lib/fleet/fleet_run.h"
#include "lib/fleet/report.h"
#include "lib/fleet/stats.h"
#include "lib/fleet/svg_plot.h"
#include "lib/io/stage_file.h"
#include "lib/rules/rules.h"
#include "tests/support/test_data.h"

namespace orc::fleet {
namespace {

namespace fs = std::filesystem;

// The two certificates of the fixture feed, as published.
std::vector<orc::v1::Certificate> Published() {
  const feed::ImportResult r =
      feed::RunImport({orc::testing::FixturePath("feed/fin-excerpt.json")}, rules::DefaultRules());
  std::vector<orc::v1::Certificate> out;
  for (const auto& c : r.certificates) out.push_back(c.certificate);
  return out;
}

// A "computed" certificate: the published one with every time allowance
// times `time` (so every boat speed divided by it) and GPH times `gph`.
orc::v1::Certificate Computed(orc::v1::Certificate c, double time, double gph) {
  auto* a = c.mutable_allowances();
  for (auto* row : {a->mutable_beat_s_per_nm(), a->mutable_run_s_per_nm()}) {
    for (double& v : *row) v *= time;
  }
  for (auto& row : *a->mutable_fixed_angles()) {
    for (double& v : *row.mutable_s_per_nm()) v *= time;
  }
  c.mutable_scoring()->set_gph_s_per_nm(c.scoring().gph_s_per_nm() * gph);
  c.set_source(orc::v1::CERTIFICATE_SOURCE_CERTIFY);
  return c;
}

FleetRun MakeRun(const std::vector<orc::v1::Certificate>& computed,
                 const std::vector<orc::v1::Certificate>& published) {
  FleetRun run;
  run.out_dir = "out";
  for (size_t i = 0; i < published.size(); ++i) {
    BoatRun b;
    b.name = published[i].identity().ref_no();
    if (i < computed.size()) {
      b.computed = computed[i];
    } else {
      b.problem = "no cert.pb (see summary.txt)";
    }
    b.published = published[i];
    run.boats.push_back(b);
  }
  return run;
}

// Fields of a CSV line, commas inside quotes not counted.
size_t CsvFields(std::string_view line) {
  size_t n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++n;
  }
  return n;
}

TEST(Stats, QuantilesAndTheWorst) {
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 0.9), 10);
  const Distribution d = DistributionOf({{1.0, "a"}, {-3.0, "b"}, {2.0, "c"}});
  EXPECT_EQ(d.count, 3);
  EXPECT_DOUBLE_EQ(d.median, 2);
  EXPECT_DOUBLE_EQ(d.worst, -3);  // signed: the magnitude ranks it
  EXPECT_EQ(d.worst_label, "b");
  EXPECT_EQ(DistributionOf({}).count, 0);
}

TEST(Svg, HistogramCountsEveryValueAndMarksTheClipped) {
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(i * 0.01);  // 0 .. 0.99
  v.push_back(50);                                      // a wild one
  HistogramSpec spec{"title <x>", "x, %", 10, 0.01};
  const std::string svg = HistogramSvg(v, spec);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("title &lt;x&gt;"), std::string::npos);
  EXPECT_NE(svg.find("1 beyond"), std::string::npos);
  int counted = 0;
  const std::regex bar(": ([0-9]+)</title></rect>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), bar); it != std::sregex_iterator();
       ++it) {
    counted += std::stoi((*it)[1]);
  }
  EXPECT_EQ(counted, 101);
  EXPECT_EQ(svg, HistogramSvg(v, spec));  // same bytes every time
  EXPECT_NE(HistogramSvg({}, spec).find("no values"), std::string::npos);
}

TEST(Svg, ScatterHasEveryPointAndTheIdentityLine) {
  const std::string svg = ScatterSvg({{1, 1, "a"}, {2, 3, "b & c"}}, {"t", "x", "y"});
  // A whole SVG element, to embed in the report page as it is.
  EXPECT_EQ(svg.rfind("<svg xmlns=", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_NE(svg.find("<title>b &amp; c</title>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);
  size_t circles = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
    ++circles;
  EXPECT_EQ(circles, 2u);
}

TEST(Svg, NiceTicks) {
  EXPECT_EQ(NiceTicks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const std::vector<double> t = NiceTicks(-0.3, 0.7, 5), want = {-0.2, 0, 0.2, 0.4, 0.6};
  ASSERT_EQ(t.size(), want.size());
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], want[i], 1e-12);
}

TEST(Report, ComputedAgainstPublished) {
  const auto published = Published();
  ASSERT_EQ(published.size(), 2u);
  // Boat 1: allowances 2 % shorter (speeds +2.0408 %), GPH 1 % higher; boat
  // 2: allowances 1 % longer (speeds -0.9901 %), GPH unchanged.
  const FleetRun run =
      MakeRun({Computed(published[0], 0.98, 1.01), Computed(published[1], 1.01, 1.0)}, published);
  const FleetReport r = BuildReport(run);
  EXPECT_EQ(r.computed, 2);
  EXPECT_EQ(r.compared, 2);
  ASSERT_EQ(r.quantity.size(), Quantities().size());
  EXPECT_NEAR(r.boats[0].delta_percent[0], 1.0, 1e-9);
  EXPECT_NEAR(r.boats[1].delta_percent[0], 0.0, 1e-9);
  EXPECT_NEAR(r.quantity[0].median, 0.5, 1e-9);
  EXPECT_NEAR(r.quantity[0].worst, 1.0, 1e-9);
  EXPECT_EQ(r.quantity[0].worst_label, "04140004VE8");
  // Every cell of both tables: 10 courses x 9 wind speeds each.
  EXPECT_EQ(r.speeds.count, 2 * 10 * 9);
  EXPECT_NEAR(r.speeds.worst, (1 / 0.98 - 1) * 100, 1e-9);
  // Half the cells each way: the median falls between the two.
  EXPECT_NEAR(r.speeds.median, 0.5 * ((1 / 0.98 - 1) * 100 + (1 - 1 / 1.01) * 100), 1e-9);
  EXPECT_NEAR(r.boats[1].worst_speed_percent, (1 / 1.01 - 1) * 100, 1e-9);
  EXPECT_EQ(r.courses.front(), "beat");
  EXPECT_EQ(r.courses.back(), "run");
  ASSERT_EQ(r.speed_cells.size(), 10u);
  EXPECT_EQ(r.speed_cells[3][2].count, 2);

  const std::string html = ReportHtml(r);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<h2>Computed against published</h2>"), std::string::npos);
  size_t svgs = 0;
  for (size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
    ++svgs;
  EXPECT_EQ(svgs, Quantities().size() + 2);  // a histogram each, speeds, the GPH scatter
  EXPECT_NE(html.find("Satusaari"), std::string::npos);
  EXPECT_EQ(html, ReportHtml(BuildReport(run)));

  const std::string csv = ReportCsv(r);
  const auto lines = SplitLines(csv);
  ASSERT_GE(lines.size(), 3u);
  for (size_t i = 1; i < 3; ++i) EXPECT_EQ(CsvFields(lines[i]), CsvFields(lines[0])) << lines[i];
  EXPECT_NE(csv.find("04140004VE8,Satusaari,C,"), std::string::npos);
}

TEST(Report, BoatsWithoutAComputedCertificateAreListed) {
  const auto published = Published();
  const FleetReport r = BuildReport(MakeRun({Computed(published[0], 1, 1)}, published));
  EXPECT_EQ(r.computed, 1);
  EXPECT_EQ(r.compared, 1);
  EXPECT_EQ(r.boats[1].problem, "no cert.pb (see summary.txt)");
  EXPECT_NE(ReportHtml(r).find("no cert.pb"), std::string::npos);
  // Computed certificates only (a fleet without published ones): the GPH of
  // the fleet.
  FleetRun bare = MakeRun({Computed(published[0], 1, 1), Computed(published[1], 1, 1)}, published);
  for (auto& b : bare.boats) b.published.reset();
  const std::string html = ReportHtml(BuildReport(bare));
  EXPECT_NE(html.find("No boat has a published certificate"), std::string::npos);
  EXPECT_NE(html.find("GPH of the fleet"), std::string::npos);
}

TEST(FleetRunTest, ReadsTheFoldersOfARun) {
  const auto published = Published();
  const std::string root = orc::testing::TempDir("fleet-run");
  const std::string out = root + "/out", fleet = root + "/fleet";
  for (const auto& c : published) {
    fs::create_directories(out + "/" + c.identity().ref_no());
    fs::create_directories(fleet + "/" + c.identity().ref_no());
    io::WriteStage(fleet + "/" + c.identity().ref_no() + "/published.pb", c);
  }
  io::WriteStage(out + "/04140004VE8/cert.pb", Computed(published[0], 1, 1));
  std::ofstream(out + "/04140004WH2/cert.pb") << "not a certificate";
  fs::create_directories(out + "/.make");
  std::ofstream(out + "/.make/fleet") << fleet << "\n";
  const FleetRun run = ReadFleetRun(out, "");
  EXPECT_EQ(run.fleet_dir, fleet);
  ASSERT_EQ(run.boats.size(), 2u);  // .make is not a boat
  EXPECT_TRUE(run.boats[0].computed.has_value());
  EXPECT_TRUE(run.boats[0].published.has_value());
  EXPECT_TRUE(run.boats[0].problem.empty()) << run.boats[0].problem;
  EXPECT_FALSE(run.boats[1].computed.has_value());
  EXPECT_NE(run.boats[1].problem.find("cert.pb"), std::string::npos) << run.boats[1].problem;
  EXPECT_TRUE(run.boats[1].published.has_value());
  EXPECT_THROW(ReadFleetRun(root + "/nothing", ""), InputError);
}

TEST(Diff, TheSameRunChangesNothing) {
  const auto published = Published();
  const FleetRun a =
      MakeRun({Computed(published[0], 1, 1), Computed(published[1], 1, 1)}, published);
  const FleetDiff d = BuildDiff(a, a);
  EXPECT_EQ(d.in_both, 2);
  EXPECT_EQ(d.changed, 0);
  EXPECT_EQ(d.rank_changes, 0);
  EXPECT_EQ(d.quantity[0].worst, 0);
  EXPECT_NE(DiffHtml(d).find("No boat changed rank"), std::string::npos);
}

TEST(Diff, ChangesRanksAndTheLargestSpeedChange) {
  auto published = Published();
  for (auto& c : published) c.mutable_identity()->set_division("C");  // one division
  const FleetRun a =
      MakeRun({Computed(published[0], 1, 1), Computed(published[1], 1, 1)}, published);
  const double gph0 = published[0].scoring().gph_s_per_nm(),
               gph1 = published[1].scoring().gph_s_per_nm();
  ASSERT_NE(gph0, gph1);
  // B: the first boat's GPH moved past the second's, one cell of its table
  // 5 % slower (allowance 5 % longer at 12 kt, 90 degrees).
  orc::v1::Certificate moved = Computed(published[0], 1, 1);
  moved.mutable_scoring()->set_gph_s_per_nm(gph0 < gph1 ? gph1 + 1 : gph1 - 1);
  auto* row = moved.mutable_allowances()->mutable_fixed_angles(3);
  ASSERT_EQ(row->twa_deg(), 90);
  row->set_s_per_nm(4, row->s_per_nm(4) * 1.05);
  const FleetRun b = MakeRun({moved, Computed(published[1], 1, 1)}, published);
  const FleetDiff d = BuildDiff(a, b);
  EXPECT_EQ(d.changed, 1);
  EXPECT_EQ(d.rank_changes, 2);
  EXPECT_NE(d.boats[0].rank_a, d.boats[0].rank_b);
  EXPECT_NEAR(d.boats[0].worst_speed_percent, (1 / 1.05 - 1) * 100, 1e-9);
  EXPECT_EQ(d.boats[0].worst_speed_at, "12 kt, 90\u00b0");
  EXPECT_NEAR(d.boats[0].change[0], moved.scoring().gph_s_per_nm() - gph0, 1e-9);
  const std::string html = DiffHtml(d);
  EXPECT_NE(html.find("Ranks in the division"), std::string::npos);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  const std::string csv = DiffCsv(d);
  EXPECT_NE(csv.find("12 kt, 90\u00b0"), std::string::npos);
}

TEST(Diff, BoatsInOneRunOnly) {
  const auto published = Published();
  const FleetRun a =
      MakeRun({Computed(published[0], 1, 1), Computed(published[1], 1, 1)}, published);
  const FleetRun b = MakeRun({Computed(published[0], 1, 1)}, published);
  const FleetDiff d = BuildDiff(a, b);
  EXPECT_EQ(d.in_both, 1);
  EXPECT_TRUE(d.boats[1].in_a);
  EXPECT_FALSE(d.boats[1].in_b);
  EXPECT_NE(DiffHtml(d).find("rated only in A"), std::string::npos);
}

}  // namespace
}  // namespace orc::fleet
