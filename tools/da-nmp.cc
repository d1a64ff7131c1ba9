// da-nmp: Dynamic Allowance (3.6), non-manual power (3.7) and the RS
// assessment (5.1.2) applied to a velocity prediction.
#include <cstdio>
#include <iostream>

#include "lib/boat/boat_file.h"
#include "lib/core/text.h"
#include "lib/io/output_paths.h"
#include "lib/io/partners.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/rating/da_nmp.h"
#include "lib/rating/da_nmp_input.h"
#include "lib/rating/rating_inputs.h"
#include "lib/rules/rules.h"
#include "lib/rules/rules_read.h"
#include "lib/rules/stand_ins.h"
#include "tools/common/tool.h"

namespace {

std::string Percent(double value) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f %%", value);
  return buf;
}

std::string Why(orc::v1::DaApplication application, const orc::v1::RatingRules& rules) {
  switch (application) {
    case orc::v1::DA_APPLICATION_CRUISER_RACER_APPENDIX_1:
      return "Cruiser/Racer complying with Appendix 1";
    case orc::v1::DA_APPLICATION_OLDER_THAN_LIMIT:
      return "older than " + std::to_string(rules.da().older_than_years()) + " years";
    default: return "not applied";
  }
}

}  // namespace

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"da-nmp",
       "Apply Dynamic Allowance (3.6), the non-manual power penalty (3.7) and the RS assessment "
       "(5.1.2) to a velocity prediction, giving the rated polar certify reads.",
       "da-nmp polar.pb lpp.pb rig.pb boat.txtpb -o rated.pb",
       "vpp-solve (writes polar.pb), riganal (rig.pb), lpp (lpp.pb), certify (reads rated.pb)"});
  std::string polar_path, hull_path, rig_path, boat_path, output, rules_path, da = "rule";
  bool allow_mixed = false;
  CLI::App& app = tool.app();
  app.add_option("polar", polar_path, "Velocity prediction (polar.pb, from vpp-solve)")->required();
  app.add_option("lpp", hull_path, "Hull quantities: lpp.pb (or an orc.v1.RatingHullInputs file)")
      ->required();
  app.add_option("rig", rig_path, "Rig analysis (rig.pb, from riganal)")->required();
  app.add_option("boat", boat_path, "Boat file (boat.txtpb)")->required();
  app.add_option("-o,--output", output, "Rated polar to write (.pb, .txtpb or .json)")->required();
  app.add_option("--rules", rules_path, "Rules data file (default: the compiled-in ORC VPP 2026)");
  app.add_flag("--allow-mixed", allow_mixed, orc::io::kAllowMixedHelp);
  tool.AddRulesDigest();
  app.add_option("--da", da,
                 "Dynamic Allowance: rule (3.6, the default), always or never (studies)")
      ->check(CLI::IsMember({"rule", "always", "never"}))
      ->option_text("rule|always|never");

  return tool.Run(argc, argv, [&]() {
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    const orc::rules::RulesRead read =
        orc::rules::RulesReadOf(rules.rules, {orc::rating::kRulesRead, orc::boat::kRulesRead});
    if (tool.PrintRulesDigest(read)) return 0;
    orc::io::CheckOutputs({{"-o", output, orc::io::OutputKind::kStage}},
                          {polar_path, hull_path, rig_path, boat_path, rules_path});
    orc::v1::Polar polar;
    const std::string polar_sha = orc::io::ReadStageFile(polar_path, &polar);
    const orc::rating::RatingInputs in =
        orc::rating::ReadRatingInputs(hull_path, rig_path, boat_path, rules.rules);

    orc::rating::DaNmpOptions options;
    options.da = da == "always"  ? orc::rating::DaNmpOptions::Da::kAlways
                 : da == "never" ? orc::rating::DaNmpOptions::Da::kNever
                                 : orc::rating::DaNmpOptions::Da::kByRule;
    std::vector<orc::io::Partner> partners = in.partners;
    partners.insert(partners.begin(),
                    orc::io::StagePartner("polar", polar_path, polar_sha, polar.provenance()));
    const std::vector<std::string> mixed =
        orc::io::CheckPartners(partners, orc::rules::PartnersWith(rules, allow_mixed));
    std::vector<std::string> warnings;
    orc::v1::Rated rated =
        orc::rating::RunDaNmp(options, orc::rating::DaNmpInputOf(in.boat, in.rig, in.hull), polar,
                              rules.rules.rating(), polar_path, &warnings);
    warnings.insert(warnings.begin(), mixed.begin(), mixed.end());

    orc::io::ProvenanceBuilder provenance(*orc::v1::Rated::descriptor(), "da-nmp");
    provenance.Input("polar", polar_sha);
    in.RecordIn(&provenance);
    provenance.Rules(rules.id)
        .RulesRead(read.parts, read.sha256)
        .Options("da=" + da)
        .StandInsOf(polar);
    provenance.StandIns(orc::rules::StandInsIn(rules.rules, {orc::rating::kRulesRead}));
    for (const std::string& w : warnings) {
      provenance.Warning(w);
      tool.Warn(w);
    }
    provenance.StampInto(&rated);
    orc::io::WriteStage(output, rated);
    tool.Detail("GPH without credit " + orc::FormatNumber(rated.da().gph_uncredited_s_per_nm()) +
                " s/NM, with credit " + orc::FormatNumber(rated.da().gph_credited_s_per_nm()));
    for (const auto& c : rated.da().credits()) {
      tool.Detail("DA " + c.name() + ": ratio " + orc::FormatNumber(c.ratio()) + ", credit " +
                  Percent(c.credit_percent()));
    }
    tool.Summary(
        "wrote " + output + ": " + std::to_string(rated.winds_size()) + " winds, DA " +
        Percent(rated.da().displayed_percent()) + " (" +
        Why(rated.da().application(), rules.rules.rating()) +
        (rated.da().applied() != (rated.da().application() != orc::v1::DA_APPLICATION_NOT_APPLIED)
             ? ", overridden by --da"
             : "") +
        "), NMP " + Percent(rated.nmp().penalty_percent()) + ", RS " +
        Percent(rated.rs().percent()) +
        (warnings.empty() ? "" : ", " + std::to_string(warnings.size()) + " warnings"));
    return warnings.empty() ? 0 : 2;
  });
}
