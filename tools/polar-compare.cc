// polar-compare: the polars of several boats side by side, as a web page.
#include <string>
#include <vector>

#include "lib/export/polar_compare.h"
#include "lib/export/sailing_polar.h"
#include "lib/io/atomic_file.h"
#include "lib/io/output_paths.h"
#include "lib/rules/rules.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"polar-compare",
       "Compare the polars of two or more boats (certificates, ORC's or certify's, rated polars or "
       "velocity predictions): the polars overlaid per wind speed, the speed differences, and the "
       "time allowances of the selected courses side by side, as one web page.",
       "polar-compare out/fleet/rc12/cert.pb certs/04140004VE8.pb -o compare.html",
       "polar-export, certify, orcfeed import"});
  std::vector<std::string> inputs;
  std::string output, rules_path;
  orc::polars::CompareOptions options;
  CLI::App& app = tool.app();
  app.add_option("polars", inputs, "cert.pb, rated.pb or polar.pb files, two or more")->required();
  app.add_option("-o,--output", output, "Page to write (.html)")->required();
  app.add_option("--angles", options.angles_deg,
                 "True wind angles of the speed tables, degrees, comma-separated "
                 "(default: the certificate's 52,60,75,90,110,120,135,150)")
      ->delimiter(',');
  app.add_option(
      "--rules", rules_path,
      "Rules data file, for the courses of a polar.pb (default: the compiled-in ORC VPP 2026)");

  return tool.Run(argc, argv, [&]() {
    std::vector<std::string> all_inputs = inputs;
    all_inputs.push_back(rules_path);
    orc::io::CheckOutputs({{"-o", output, orc::io::OutputKind::kHtml}}, all_inputs);
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    std::vector<orc::polars::SailingPolar> polars;
    for (const std::string& path : inputs) {
      polars.push_back(orc::polars::ReadSailingPolar(path, rules.rules.rating()));
    }
    const orc::polars::Comparison comparison = orc::polars::CompareOf(polars, options);
    orc::io::WriteFileAtomic(output, orc::polars::ComparisonHtml(comparison));
    tool.Summary("wrote " + output + ": " + std::to_string(polars.size()) + " boats at " +
                 std::to_string(comparison.winds.size()) + " wind speeds");
    return 0;
  });
}
