#include "lib/rules/stand_ins.h"

#include <set>

namespace orc::rules {
namespace {

// Whether field path f is part or lies below it.
bool InPart(std::string_view f, std::string_view part) {
  if (f.substr(0, part.size()) != part) return false;
  return f.size() == part.size() || f[part.size()] == '.' || f[part.size()] == '[';
}

std::string Quoted(std::string_view name) {
  std::string q = "'";
  q.append(name);
  q.push_back('\'');
  return q;
}

}  // namespace

std::vector<std::string> StandInsIn(const orc::v1::Rules& rules,
                                    std::initializer_list<RulesParts> parts) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const orc::v1::StandIn& s : rules.stand_ins()) {
    bool in = false;
    for (RulesParts list : parts) {
      for (std::string_view part : list) in = in || InPart(s.field(), part);
    }
    if (in && seen.insert(s.field()).second) out.push_back(s.field());
  }
  return out;
}

RulesField FindRulesField(const orc::v1::Rules& rules, std::string_view path, std::string* why) {
  const google::protobuf::Message* message = &rules;
  RulesField at;
  std::string_view rest = path;
  while (true) {
    const size_t dot = rest.find('.');
    std::string_view step = rest.substr(0, dot);
    int index = -1;
    if (const size_t open = step.find('['); open != std::string_view::npos) {
      const std::string digits(step.substr(open + 1, step.size() - open - 2));
      if (step.back() != ']' || digits.empty() ||
          digits.find_first_not_of("0123456789") != std::string::npos) {
        *why = Quoted(step) + " is not a field name with an index [i]";
        return {};
      }
      index = std::stoi(digits);
      step = step.substr(0, open);
    }
    const google::protobuf::FieldDescriptor* field =
        message->GetDescriptor()->FindFieldByName(std::string(step));
    if (field == nullptr) {
      *why = std::string(message->GetDescriptor()->full_name()) + " has no field " + Quoted(step);
      return {};
    }
    const google::protobuf::Reflection* reflection = message->GetReflection();
    if (index >= 0) {
      if (!field->is_repeated() || index >= reflection->FieldSize(*message, field)) {
        *why = std::string(step) + "[" + std::to_string(index) + "] is not an element of " +
               std::string(message->GetDescriptor()->full_name());
        return {};
      }
    }
    if (dot == std::string_view::npos) {
      at.message = message;
      at.field = field;
      at.index = index;
      return at;
    }
    if (field->cpp_type() != google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE ||
        (field->is_repeated() && index < 0)) {
      *why = Quoted(step) + " is not a message field (or needs an index [i])";
      return {};
    }
    message = index >= 0 ? &reflection->GetRepeatedMessage(*message, field, index)
                         : &reflection->GetMessage(*message, field);
    rest = rest.substr(dot + 1);
  }
}

}  // namespace orc::rules
