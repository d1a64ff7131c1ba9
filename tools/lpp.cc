// lpp: the Lines Processing Program (chapter 4): a Hull stage file to an Lpp
// stage file with every hull quantity the VPP needs.
#include <iostream>
#include <optional>

#include "lib/boat/boat_file.h"
#include "lib/boat/plausibility.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/io/output_paths.h"
#include "lib/io/partners.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/lpp/boat_inputs.h"
#include "lib/lpp/lpp.h"
#include "lib/lpp/report.h"
#include "lib/rig/sail_inventory.h"
#include "lib/rules/rules.h"
#include "lib/rules/rules_read.h"
#include "lib/rules/stand_ins.h"
#include "proto/hull.pb.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"lpp",
       "Lines processing (ORC VPP chapter 4): strip the appendages, float the hull in "
       "measurement and sailing trim, and compute lengths, BTR, MHSD, appendage "
       "strips, righting moments and the VPP's heel and volume tables.",
       "lpp hull.pb boat.txtpb -o lpp.pb --report",
       "off2hull (writes hull.pb), riganal, vpp-solve, certify (read lpp.pb), orcdump"});
  std::string hull_path, boat_path, output, rules_path, show_path;
  bool report = false, allow_mixed = false;
  orc::lpp::LppOptions options;
  std::vector<double> heel_deg;
  double rm_step_deg = orc::units::Degrees(options.rm_curve_step_rad);
  auto& app = tool.app();
  app.add_option("hull", hull_path, "Hull stage file (from off2hull)");
  app.add_option("boat", boat_path,
                 "Boat file (boat.txtpb) with freeboards, inclining test, crew, sails and DXT "
                 "appendages; without it the hull floats at the offsets' Z = 0 with defaults");
  app.add_option("-o,--output", output, "Lpp file to write (.pb, .txtpb or .json)");
  app.add_option("--rules", rules_path, "Rules data file replacing the compiled-in ORC 2026 data");
  app.add_flag("--allow-mixed", allow_mixed, orc::io::kAllowMixedHelp);
  tool.AddRulesDigest();
  app.add_flag("--report", report, "Print the LPP printout to stdout");
  app.add_option("--show", show_path, "Print the LPP printout of an existing lpp.pb and exit");
  app.add_option("--heel-table-deg", heel_deg,
                 "Heel angles of the VPP table (default 0 to 60 by 5)")
      ->delimiter(',');
  app.add_option("--rm-step-deg", rm_step_deg, "Step of the righting arm curve (default 2)");
  app.add_option("--volume-rows", options.volume_rows, "Rows of the volume table (default 11)");
  app.add_option("--mesh-samples", options.mesh_samples,
                 "Points per girth of the wetted-surface mesh (default 96)");

  return tool.Run(argc, argv, [&]() {
    if (!show_path.empty()) {
      std::cout << orc::lpp::LppReport(orc::io::ReadStage<orc::v1::Lpp>(show_path));
      return 0;
    }
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    const orc::rules::RulesRead read = orc::rules::RulesReadOf(
        rules.rules,
        {orc::lpp::kRulesRead, orc::boat::kRulesRead, orc::rig::kInventoryAreasRulesRead});
    if (tool.PrintRulesDigest(read)) return 0;
    if (hull_path.empty() || output.empty()) {
      throw orc::InputError("lpp: a hull file and -o OUTPUT are required (or --show lpp.pb)");
    }
    orc::io::CheckOutputs({{"-o", output, orc::io::OutputKind::kStage}},
                          {hull_path, boat_path, rules_path});
    if (!heel_deg.empty()) {
      options.heel_table_rad.clear();
      for (double d : heel_deg) options.heel_table_rad.push_back(orc::units::Radians(d));
    }
    options.rm_curve_step_rad = orc::units::Radians(rm_step_deg);
    orc::v1::Hull hull;
    const std::string hull_sha = orc::io::ReadStageFile(hull_path, &hull);
    orc::lpp::LppInputs inputs;
    std::optional<orc::boat::LoadedBoat> boat;
    std::vector<orc::io::Partner> partners{
        orc::io::StagePartner("hull", hull_path, hull_sha, hull.provenance())};
    if (!boat_path.empty()) {
      boat = orc::boat::ReadBoat(boat_path, rules.rules);
      partners.push_back(orc::boat::BoatPartner(*boat, boat_path));
      // The rated sail areas are riganal's formulas (lib/rig).
      inputs = orc::lpp::InputsFromBoat(boat->boat,
                                        orc::rig::InventoryAreasOf(boat->boat, rules.rules.rig()),
                                        boat_path, rules.rules.lpp());
    }
    const std::vector<std::string> mixed =
        orc::io::CheckPartners(partners, orc::rules::PartnersWith(rules, allow_mixed));
    orc::lpp::LppResult result =
        orc::lpp::RunLpp(hull, hull_path, inputs, options, rules.rules.lpp());
    result.warnings.insert(result.warnings.begin(), mixed.begin(), mixed.end());
    if (boat) {
      for (std::string& w :
           orc::boat::HullPlausibility(boat->boat, orc::boat::HullFactsOf(result.lpp), boat_path)) {
        result.warnings.push_back(std::move(w));
      }
    }

    orc::io::ProvenanceBuilder provenance(*orc::v1::Lpp::descriptor(), "lpp");
    provenance.Input("hull", hull_sha);
    if (boat) provenance.Input("boat", boat->sha256);
    if (!rules.file_sha256.empty()) provenance.Input("rules", rules.file_sha256);
    provenance.Rules(rules.id).RulesRead(read.parts, read.sha256);
    provenance.Options(options.Canonical()).StandInsOf(hull);
    provenance.StandIns(orc::rules::StandInsIn(rules.rules, {orc::lpp::kRulesRead}));
    if (boat) {
      provenance.StandIns(orc::rules::StandInsIn(
          rules.rules, {orc::boat::kRulesRead, orc::rig::kInventoryAreasRulesRead}));
    }
    for (const std::string& w : result.warnings) {
      provenance.Warning(w);
      tool.Warn(w);
    }
    provenance.StampInto(&result.lpp);
    orc::io::WriteStage(output, result.lpp);
    if (report) std::cout << orc::lpp::LppReport(result.lpp);
    const auto& s = result.lpp.sailing_trim();
    tool.Summary(
        "wrote " + output + ": DSPL " + orc::FormatNumber(std::round(s.displacement_kg())) +
        " kg, LSM1 " + orc::FormatNumber(std::round(s.lengths().lsm1_m() * 1e4) / 1e4) +
        " m, BTR " + orc::FormatNumber(std::round(s.btr() * 1e4) / 1e4) + ", MHSD " +
        orc::FormatNumber(std::round(result.lpp.draft().mhsd_m() * 1e4) / 1e4) + " m, LPS " +
        orc::FormatNumber(std::round(orc::units::Degrees(result.lpp.stability().lps_rad()) * 10) /
                          10) +
        " deg" +
        (result.warnings.empty() ? ""
                                 : ", " + std::to_string(result.warnings.size()) + " warnings"));
    return result.warnings.empty() ? 0 : 2;
  });
}
