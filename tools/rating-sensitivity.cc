// rating-sensitivity: what a small change of each measurement does to a
// boat's ratings, by rerunning the pipeline on variants of the boat.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lib/fleet/sensitivity.h"
#include "lib/io/atomic_file.h"
#include "lib/io/output_paths.h"
#include "tools/common/tool.h"

namespace {

namespace fs = std::filesystem;

// This executable's folder: the stage binaries are its neighbours, and
// Makefile.fleet is at the top of the source tree two levels up (build/bin).
fs::path OwnFolder() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path(".") : self.parent_path();
}

// Whether -o names a CSV file, in either case as io::CheckOutputs accepts it.
bool IsCsv(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".csv";
}

}  // namespace

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"rating-sensitivity",
       "What each measurement costs in rating: the boat of BOAT_DIR (boat.off, boat.txtpb) and "
       "variants of it, each with one measurement changed, through the fleet pipeline; the "
       "change of GPH, ILCWA, APHD and OSN in s/NM per unit and per percent of each measurement, "
       "sorted by effect, as a page or CSV.",
       "rating-sensitivity pipelines/sample-fleet/sb8 --vary P=0.1 --vary crew=+20 -o sb8.html",
       "vpp-solve, certify, make -f Makefile.fleet"});
  orc::fleet::SensitivityOptions options;
  std::vector<std::string> varies;
  std::string output, csv;
  options.bin_dir = OwnFolder().string();
  options.makefile = (OwnFolder() / ".." / ".." / "Makefile.fleet").lexically_normal().string();
  CLI::App& app = tool.app();
  app.add_option("boat_dir", options.boat_dir, "Folder with the boat's boat.off and boat.txtpb")
      ->required();
  std::string defaults;
  for (const orc::fleet::VariationSpec& v : orc::fleet::DefaultVariations())
    defaults += (defaults.empty() ? "" : " ") + v.text;
  app.add_option("--vary", varies,
                 "FIELD=DELTA, a change in the measurement's unit or in percent (P=0.1, "
                 "crew=+20, E=-2%); repeatable; default " +
                     defaults + ". Fields:\n" + orc::fleet::MeasurementsHelp());
  app.add_option("-o,--output", output, "Report to write: .html (a page) or .csv")->required();
  app.add_option("--csv", csv, "Also the table as CSV");
  app.add_option("-j,--jobs", options.jobs, "Variants run at once (make -j)")
      ->capture_default_str();
  app.add_option("--work", options.work_dir,
                 "Keep the temporary fleet in this folder; a rerun there redoes only the variants "
                 "that changed (default: a temporary folder, removed)");
  app.add_option("--makefile", options.makefile, "The pipeline's Makefile.fleet")
      ->capture_default_str();
  app.add_option("--bin", options.bin_dir, "Folder of the stage binaries")->capture_default_str();
  app.add_option("--rules", options.rules,
                 "Rules data file for every stage (default: the pipeline's)");

  return tool.Run(argc, argv, [&]() {
    const bool output_csv = IsCsv(output);
    orc::io::CheckOutputs(
        {{"-o", output, output_csv ? orc::io::OutputKind::kCsv : orc::io::OutputKind::kHtml},
         {"--csv", csv, orc::io::OutputKind::kCsv}},
        {options.boat_dir + "/boat.txtpb", options.boat_dir + "/boat.off", options.rules});
    for (const std::string& v : varies) options.variations.push_back(orc::fleet::ParseVariation(v));
    options.progress = [&](const std::string& line) { tool.Detail(line); };
    const orc::fleet::SensitivityResult result = orc::fleet::RunSensitivity(options);
    orc::io::OutputTransaction out;
    out.Add(output,
            output_csv ? orc::fleet::SensitivityCsv(result) : orc::fleet::SensitivityHtml(result));
    if (!csv.empty()) out.Add(csv, orc::fleet::SensitivityCsv(result));
    out.Commit();
    std::string top;
    if (!result.rows.empty() && result.rows[0].ok) {
      const auto& r = result.rows[0];
      char buf[96];
      std::snprintf(buf, sizeof(buf), "; largest %s, %+.2f s/NM GPH per 1 %%",
                    r.measurement.c_str(), r.per_percent[0]);
      top = buf;
    }
    for (const auto& row : result.rows) {
      if (!row.ok) tool.Warn(row.measurement + ": " + row.failure);
    }
    tool.Summary("wrote " + output + ": " + result.boat + ", " +
                 std::to_string(result.rows.size()) + " variants" +
                 (result.failed ? ", " + std::to_string(result.failed) + " failed" : "") + top);
    return result.failed ? 2 : 0;
  });
}
