#include "lib/io/provenance.h"

#include <google/protobuf/descriptor.h>

#include <set>

#include "lib/core/error.h"
#include "lib/core/sha256.h"
#include "lib/core/version.h"
#include "lib/io/stage_file.h"

namespace orc::io {

ProvenanceBuilder::ProvenanceBuilder(const google::protobuf::Descriptor& schema,
                                     std::string_view tool) {
  const SchemaVersion version = SchemaOf(schema);
  provenance_.set_schema(version.name);
  provenance_.set_schema_major(version.major);
  provenance_.set_schema_minor(version.minor);
  provenance_.set_tool(std::string(tool));
  provenance_.set_tool_version(kVersion);
}

ProvenanceBuilder& ProvenanceBuilder::Input(std::string_view role, std::string_view sha256) {
  auto* input = provenance_.add_inputs();
  input->set_role(std::string(role));
  input->set_sha256(std::string(sha256));
  return *this;
}

ProvenanceBuilder& ProvenanceBuilder::Rules(std::string_view rules_id) {
  provenance_.set_rules_id(std::string(rules_id));
  return *this;
}

ProvenanceBuilder& ProvenanceBuilder::RulesRead(const std::vector<std::string>& parts,
                                                std::string_view sha256) {
  provenance_.clear_rules_read();
  for (const std::string& p : parts) provenance_.add_rules_read(p);
  provenance_.set_rules_read_sha256(std::string(sha256));
  return *this;
}

ProvenanceBuilder& ProvenanceBuilder::Options(std::string_view canonical_options) {
  provenance_.set_options_sha256(Sha256Hex(canonical_options));
  return *this;
}

ProvenanceBuilder& ProvenanceBuilder::Warning(std::string_view warning) {
  provenance_.add_warnings(std::string(warning));
  return *this;
}

ProvenanceBuilder& ProvenanceBuilder::StandIns(const std::vector<std::string>& fields) {
  std::set<std::string> all(provenance_.stand_ins().begin(), provenance_.stand_ins().end());
  all.insert(fields.begin(), fields.end());
  provenance_.clear_stand_ins();
  for (const std::string& f : all) provenance_.add_stand_ins(f);
  return *this;
}

ProvenanceBuilder& ProvenanceBuilder::StandInsOf(const google::protobuf::Message& input) {
  return StandInsListedIn(ProvenanceOf(input));
}

ProvenanceBuilder& ProvenanceBuilder::StandInsListedIn(const orc::v1::Provenance& input) {
  return StandIns(std::vector<std::string>(input.stand_ins().begin(), input.stand_ins().end()));
}

void ProvenanceBuilder::StampInto(google::protobuf::Message* message) const {
  Check(message->GetDescriptor()->full_name() == provenance_.schema(),
        "provenance of " + provenance_.schema() + " stamped into " +
            std::string(message->GetDescriptor()->full_name()));
  const google::protobuf::FieldDescriptor* field = message->GetDescriptor()->FindFieldByNumber(1);
  Check(field != nullptr && field->message_type() == orc::v1::Provenance::descriptor(),
        "field 1 of " + provenance_.schema() + " is not a Provenance");
  message->GetReflection()->MutableMessage(message, field)->CopyFrom(provenance_);
}

}  // namespace orc::io
