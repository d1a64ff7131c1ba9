#pragma once

#include <google/protobuf/message.h>

#include <string>
#include <string_view>
#include <vector>

#include "proto/common.pb.h"

namespace orc::io {

// Builds the Provenance (field 1) of a stage message a tool is about to write.
class ProvenanceBuilder {
 public:
  // schema: the message type written; tool: the executable's name.
  ProvenanceBuilder(const google::protobuf::Descriptor& schema, std::string_view tool);

  // Records an input by the role it plays and the SHA-256 of its bytes.
  ProvenanceBuilder& Input(std::string_view role, std::string_view sha256);
  ProvenanceBuilder& Rules(std::string_view rules_id);
  // The parts of the rules the stage read and their digest (lib/rules
  // RulesReadOf).
  ProvenanceBuilder& RulesRead(const std::vector<std::string>& parts, std::string_view sha256);
  // The digest of a canonical rendering of the result-changing options.
  ProvenanceBuilder& Options(std::string_view canonical_options);
  ProvenanceBuilder& Warning(std::string_view warning);
  // Adds stand-ins of the rules data by field path (kept sorted, each once).
  ProvenanceBuilder& StandIns(const std::vector<std::string>& fields);
  // Adds the stand-ins an input's Provenance lists.
  ProvenanceBuilder& StandInsOf(const google::protobuf::Message& input);
  ProvenanceBuilder& StandInsListedIn(const orc::v1::Provenance& input);

  const orc::v1::Provenance& provenance() const { return provenance_; }
  // Copies the provenance into field 1 of message (which must be of schema).
  void StampInto(google::protobuf::Message* message) const;

 private:
  orc::v1::Provenance provenance_;
};

}  // namespace orc::io
