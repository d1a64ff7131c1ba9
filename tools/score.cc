// score: corrected times and places of a race from the entries'
// certificates (ORC's from orcfeed, or this pipeline's from certify).
#include <filesystem>
#include <iostream>

#include "lib/core/error.h"
#include "lib/io/atomic_file.h"
#include "lib/io/output_paths.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/io/text_input.h"
#include "lib/rating/da_nmp.h"
#include "lib/rating/rules_check.h"
#include "lib/rules/rules.h"
#include "lib/rules/stand_ins.h"
#include "lib/scoring/results_render.h"
#include "lib/scoring/score.h"
#include "tools/common/tool.h"

namespace {

// An optional output: given with a path, that path; given alone, beside
// the results file with this extension.
std::string Beside(const std::string& given, const std::string& results, const char* ext) {
  if (given != "-") return given;
  return std::filesystem::path(results).replace_extension(ext).string();
}

}  // namespace

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"score",
       "Score a race: corrected times and places by Time on Distance, Time on Time, triple "
       "number or performance curve, from a race file and the entries' certificates.",
       "score race.txtpb certs/*.pb -o results.pb --text --csv --html",
       "certify and orcfeed (write certificates), orcdump (prints results.pb)"});
  std::string race_path, output, text, csv, html, rules_path;
  std::vector<std::string> certificate_paths;
  CLI::App& app = tool.app();
  app.add_option("race", race_path, "Race file (.txtpb; see pipelines/example-race.txtpb)")
      ->required();
  app.add_option("certificates", certificate_paths, "Certificate files of the entries")->required();
  app.add_option("-o,--output", output, "Results file (.pb, .txtpb or .json)")->required();
  app.add_option("--text", text, "Also write a text table (without FILE: beside -o, .txt)")
      ->expected(0, 1)
      ->default_str("-")
      ->option_text("[FILE.txt]");
  app.add_option("--csv", csv, "Also write CSV (without FILE: beside -o, .csv)")
      ->expected(0, 1)
      ->default_str("-")
      ->option_text("[FILE.csv]");
  app.add_option("--html", html, "Also write HTML (without FILE: beside -o, .html)")
      ->expected(0, 1)
      ->default_str("-")
      ->option_text("[FILE.html]");
  app.add_option("--rules", rules_path, "Rules data file (default: the compiled-in ORC VPP 2026)");

  return tool.Run(argc, argv, [&]() {
    using orc::io::OutputKind;
    auto wanted = [&](const char* option, const std::string& given, const char* ext) {
      return app.count(option) ? Beside(given, output, ext) : std::string();
    };
    const std::string text_path = wanted("--text", text, ".txt");
    const std::string csv_path = wanted("--csv", csv, ".csv");
    const std::string html_path = wanted("--html", html, ".html");
    std::vector<std::string> inputs = certificate_paths;
    inputs.push_back(race_path);
    inputs.push_back(rules_path);
    orc::io::CheckOutputs({{"-o", output, OutputKind::kStage},
                           {"--text", text_path, OutputKind::kText},
                           {"--csv", csv_path, OutputKind::kCsv},
                           {"--html", html_path, OutputKind::kHtml}},
                          inputs);
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    orc::rating::CheckRatingRules(rules.rules.rating());
    orc::v1::Race race;
    orc::io::TextInput input(race_path, &race);
    std::vector<orc::scoring::RaceCertificate> certificates;
    orc::io::ProvenanceBuilder provenance(*orc::v1::Results::descriptor(), "score");
    provenance.Input("race", input.sha256()).Rules(rules.id);
    provenance.StandIns(orc::rules::StandInsIn(rules.rules, {orc::rating::kRulesRead}));
    for (const std::string& path : certificate_paths) {
      orc::scoring::RaceCertificate c;
      provenance.Input("certificate", orc::io::ReadStageFile(path, &c.certificate));
      provenance.StandInsOf(c.certificate);
      c.path = path;
      certificates.push_back(std::move(c));
    }
    orc::scoring::CheckRace(input, race, certificates, rules.rules.rating());
    orc::v1::Results results = orc::scoring::RunScore(rules.rules.rating(), race, certificates);
    provenance.StampInto(&results);
    orc::io::OutputTransaction out;
    orc::io::WriteStage(&out, output, results);
    if (!text_path.empty()) out.Add(text_path, orc::scoring::ResultsText(results));
    if (!csv_path.empty()) out.Add(csv_path, orc::scoring::ResultsCsv(results));
    if (!html_path.empty()) out.Add(html_path, orc::scoring::ResultsHtml(results));
    out.Commit();
    tool.Detail(orc::scoring::ResultsText(results));
    int finished = 0;
    for (const auto& r : results.results())
      finished += r.status() == orc::v1::ENTRY_STATUS_FINISHED;
    tool.Summary("wrote " + output + ": " + std::to_string(results.results_size()) + " entries, " +
                 std::to_string(finished) + " finished; " + results.method());
    return 0;
  });
}
