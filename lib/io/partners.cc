#include "lib/io/partners.h"

#include <algorithm>

#include "lib/core/error.h"

namespace orc::io {
namespace {

// A role in a user's words.
std::string RoleName(const std::string& role) {
  if (role == "offsets") return "offset file";
  if (role == "hull") return "hull file (hull.pb)";
  if (role == "boat") return "boat file";
  if (role == "lpp") return "lpp.pb";
  if (role == "rig") return "rig.pb";
  if (role == "polar") return "polar.pb";
  if (role == "rated") return "rated.pb";
  return role + " file";
}

std::string Short(const std::string& sha256) { return "sha256 " + sha256.substr(0, 12) + "…"; }

const orc::v1::InputDigest* MadeFrom(const Partner& p, const std::string& role) {
  for (const auto& in : p.made_from) {
    if (in.role() == role) return &in;
  }
  return nullptr;
}

// Rules files are compared by the identity of their data (rules_id), which
// is the same in every format; their file digests are not.
bool Compared(const std::string& role) { return role != "rules"; }

std::string Apart(const Partner& a, const Partner& b) {
  return a.path + " and " + b.path + " do not belong together: ";
}

}  // namespace

Partner StagePartner(const std::string& role, const std::string& path, const std::string& sha256,
                     const orc::v1::Provenance& provenance) {
  Partner p{role, path, sha256, {}, provenance.rules_id()};
  p.made_from.assign(provenance.inputs().begin(), provenance.inputs().end());
  p.rules_read.assign(provenance.rules_read().begin(), provenance.rules_read().end());
  p.rules_read_sha256 = provenance.rules_read_sha256();
  return p;
}

std::vector<std::string> CheckPartners(const std::vector<Partner>& partners,
                                       const PartnersOptions& options) {
  std::vector<std::string> mixtures;
  for (size_t i = 0; i < partners.size(); ++i) {
    const Partner& a = partners[i];
    // Made from the very file given in that role.
    for (const Partner& b : partners) {
      if (&a == &b || !Compared(b.role)) continue;
      const orc::v1::InputDigest* source = MadeFrom(a, b.role);
      if (source == nullptr || source->sha256() == b.sha256) continue;
      mixtures.push_back(Apart(a, b) + a.path + " was made from another " + RoleName(b.role) +
                         " (" + Short(source->sha256()) + "), not from " + b.path + " (" +
                         Short(b.sha256) + ")");
    }
    // Made from the same file as the others made from one of that role.
    for (size_t j = i + 1; j < partners.size(); ++j) {
      const Partner& b = partners[j];
      for (const auto& source : a.made_from) {
        if (!Compared(source.role())) continue;
        const bool given = std::any_of(partners.begin(), partners.end(),
                                       [&](const Partner& p) { return p.role == source.role(); });
        if (given) continue;  // checked against the file itself above
        const orc::v1::InputDigest* other = MadeFrom(b, source.role());
        if (other == nullptr || other->sha256() == source.sha256()) continue;
        mixtures.push_back(Apart(a, b) + "they come from different " + RoleName(source.role()) +
                           "s (" + Short(source.sha256()) + " and " + Short(other->sha256()) + ")");
      }
      // Without this run's rules, the files can only be compared with each
      // other: on the parts both read, or else by the whole rules.
      const bool same_parts = !a.rules_read_sha256.empty() && a.rules_read == b.rules_read;
      const bool differ = same_parts ? a.rules_read_sha256 != b.rules_read_sha256
                                     : a.rules_read_sha256.empty() && b.rules_read_sha256.empty() &&
                                           a.rules_id != b.rules_id;
      if (options.rules_id.empty() && !options.rules_digest && !a.rules_id.empty() &&
          !b.rules_id.empty() && differ) {
        mixtures.push_back(Apart(a, b) + "they were made with different rules (" + a.rules_id +
                           " and " + b.rules_id + ")");
      }
    }
    if (options.rules_digest && !a.rules_read_sha256.empty()) {
      if (options.rules_digest(a.rules_read) != a.rules_read_sha256) {
        std::string parts;
        for (const std::string& p : a.rules_read) parts += (parts.empty() ? "" : ", ") + p;
        mixtures.push_back(a.path + " was made with rules (" + a.rules_id +
                           ") that differ from this run's (" + options.rules_id +
                           ") in the parts it read (" + parts +
                           ") — give the same --rules to every stage, or remake it");
      }
    } else if (!options.rules_id.empty() && !a.rules_id.empty() && a.rules_id != options.rules_id) {
      mixtures.push_back(a.path + " was made with other rules (" + a.rules_id +
                         ") than this run uses (" + options.rules_id +
                         ") — give the same --rules to every stage");
    }
  }
  if (mixtures.empty() || options.allow_mixed) {
    for (std::string& m : mixtures) m = "mixed inputs (--allow-mixed): " + m;
    return mixtures;
  }
  std::string message = mixtures.front();
  if (mixtures.front().find(" — give the same --rules") == std::string::npos) {
    message += " — give the files of one boat, made from one another";
  }
  message += ", or --allow-mixed if the mixture is meant";
  if (mixtures.size() > 1)
    message += " (and " + std::to_string(mixtures.size() - 1) + " more mixtures)";
  throw InputError(message);
}

}  // namespace orc::io
