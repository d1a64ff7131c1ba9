#include "lib/io/text_input.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/stubs/logging.h>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/io/first_error.h"
#include "lib/io/stage_file.h"

namespace orc::io {
namespace pb = google::protobuf;

TextInput::TextInput(const std::string& path, pb::Message* message)
    : path_(path), message_(message) {
  LoadedFile file = LoadFile(path);
  sha256_ = file.sha256;
  Format format = FormatFromPath(path);
  CheckHumanInput(file, format, *message->GetDescriptor());
  if (format != Format::kText) {
    ParseAs(file, format, message);
    return;
  }
  const pb::LogSilencer quiet;  // our message names the line; protobuf's would repeat it
  locations_ = std::make_unique<pb::TextFormat::ParseInfoTree>();
  pb::TextFormat::Parser parser;
  FirstError errors;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(locations_.get());
  if (!parser.ParseFromString(file.bytes, message)) {
    throw InputError(
        path, errors.line(),
        (errors.any() ? "column " + std::to_string(errors.column()) + ": " + errors.message()
                      : std::string("not protobuf text format")) +
            " — expected " + SchemaExpected(message->GetDescriptor()->full_name()) +
            " in text format");
  }
}

int TextInput::Line(std::string_view field_path) const {
  if (!locations_) return 0;
  const pb::Descriptor* type = message_->GetDescriptor();
  const pb::TextFormat::ParseInfoTree* tree = locations_.get();
  int line = 0;
  for (std::string_view part : Split(field_path, '.')) {
    int index = -1;
    size_t bracket = part.find('[');
    std::string name(part.substr(0, bracket));
    if (bracket != std::string_view::npos) {
      auto parsed = ParseWhole(part.substr(bracket + 1, part.size() - bracket - 2));
      if (!parsed) return line;
      index = int(*parsed);
    }
    if (type == nullptr || tree == nullptr) return line;
    const pb::FieldDescriptor* field = type->FindFieldByName(name);
    if (field == nullptr) return line;
    if (field->is_repeated() && index < 0) index = 0;
    if (!field->is_repeated()) index = -1;
    pb::TextFormat::ParseLocation where = tree->GetLocation(field, index);
    if (where.line >= 0) line = where.line + 1;
    if (field->message_type() == nullptr) return line;
    tree = tree->GetTreeForNested(field, index);
    type = field->message_type();
  }
  return line;
}

void TextInput::Fail(std::string_view field_path, std::string_view what) const {
  throw InputError(path_, Line(field_path), std::string(field_path) + ": " + std::string(what));
}

}  // namespace orc::io
