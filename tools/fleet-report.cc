// fleet-report: a fleet run's ratings, and where its boats came from
// published certificates, how far the computed ones are from them.
#include <filesystem>

#include "lib/core/text.h"
#include "lib/fleet/fleet_run.h"
#include "lib/fleet/report.h"
#include "lib/io/atomic_file.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"fleet-report",
       "Report a fleet run: every boat's GPH, CDL, ILCWA, APHD, OSN and triple numbers and, for "
       "boats made from published certificates (orcfeed boats), computed against published per "
       "boat and as distributions (median, 90th percentile, worst) with histograms and scatter "
       "plots.",
       "fleet-report out/fleet -o report.html --csv",
       "Makefile.fleet (makes the run), orcfeed boats (boats from certificates), fleet-diff"});
  std::string out_dir, fleet_dir, html, csv;
  CLI::App& app = tool.app();
  app.add_option("out", out_dir, "OUT folder of a fleet run (one folder per boat, with cert.pb)")
      ->required();
  app.add_option("-o,--output", html, "HTML page to write (default: OUT/report.html)");
  app.add_option("--csv", csv, "Also write CSV, one line a boat (default: beside the page, .csv)")
      ->expected(0, 1)
      ->default_str("-");
  app.add_option(
      "--fleet", fleet_dir,
      "Fleet folder with the published certificates (FLEET/<boat>/published.pb); default: "
      "the one the run was made from");

  return tool.Run(argc, argv, [&]() {
    const orc::fleet::FleetRun run = orc::fleet::ReadFleetRun(out_dir, fleet_dir);
    const orc::fleet::FleetReport report = orc::fleet::BuildReport(run);
    if (html.empty()) html = (std::filesystem::path(out_dir) / "report.html").string();
    orc::io::WriteFileAtomic(html, orc::fleet::ReportHtml(report));
    if (tool.app().count("--csv") > 0) {
      if (csv.empty() || csv == "-")
        csv = std::filesystem::path(html).replace_extension(".csv").string();
      orc::io::WriteFileAtomic(csv, orc::fleet::ReportCsv(report));
    }
    int missing = 0;
    for (const auto& b : report.boats) {
      if (!b.problem.empty()) {
        ++missing;
        tool.Detail(b.name + ": " + b.problem);
      }
    }
    std::string line = "wrote " + html + ": " + std::to_string(report.boats.size()) + " boats, " +
                       std::to_string(report.computed) + " computed, " +
                       std::to_string(report.compared) +
                       " compared with their published certificates";
    if (report.compared > 0) {
      line += " (GPH median |diff| " + orc::FormatFixed(report.quantity[0].median, 2) +
              " %, 90th percentile " + orc::FormatFixed(report.quantity[0].p90, 2) + " %)";
    }
    if (missing > 0) {
      tool.Warn(std::to_string(missing) +
                " boats without a computed certificate or with an unreadable file "
                "(listed in the report)");
    }
    tool.Summary(line);
    return missing > 0 ? 2 : 0;
  });
}
