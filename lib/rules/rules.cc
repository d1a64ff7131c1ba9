#include "lib/rules/rules.h"

#include <cstddef>
#include <string_view>

#include "lib/core/error.h"
#include "lib/core/sha256.h"
#include "lib/io/stage_file.h"
#include "lib/io/text_input.h"

namespace orc::rules {

extern const char kDefaultRulesBinary[];
extern const std::size_t kDefaultRulesBinarySize;
extern const char kDefaultRulesSha256[];
extern const std::string_view kDefaultRulesPath;

namespace {

std::string Identity(const orc::v1::Rules& rules, const std::string& digest) {
  return rules.name() + " " + rules.edition() + " sha256:" + digest.substr(0, 16);
}

std::string Identity(const orc::v1::Rules& rules) {
  return Identity(rules, Sha256Hex(io::Serialize(rules, io::Format::kBinary)));
}

void CheckSchema(const orc::v1::Rules& rules, const std::string& path) {
  const io::SchemaVersion expected = io::SchemaOf(*orc::v1::Rules::descriptor());
  if (rules.provenance().schema() != expected.name ||
      rules.provenance().schema_major() != expected.major) {
    throw InputError(path, 0,
                     "provenance schema " + rules.provenance().schema() + " version " +
                         std::to_string(rules.provenance().schema_major()) + " — expected " +
                         expected.name + " major version " + std::to_string(expected.major));
  }
}

}  // namespace

const LoadedRules& DefaultRules() {
  static const LoadedRules rules = [] {
    LoadedRules loaded;
    Check(
        loaded.rules.ParseFromArray(kDefaultRulesBinary, static_cast<int>(kDefaultRulesBinarySize)),
        "the compiled-in rules data does not parse");
    CheckSchema(loaded.rules, std::string(kDefaultRulesPath));
    loaded.id = Identity(loaded.rules, kDefaultRulesSha256);
    return loaded;
  }();
  return rules;
}

LoadedRules LoadRules(const std::string& path) {
  LoadedRules loaded;
  io::TextInput input(path, &loaded.rules);
  CheckSchema(loaded.rules, path);
  loaded.id = Identity(loaded.rules);
  loaded.file_sha256 = input.sha256();
  return loaded;
}

LoadedRules RulesFromOption(const std::string& path) {
  return path.empty() ? DefaultRules() : LoadRules(path);
}

}  // namespace orc::rules
