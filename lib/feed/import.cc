#include "lib/feed/import.h"

#include <map>

#include "lib/core/error.h"
#include "lib/io/provenance.h"
#include "lib/rating/da_nmp.h"
#include "lib/rating/rules_check.h"
#include "lib/rules/stand_ins.h"

namespace orc::feed {

ImportResult RunImport(const std::vector<std::string>& paths, const rules::LoadedRules& rules) {
  rating::CheckRatingRules(rules.rules.rating());
  ImportResult result;
  std::map<std::string, const FeedCertificate*> first;
  std::vector<std::pair<std::string, FeedContents>> files;
  for (const std::string& path : paths) {
    const io::LoadedFile file = io::LoadFile(path);
    FeedContents contents = ReadFeedFile(file, rules.rules.rating());
    io::ProvenanceBuilder provenance(*orc::v1::Certificate::descriptor(), "orcfeed");
    provenance.Input("feed", file.sha256).Rules(rules.id);
    provenance.StandIns(rules::StandInsIn(rules.rules, {rating::kRulesRead}));
    for (FeedCertificate& c : contents.certificates) provenance.StampInto(&c.certificate);
    files.emplace_back(path, std::move(contents));
  }
  size_t total = 0;
  for (auto& [path, contents] : files) total += contents.certificates.size();
  result.certificates.reserve(total);  // keeps the pointers in `first` valid
  for (auto& [path, contents] : files) {
    for (FeedCertificate& c : contents.certificates) {
      const std::string& ref = c.certificate.identity().ref_no();
      auto seen = first.find(ref);
      if (seen != first.end()) {
        result.bad.push_back({c.source, c.line, ref,
                              "duplicate RefNo, already read from " + seen->second->source + ":" +
                                  std::to_string(seen->second->line) + " — kept that one"});
        continue;
      }
      result.certificates.push_back(std::move(c));
      first[ref] = &result.certificates.back();
    }
    for (BadRecord& b : contents.bad) result.bad.push_back(std::move(b));
  }
  if (result.certificates.empty()) {
    throw InputError(result.bad.empty()
                         ? "no certificates in " + std::to_string(paths.size()) + " feed files"
                         : result.bad[0].Describe() +
                               (result.bad.size() > 1
                                    ? " (and " + std::to_string(result.bad.size() - 1) +
                                          " more bad records; none could be read)"
                                    : ""));
  }
  return result;
}

}  // namespace orc::feed
