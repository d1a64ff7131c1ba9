// riganal: the rig and sail analysis of chapter 5 (boat.txtpb + the hull) to
// a rig stage file.
#include "lib/rig/riganal.h"

#include <cmath>
#include <iostream>
#include <map>

#include "lib/boat/boat_file.h"
#include "lib/boat/plausibility.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/io/output_paths.h"
#include "lib/io/partners.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/rig/lpp_adapter.h"
#include "lib/rules/rules.h"
#include "lib/rules/rules_read.h"
#include "lib/rules/stand_ins.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool({"riganal",
                         "Analyse the rig and sails of chapter 5 (areas, centres of effort, "
                         "coefficient sets, spinnaker and flying-headsail inputs, windage, "
                         "default rig weights, RS assessment) and list the sail configurations "
                         "vpp-solve runs.",
                         "riganal boat.txtpb lpp.pb -o rig.pb",
                         "lpp (writes the hull quantities), vpp-solve and da-nmp and certify "
                         "(read rig.pb), orcdump"});
  std::string boat_path, hull_path, output, rules_path;
  orc::rig::RiganalOptions options;
  bool allow_mixed = false;
  tool.app().add_option("boat", boat_path, "Boat file (boat.txtpb)")->required();
  tool.app()
      .add_option("hull", hull_path,
                  "Hull quantities: lpp.pb (from lpp), or a file of hull inputs for riganal "
                  "(orc.v1.RigHullInputs) for a hull without offsets")
      ->required();
  tool.app()
      .add_option("-o,--output", output, "Rig file to write (.pb, .txtpb or .json)")
      ->required();
  tool.app().add_option("--rules", rules_path, "Rules data (default: the compiled-in ORC 2026)");
  tool.app().add_flag("--allow-mixed", allow_mixed, orc::io::kAllowMixedHelp);
  tool.AddRulesDigest();
  const std::map<std::string, orc::v1::CoefficientScheme> schemes{
      {"rs2026", orc::v1::COEFFICIENT_SCHEME_RS_2026},
      {"matrix", orc::v1::COEFFICIENT_SCHEME_RIG_MATRIX}};
  tool.app()
      .add_option("--coefficient-scheme", options.coefficient_scheme,
                  "rs2026: low sets with the RS assessment (5.1.2, default); matrix: the sets of "
                  "Tables 5.3 and 5.6 used before 2026")
      ->transform(CLI::CheckedTransformer(schemes, CLI::ignore_case))
      ->option_text("rs2026|matrix");

  return tool.Run(argc, argv, [&]() {
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    const orc::rules::RulesRead read =
        orc::rules::RulesReadOf(rules.rules, {orc::rig::kRulesRead, orc::boat::kRulesRead});
    if (tool.PrintRulesDigest(read)) return 0;
    orc::io::CheckOutputs({{"-o", output, orc::io::OutputKind::kStage}},
                          {boat_path, hull_path, rules_path});
    std::string why;
    if (!options.IsValid(&why)) throw orc::InputError("riganal: " + why);
    const orc::boat::LoadedBoat boat = orc::boat::ReadBoat(boat_path, rules.rules);
    const orc::rig::LoadedHullInputs hull =
        orc::rig::ReadHullInputs(hull_path, orc::rig::MizzenMastX(boat.boat));
    const std::vector<std::string> mixed = orc::io::CheckPartners(
        {orc::boat::BoatPartner(boat, boat_path),
         orc::io::StagePartner("lpp", hull_path, hull.sha256, hull.provenance)},
        orc::rules::PartnersWith(rules, allow_mixed));
    orc::rig::RiganalResult result =
        orc::rig::RunRiganal(options, boat.boat, hull.hull, rules.rules.rig());
    result.warnings.insert(result.warnings.begin(), mixed.begin(), mixed.end());
    for (std::string& w : orc::boat::RigPlausibility(boat.boat, hull.hull.loa_m,
                                                     &result.rig.rated_areas(), boat_path)) {
      result.warnings.push_back(std::move(w));
    }

    orc::io::ProvenanceBuilder provenance(*orc::v1::RigAnalysis::descriptor(), "riganal");
    provenance.Input("boat", boat.sha256).Input("lpp", hull.sha256).Rules(rules.id);
    provenance.RulesRead(read.parts, read.sha256);
    if (!rules.file_sha256.empty()) provenance.Input("rules", rules.file_sha256);
    provenance.Options(options.Canonical()).StandInsListedIn(hull.provenance);
    provenance.StandIns(
        orc::rules::StandInsIn(rules.rules, {orc::rig::kRulesRead, orc::boat::kRulesRead}));
    for (const std::string& w : result.warnings) {
      provenance.Warning(w);
      tool.Warn(w);
    }
    provenance.StampInto(&result.rig);
    orc::io::WriteStage(output, result.rig);

    const auto& rig = result.rig;
    for (const auto& c : rig.configurations()) {
      tool.Detail(c.name() + ": " + orc::FormatNumber(c.reference_area_m2()) + " m2");
    }
    tool.Summary(
        "wrote " + output + ": " + std::to_string(rig.configurations_size()) +
        " sail configurations, main " +
        orc::FormatNumber(std::round(rig.rated_areas().main_m2() * 100) / 100) + " m2, jib " +
        orc::FormatNumber(std::round(rig.rated_areas().jib_m2() * 100) / 100) + " m2, " +
        std::to_string(rig.defaulted_size()) + " defaults" +
        (result.warnings.empty() ? ""
                                 : ", " + std::to_string(result.warnings.size()) + " warnings"));
    return result.warnings.empty() ? 0 : 2;
  });
}
