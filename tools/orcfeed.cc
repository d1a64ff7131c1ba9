// orcfeed: ORC's public rating-data feed (JSON or CSV) to certificate files,
// the recomputation of every published value derivable from a certificate's
// own allowances, and boat folders synthesized from certificates.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "lib/certificate/certificate_html.h"
#include "lib/certificate/certificate_text.h"
#include "lib/core/error.h"
#include "lib/feed/boats.h"
#include "lib/feed/import.h"
#include "lib/feed/recompute.h"
#include "lib/io/atomic_file.h"
#include "lib/io/output_paths.h"
#include "lib/io/stage_file.h"
#include "tools/common/tool.h"

namespace {

void ListBad(const orc::tools::Tool& tool, const std::vector<orc::feed::BadRecord>& bad) {
  for (const auto& b : bad) tool.Warn("left out " + b.Describe());
}

// The records left out, one a line, for the output to record them.
std::string BadList(const std::vector<orc::feed::BadRecord>& bad) {
  std::string text;
  for (const auto& b : bad) text += b.Describe() + "\n";
  return text;
}

// Makes the output folder when it is missing; true when it made it. A file
// in the way or a folder that cannot be made is the user's to fix.
bool PrepareFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (fs::is_directory(status)) return false;
  if (fs::exists(status)) {
    throw orc::InputError(dir, 0, "is a file — -o names the folder to write the certificates into");
  }
  if (!fs::create_directories(dir, ec) || ec) {
    throw orc::InputError(dir, 0, "cannot make this folder: " + ec.message());
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  orc::tools::Tool tool(
      {"orcfeed",
       "Import ORC's public rating-data feed (JSON with its rms array, or CSV) into one "
       "certificate file per certificate, recompute from each certificate's own allowances "
       "every value derivable from them and compare it with the published one, or make one "
       "boat folder per certificate (hull, boat file and the published certificate) for the "
       "fleet pipeline.",
       "orcfeed import FIN.json NOR.csv -o certs/   |   orcfeed recompute FIN.json -o fin.jsonl"
       "   |   orcfeed boats FIN.json -o fleet/ --limit 20",
       "certify (writes certificates from a rated polar), score (reads either), hullgen, "
       "Makefile.fleet, fleet-report, orcdump"});
  CLI::App& app = tool.app();
  app.require_subcommand(1);
  std::string rules_path;
  app.add_option("--rules", rules_path, "Rules data file (default: the compiled-in ORC VPP 2026)");

  std::vector<std::string> import_feeds;
  std::string out_dir, extension = ".pb";
  CLI::App* import = app.add_subcommand("import", "One certificate file per feed certificate");
  import->fallthrough();  // --rules, --quiet, --verbose after the subcommand too
  import->add_option("feeds", import_feeds, "Feed files (.json or .csv)")->required();
  import->add_option("-o,--output", out_dir, "Folder to write <RefNo><ext> into")->required();
  import->add_option("--ext", extension, "Certificate file format: .pb, .txtpb or .json")
      ->check(CLI::IsMember({".pb", ".txtpb", ".json"}))
      ->capture_default_str();
  bool html = false;
  import->add_flag("--html", html, "Also write each certificate as <RefNo>.html, as certify does");
  bool text = false;
  import->add_flag("--text", text,
                   "Also write each certificate as plain text, <RefNo>.txt, as certify does");

  std::vector<std::string> recompute_feeds;
  std::string jsonl;
  bool with_cr = false;
  CLI::App* recompute = app.add_subcommand(
      "recompute", "Published against recomputed values, one JSON object per certificate per line");
  recompute->fallthrough();
  recompute->add_option("feeds", recompute_feeds, "Feed files (.json or .csv)")->required();
  recompute->add_option("-o,--output", jsonl,
                        "JSON Lines file to write (default: standard output)");
  recompute->add_flag("--with-cr", with_cr,
                      "Also compare CR with its rebuild on a spline through the published points");

  std::vector<std::string> boats_feeds;
  std::string fleet_dir;
  orc::feed::BoatsOptions boats_options;
  CLI::App* boats = app.add_subcommand(
      "boats",
      "One boat folder per certificate (FLEET/<RefNo>/boat.off, boat.txtpb, published.pb) whose "
      "lpp and riganal results match the certificate's published data; FLEET/boats.csv says how "
      "nearly, FLEET/left-out.txt lists the certificates that cannot be represented and why");
  boats->fallthrough();
  boats->add_option("feeds", boats_feeds, "Feed files (.json or .csv)")->required();
  boats->add_option("-o,--output", fleet_dir, "Fleet folder to write the boat folders into")
      ->required();
  boats->add_option("--ref", boats_options.ref_nos, "Only these RefNos");
  boats
      ->add_option("--limit", boats_options.limit,
                   "At most this many boats, in feed order (0: all)")
      ->capture_default_str();
  boats->add_option("--jobs,-j", boats_options.jobs, "Certificates fitted in parallel")
      ->capture_default_str();

  return tool.Run(argc, argv, [&]() {
    const orc::rules::LoadedRules rules = orc::rules::RulesFromOption(rules_path);
    if (boats->parsed()) {
      std::filesystem::create_directories(fleet_dir);
      const std::string work = fleet_dir + "/.orcfeed-work";
      std::filesystem::create_directories(work);
      if (!tool.quiet()) {
        boats_options.progress = [](size_t done, size_t total) {
          if (done == total || done % std::max<size_t>(1, total / 20) == 0) {
            std::cerr << "orcfeed: " << done << " of " << total << " certificates fitted\n";
          }
        };
      }
      const orc::feed::BoatsResult result =
          orc::feed::RunBoats(boats_feeds, boats_options, rules, work);
      std::filesystem::remove_all(work);
      orc::feed::WriteFleet(result, fleet_dir);
      ListBad(tool, result.left_out);
      for (const auto& b : result.boats) {
        for (const auto& note : b.notes) tool.Detail(b.ref_no + ": " + note);
      }
      tool.Summary("made " + std::to_string(result.boats.size()) + " boats in " + fleet_dir +
                   " from " + std::to_string(boats_feeds.size()) + " feed files" +
                   (result.left_out.empty()
                        ? ""
                        : ", left out " + std::to_string(result.left_out.size()) +
                              " certificates (listed in left-out.txt)"));
      return result.left_out.empty() ? 0 : 2;
    }
    if (import->parsed()) {
      orc::feed::ImportResult result = orc::feed::RunImport(import_feeds, rules);
      const bool made = PrepareFolder(out_dir);
      try {
        orc::io::OutputTransaction out;
        for (const auto& c : result.certificates) {
          const std::string base = out_dir + "/" + c.certificate.identity().ref_no();
          orc::io::WriteStage(&out, base + extension, c.certificate);
          if (html) {
            out.Add(base + ".html",
                    orc::certificate::CertificateHtml(c.certificate, rules.rules.rating()));
          }
          if (text) {
            out.Add(base + ".txt",
                    orc::certificate::CertificateText(c.certificate, rules.rules.rating()));
          }
        }
        // The list of this run, never an earlier run's.
        const std::string left_out = out_dir + "/left-out.txt";
        if (result.bad.empty()) {
          out.Remove(left_out);
        } else {
          out.Add(left_out, BadList(result.bad));
        }
        out.Commit();
      } catch (...) {
        std::error_code ignored;  // removes the folder only if it is still empty
        if (made) std::filesystem::remove(out_dir, ignored);
        throw;
      }
      ListBad(tool, result.bad);
      tool.Summary("wrote " + std::to_string(result.certificates.size()) + " certificates to " +
                   out_dir + " from " + std::to_string(import_feeds.size()) + " feed files" +
                   (result.bad.empty() ? ""
                                       : ", left out " + std::to_string(result.bad.size()) +
                                             " records (listed in left-out.txt)"));
      return result.bad.empty() ? 0 : 2;
    }
    orc::io::CheckOutputs({{"-o", jsonl, orc::io::OutputKind::kJsonLines}}, recompute_feeds);
    orc::feed::ImportResult result = orc::feed::RunImport(recompute_feeds, rules);
    orc::feed::RecomputeOptions options;
    options.with_cr = with_cr;
    orc::feed::Agreement agreement;
    std::string lines;
    for (const auto& c : result.certificates) {
      const auto comparison = orc::feed::Recompute(rules.rules.rating(), c.certificate, options);
      agreement.Add(comparison);
      lines += orc::feed::ComparisonJson(comparison) + "\n";
    }
    if (jsonl.empty()) {
      std::cout << lines;
    } else {
      orc::io::WriteFileAtomic(jsonl, lines);
    }
    ListBad(tool, result.bad);
    if (!tool.quiet()) std::cerr << agreement.Table();
    tool.Summary(
        "recomputed " + std::to_string(result.certificates.size()) + " certificates" +
        (jsonl.empty() ? "" : " into " + jsonl) +
        (result.bad.empty() ? "" : ", left out " + std::to_string(result.bad.size()) + " records"));
    return result.bad.empty() ? 0 : 2;
  });
}
