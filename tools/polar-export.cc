// polar-export: a boat's polar out to routing and instrument software.
#include <string>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/export/polar_export.h"
#include "lib/export/polar_grid.h"
#include "lib/export/sailing_polar.h"
#include "lib/io/atomic_file.h"
#include "lib/io/output_paths.h"
#include "lib/rules/rules.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"polar-export",
       "Write a boat's polar (from a certificate, ORC's or certify's, or a velocity prediction) "
       "for weather routing and instruments: CSV grid, Expedition text, the OpenCPN/qtVlm "
       "semicolon grid or JSON, with the beat and run VMG points at their angles.",
       "polar-export out/fleet/rc12/cert.pb -o rc12.txt --format expedition --efficiency 0.95",
       "certify (cert.pb), vpp-solve (polar.pb), orcfeed import (ORC's certificates), "
       "polar-compare"});
  std::string input, output, format_name, rules_path;
  orc::polars::ExportOptions options;
  double step_deg = 0;
  CLI::App& app = tool.app();
  app.add_option("polar", input, "cert.pb, rated.pb or polar.pb (or their .txtpb/.json forms)")
      ->required();
  app.add_option("-o,--output", output,
                 "File to write: .csv (CSV grid), .txt (Expedition), .pol (OpenCPN/qtVlm), .json")
      ->required();
  app.add_option("--format", format_name,
                 "csv, expedition, opencpn or qtvlm (the same semicolon grid), json "
                 "(default: from the file name)");
  app.add_option("--efficiency", options.efficiency,
                 "Multiply every boat speed by this factor (e.g. 0.9)")
      ->default_val(1.0);
  auto* angles = app.add_option("--angles", options.angles_deg,
                                "True wind angles of the rows, degrees, comma-separated "
                                "(default: every 5 from 30 to 180)")
                     ->delimiter(',');
  app.add_option("--step", step_deg, "Rows every STEP degrees from STEP to 180 instead")
      ->excludes(angles);
  app.add_option(
      "--rules", rules_path,
      "Rules data file, for the courses of a polar.pb (default: the compiled-in ORC VPP 2026)");

  return tool.Run(argc, argv, [&]() {
    options.format = orc::polars::FormatForOutput(output, format_name);
    if (orc::io::PathKey(output) == orc::io::PathKey(input) ||
        (!rules_path.empty() && orc::io::PathKey(output) == orc::io::PathKey(rules_path))) {
      throw orc::InputError("-o " + output + ": is an input — expected a new file name");
    }
    if (app.count("--step")) options.angles_deg = orc::polars::AnglesEvery(step_deg);
    std::string why;
    if (!options.IsValid(&why)) throw orc::InputError("polar-export: " + why);
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    const orc::polars::SailingPolar polar =
        orc::polars::ReadSailingPolar(input, rules.rules.rating());
    orc::io::WriteFileAtomic(output, orc::polars::ExportPolar(polar, options));
    tool.Detail(polar.label + ": " + polar.description);
    const std::string scaled =
        options.efficiency != 1 ? ", efficiency " + orc::FormatNumber(options.efficiency) : "";
    tool.Summary("wrote " + output + " (" + orc::polars::FormatName(options.format) + ", " +
                 std::to_string(polar.winds.size()) + " wind speeds, " + polar.label + scaled +
                 ")");
    return 0;
  });
}
