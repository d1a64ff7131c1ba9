// vpp-solve: the velocity prediction of chapter 3 (the boat model of
// chapters 5-7 and the equilibrium solver and optimiser) from the hull, rig
// and boat files to polar.pb.
#include "lib/vpp/vpp_solve.h"

#include <cmath>
#include <iostream>
#include <sstream>

#include "lib/aero/aero_model.h"
#include "lib/boat/boat_file.h"
#include "lib/certificate/polar_svg.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/hydro/hydro_model.h"
#include "lib/io/atomic_file.h"
#include "lib/io/output_paths.h"
#include "lib/io/partners.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/rules/rules.h"
#include "lib/rules/rules_read.h"
#include "lib/rules/stand_ins.h"
#include "lib/vpp/report.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"vpp-solve",
       "Predict the yacht's speed (chapter 3): solve the equilibrium of the aero, "
       "hydro and stability models of every sail configuration and VPP run at "
       "every wind speed and angle, with the trim optimised, the beat and run "
       "optima and the best polar.",
       "vpp-solve lpp.pb rig.pb boat.txtpb -o polar.pb --report polar.txt",
       "lpp and riganal (write lpp.pb and rig.pb), da-nmp (reads polar.pb), orcdump"});
  std::string lpp_path, rig_path, boat_path, output, rules_path, report, svg, tws;
  bool allow_mixed = false;
  orc::vpp::VppSolveOptions options;
  CLI::App& app = tool.app();
  app.add_option("lpp", lpp_path, "Hull quantities (lpp.pb, from lpp)")->required();
  app.add_option("rig", rig_path, "Rig analysis (rig.pb, from riganal)")->required();
  app.add_option("boat", boat_path, "Boat file (boat.txtpb)")->required();
  app.add_option("-o,--output", output, "Velocity prediction to write (.pb, .txtpb or .json)")
      ->required();
  app.add_option("--rules", rules_path, "Rules data file (default: the compiled-in ORC VPP 2026)");
  app.add_option("--report", report, "Also write the solved points as a text report");
  app.add_option("--svg", svg, "Also write the best polar as an SVG diagram");
  app.add_option("--tws", tws,
                 "True wind speeds in knots, comma-separated, increasing (default: 2,4,...,24; "
                 "da-nmp and certify need all of them)");
  app.add_flag("--allow-mixed", allow_mixed, orc::io::kAllowMixedHelp);
  tool.AddRulesDigest();

  return tool.Run(argc, argv, [&]() {
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    const orc::rules::RulesRead read =
        orc::rules::RulesReadOf(rules.rules, {orc::vpp::kRulesRead, orc::hydro::kRulesRead,
                                              orc::aero::kRulesRead, orc::boat::kRulesRead});
    if (tool.PrintRulesDigest(read)) return 0;
    using orc::io::OutputKind;
    orc::io::CheckOutputs({{"-o", output, OutputKind::kStage},
                           {"--report", report, OutputKind::kText},
                           {"--svg", svg, OutputKind::kSvg}},
                          {lpp_path, rig_path, boat_path, rules_path});
    if (!tws.empty()) {
      options.polar.tws_ms.clear();
      std::stringstream list(tws);
      std::string item;
      while (std::getline(list, item, ',')) {
        const std::optional<double> kt = orc::ParseNumber(item);
        if (!kt)
          throw orc::InputError("--tws: '" + item +
                                "' — expected wind speeds in knots, e.g. 6,10,16");
        options.polar.tws_ms.push_back(orc::units::KnotsToMs(*kt));
      }
    }
    std::string why;
    if (!options.IsValid(&why)) throw orc::InputError("vpp-solve: " + why);
    orc::v1::Lpp lpp;
    orc::v1::RigAnalysis rig;
    const std::string lpp_sha = orc::io::ReadStageFile(lpp_path, &lpp);
    const std::string rig_sha = orc::io::ReadStageFile(rig_path, &rig);
    const orc::boat::LoadedBoat boat = orc::boat::ReadBoat(boat_path, rules.rules);
    // lpp.pb made from this boat file, rig.pb from this lpp.pb and boat file.
    const std::vector<std::string> mixed =
        orc::io::CheckPartners({orc::io::StagePartner("lpp", lpp_path, lpp_sha, lpp.provenance()),
                                orc::io::StagePartner("rig", rig_path, rig_sha, rig.provenance()),
                                orc::boat::BoatPartner(boat, boat_path)},
                               orc::rules::PartnersWith(rules, allow_mixed));

    orc::vpp::VppSolveResult result =
        orc::vpp::RunVppSolve(options, {&lpp, &rig, &boat.boat, lpp_path, rig_path}, rules.rules);

    orc::io::ProvenanceBuilder provenance(*orc::v1::Polar::descriptor(), "vpp-solve");
    provenance.Input("lpp", lpp_sha)
        .Input("rig", rig_sha)
        .Input("boat", boat.sha256)
        .Rules(rules.id)
        .RulesRead(read.parts, read.sha256);
    if (!rules.file_sha256.empty()) provenance.Input("rules", rules.file_sha256);
    provenance.Options(options.Canonical()).StandInsOf(lpp).StandInsOf(rig);
    provenance.StandIns(
        orc::rules::StandInsIn(rules.rules, {orc::vpp::kRulesRead, orc::hydro::kRulesRead,
                                             orc::aero::kRulesRead, orc::boat::kRulesRead}));
    result.warnings.insert(result.warnings.begin(), mixed.begin(), mixed.end());
    for (const std::string& w : result.warnings) {
      provenance.Warning(w);
      tool.Warn(w);
    }
    provenance.StampInto(&result.polar);
    // All outputs or none.
    orc::io::OutputTransaction out;
    orc::io::WriteStage(&out, output, result.polar);
    if (!report.empty()) out.Add(report, orc::vpp::PolarReport(result.polar));
    if (!svg.empty()) {
      out.Add(svg, orc::certificate::PolarDiagramSvg(orc::certificate::PlotCurvesOf(result.polar),
                                                     640, 640));
    }
    out.Commit();
    const auto& s = result.summary;
    tool.Detail("solver: " + std::to_string(s.sqp_runs) + " SQP solves for " +
                std::to_string(s.points) + " optima, " + std::to_string(s.not_optimal) +
                " balanced short of optimal");
    tool.Summary(
        "wrote " + output + ": " + std::to_string(result.polar.configurations_size()) +
        " sail configurations, " + std::to_string(result.polar.winds_size()) + " wind speeds, " +
        std::to_string(s.points) + " optima (" + std::to_string(s.evaluations) +
        " model evaluations), Flat_8 " + orc::FormatNumber(std::round(result.flat8 * 1000) / 1000) +
        (s.not_converged ? ", " + std::to_string(s.not_converged) + " not converged" : ""));
    return result.warnings.empty() ? 0 : 2;
  });
}
