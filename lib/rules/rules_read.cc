#include "lib/rules/rules_read.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>

#include <memory>
#include <set>

#include "lib/core/sha256.h"

namespace orc::rules {

RulesRead RulesReadOf(const orc::v1::Rules& rules, std::initializer_list<RulesParts> parts) {
  std::set<std::string> sorted;
  for (RulesParts list : parts) {
    for (std::string_view part : list) sorted.insert(std::string(part));
  }
  RulesRead read;
  read.parts.assign(sorted.begin(), sorted.end());
  read.sha256 = PartsSha256(rules, read.parts);
  return read;
}

std::string PartsSha256(const orc::v1::Rules& rules, const std::vector<std::string>& parts) {
  std::string bytes;
  for (const std::string& part : parts) {
    std::string data;
    std::string why;
    std::string path = part;
    if (const size_t open = path.rfind('['); open != std::string::npos && path.back() == ']') {
      path.erase(open);  // the whole field
    }
    const RulesField at = FindRulesField(rules, path, &why);
    if (at.message != nullptr) {
      const std::unique_ptr<google::protobuf::Message> only(at.message->New());
      only->CopyFrom(*at.message);
      const google::protobuf::Reflection* reflection = only->GetReflection();
      std::vector<const google::protobuf::FieldDescriptor*> fields;
      reflection->ListFields(*only, &fields);
      for (const google::protobuf::FieldDescriptor* f : fields) {
        if (f != at.field) reflection->ClearField(only.get(), f);
      }
      google::protobuf::io::StringOutputStream stream(&data);
      google::protobuf::io::CodedOutputStream coded(&stream);
      coded.SetSerializationDeterministic(true);
      only->SerializeToCodedStream(&coded);
    }
    // Length-prefixed, so that no two lists of parts give the same bytes.
    bytes += std::to_string(part.size()) + ":" + part + std::to_string(data.size()) + ":";
    bytes += data;
  }
  return Sha256Hex(bytes);
}

io::PartnersOptions PartnersWith(const LoadedRules& rules, bool allow_mixed) {
  io::PartnersOptions options{allow_mixed, rules.id, {}};
  const orc::v1::Rules* data = &rules.rules;
  options.rules_digest = [data](const std::vector<std::string>& parts) {
    return PartsSha256(*data, parts);
  };
  return options;
}

std::string RulesReadLine(const RulesRead& read) {
  std::string line = read.sha256;
  for (const std::string& p : read.parts) line += " " + p;
  return line;
}

}  // namespace orc::rules
