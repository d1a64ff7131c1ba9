#include "lib/io/finite_check.h"

#include <google/protobuf/descriptor.h>

#include <cmath>
#include <vector>

#include "lib/core/error.h"

namespace orc::io {
namespace {

namespace pb = google::protobuf;

// The first field that is not a finite number, as its path from the
// message down ("winds[3].speed_ms"), or "". The path is built only on the
// way back from a bad field: a good message costs no strings.
std::string Walk(const pb::Message& message) {
  const pb::Reflection* reflection = message.GetReflection();
  std::vector<const pb::FieldDescriptor*> fields;
  reflection->ListFields(message, &fields);
  for (const pb::FieldDescriptor* field : fields) {
    const bool is_float = field->cpp_type() == pb::FieldDescriptor::CPPTYPE_DOUBLE ||
                          field->cpp_type() == pb::FieldDescriptor::CPPTYPE_FLOAT;
    const bool is_message = field->cpp_type() == pb::FieldDescriptor::CPPTYPE_MESSAGE;
    if (!is_float && !is_message) continue;
    auto value_at = [&](int i) -> double {
      if (field->cpp_type() == pb::FieldDescriptor::CPPTYPE_FLOAT) {
        return i < 0 ? reflection->GetFloat(message, field)
                     : reflection->GetRepeatedFloat(message, field, i);
      }
      return i < 0 ? reflection->GetDouble(message, field)
                   : reflection->GetRepeatedDouble(message, field, i);
    };
    const auto name = [&] { return std::string(field->name()); };
    if (field->is_repeated()) {
      const int n = reflection->FieldSize(message, field);
      for (int i = 0; i < n; ++i) {
        const auto item = [&] { return name() + "[" + std::to_string(i) + "]"; };
        if (is_float) {
          if (!std::isfinite(value_at(i))) return item();
        } else {
          std::string bad = Walk(reflection->GetRepeatedMessage(message, field, i));
          if (!bad.empty()) return item() + "." + bad;
        }
      }
    } else if (is_float) {
      if (!std::isfinite(value_at(-1))) return name();
    } else {
      std::string bad = Walk(reflection->GetMessage(message, field));
      if (!bad.empty()) return name() + "." + bad;
    }
  }
  return "";
}

}  // namespace

std::string FindNonFinite(const pb::Message& message) { return Walk(message); }

void CheckFinite(const pb::Message& message) {
  std::string bad = FindNonFinite(message);
  Check(bad.empty(), "refusing to write " + std::string(message.GetDescriptor()->full_name()) +
                         ": field " + bad + " is not a finite number");
}

}  // namespace orc::io
