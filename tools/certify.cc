// certify: the rating certificate of a rated polar (chapter 8), as a
// certificate file and for people as HTML and plain text.
#include <iostream>

#include "lib/boat/boat_file.h"
#include "lib/certificate/certificate_html.h"
#include "lib/certificate/certificate_text.h"
#include "lib/certificate/certify.h"
#include "lib/certificate/certify_input.h"
#include "lib/core/text.h"
#include "lib/io/atomic_file.h"
#include "lib/io/output_paths.h"
#include "lib/io/partners.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/rating/da_nmp.h"
#include "lib/rating/rating_inputs.h"
#include "lib/rules/rules.h"
#include "lib/rules/rules_read.h"
#include "lib/rules/stand_ins.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"certify",
       "Compute the rating certificate of a rated polar: time allowances, selected courses, "
       "single and triple numbers, GPH and CDL (chapter 8), with an HTML page and a text version.",
       "certify rated.pb lpp.pb rig.pb boat.txtpb -o cert.pb --html cert.html --text cert.txt",
       "da-nmp (writes rated.pb), score (reads cert.pb), orcfeed (ORC's certificates)"});
  std::string rated_path, hull_path, rig_path, boat_path, output, html, text, rules_path;
  orc::certificate::CertifyOptions options;
  bool allow_mixed = false;
  CLI::App& app = tool.app();
  app.add_option("rated", rated_path, "Rated polar (rated.pb, from da-nmp)")->required();
  app.add_option("lpp", hull_path, "Hull quantities: lpp.pb (or an orc.v1.RatingHullInputs file)")
      ->required();
  app.add_option("rig", rig_path, "Rig analysis (rig.pb, from riganal)")->required();
  app.add_option("boat", boat_path, "Boat file (boat.txtpb)")->required();
  app.add_option("-o,--output", output, "Certificate to write (.pb, .txtpb or .json)")->required();
  app.add_option("--html", html, "Also write the certificate as a self-contained HTML page");
  app.add_option("--text", text, "Also write the certificate as plain text");
  app.add_option("--ref-no", options.ref_no,
                 "The certificate's RefNo (default: the sail number without blanks)");
  app.add_option("--issue-date", options.issue_date, "Issue date, YYYY-MM-DD (default: none)");
  app.add_option("--valid-until", options.valid_until,
                 "Last day of validity, YYYY-MM-DD (default: 31 December of the rating year)");
  app.add_option("--rules", rules_path, "Rules data file (default: the compiled-in ORC VPP 2026)");
  app.add_flag("--allow-mixed", allow_mixed, orc::io::kAllowMixedHelp);
  tool.AddRulesDigest();

  return tool.Run(argc, argv, [&]() {
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    const orc::rules::RulesRead read =
        orc::rules::RulesReadOf(rules.rules, {orc::rating::kRulesRead, orc::boat::kRulesRead});
    if (tool.PrintRulesDigest(read)) return 0;
    using orc::io::OutputKind;
    orc::io::CheckOutputs({{"-o", output, OutputKind::kStage},
                           {"--html", html, OutputKind::kHtml},
                           {"--text", text, OutputKind::kText}},
                          {rated_path, hull_path, rig_path, boat_path, rules_path});
    orc::v1::Rated rated;
    const std::string rated_sha = orc::io::ReadStageFile(rated_path, &rated);
    const orc::rating::RatingInputs in =
        orc::rating::ReadRatingInputs(hull_path, rig_path, boat_path, rules.rules);
    std::vector<orc::io::Partner> partners = in.partners;
    partners.insert(partners.begin(),
                    orc::io::StagePartner("rated", rated_path, rated_sha, rated.provenance()));
    const std::vector<std::string> mixed =
        orc::io::CheckPartners(partners, orc::rules::PartnersWith(rules, allow_mixed));

    orc::v1::Certificate certificate = orc::certificate::RunCertify(
        options, orc::certificate::CertifyInputOf(in.boat, in.rig, in.hull, in.lpp.get()), rated,
        rules.rules.rating(), rated_path);
    orc::io::ProvenanceBuilder provenance(*orc::v1::Certificate::descriptor(), "certify");
    provenance.Input("rated", rated_sha);
    in.RecordIn(&provenance);
    provenance.Rules(rules.id)
        .RulesRead(read.parts, read.sha256)
        .Options("ref_no=" + options.ref_no + "\nissue_date=" + options.issue_date +
                 (options.valid_until.empty() ? "" : "\nvalid_until=" + options.valid_until));
    provenance.StandInsOf(rated).StandIns(
        orc::rules::StandInsIn(rules.rules, {orc::rating::kRulesRead}));
    for (const std::string& w : mixed) {
      provenance.Warning(w);
      tool.Warn(w);
      certificate.add_notes("Warning, certify: " + w);  // on the certificate's face too
    }
    provenance.StampInto(&certificate);
    orc::io::OutputTransaction out;
    orc::io::WriteStage(&out, output, certificate);
    if (!html.empty()) {
      out.Add(html, orc::certificate::CertificateHtml(certificate, rules.rules.rating()));
    }
    if (!text.empty()) {
      out.Add(text, orc::certificate::CertificateText(certificate, rules.rules.rating()));
    }
    out.Commit();
    for (const std::string& note : certificate.notes()) tool.Detail("note: " + note);
    const auto& s = certificate.scoring();
    tool.Summary("wrote " + output + " (RefNo " + certificate.identity().ref_no() + "): GPH " +
                 orc::FormatNumber(s.gph_s_per_nm()) + " s/NM, APHD " +
                 orc::FormatNumber(s.all_purpose().tod_s_per_nm()) + ", ILCWA " +
                 orc::FormatNumber(s.windward_leeward().tod_s_per_nm()) + ", CDL " +
                 orc::FormatNumber(s.cdl_m()) + " m" +
                 (mixed.empty() ? "" : ", " + std::to_string(mixed.size()) + " warnings"));
    return mixed.empty() ? 0 : 2;
  });
}
