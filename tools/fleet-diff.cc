// fleet-diff: what changed between two runs of the same fleet.
#include <filesystem>

#include "lib/fleet/diff.h"
#include "lib/fleet/fleet_run.h"
#include "lib/io/atomic_file.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool({"fleet-diff",
                         "Compare two runs of the same fleet (a rules edit, a swapped stage): per "
                         "boat the change of GPH, ILCWA, APHD, OSN and CDL and the largest "
                         "boat-speed change with where it is, the boats whose rank in their "
                         "division changed, and histograms of the changes.",
                         "fleet-diff out/before out/after -o diff.html --csv",
                         "Makefile.fleet (makes the runs), fleet-report"});
  std::string a_dir, b_dir, html = "diff.html", csv;
  CLI::App& app = tool.app();
  app.add_option("a", a_dir, "OUT folder of the first run")->required();
  app.add_option("b", b_dir, "OUT folder of the second run")->required();
  app.add_option("-o,--output", html, "HTML page to write")->capture_default_str();
  app.add_option("--csv", csv, "Also write CSV, one line a boat (default: beside the page, .csv)")
      ->expected(0, 1)
      ->default_str("-");

  return tool.Run(argc, argv, [&]() {
    const orc::fleet::FleetDiff diff = orc::fleet::BuildDiff(orc::fleet::ReadFleetRun(a_dir, ""),
                                                             orc::fleet::ReadFleetRun(b_dir, ""));
    orc::io::WriteFileAtomic(html, orc::fleet::DiffHtml(diff));
    if (tool.app().count("--csv") > 0) {
      if (csv.empty() || csv == "-")
        csv = std::filesystem::path(html).replace_extension(".csv").string();
      orc::io::WriteFileAtomic(csv, orc::fleet::DiffCsv(diff));
    }
    tool.Summary("wrote " + html + ": " + std::to_string(diff.in_both) +
                 " boats rated in both runs, " + std::to_string(diff.changed) + " changed, " +
                 std::to_string(diff.rank_changes) + " with another rank in their division");
    return 0;
  });
}
