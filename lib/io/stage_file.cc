#include "lib/io/stage_file.h"

#include <algorithm>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/stubs/logging.h>
#include <google/protobuf/text_format.h>
#include <google/protobuf/util/json_util.h>

#include "lib/core/error.h"
#include "lib/core/sha256.h"
#include "lib/core/text.h"
#include "lib/io/atomic_file.h"
#include "lib/io/finite_check.h"
#include "lib/io/first_error.h"
#include "proto/common.pb.h"

namespace orc::io {
namespace {

namespace pb = google::protobuf;
using orc::v1::Provenance;
using orc::v1::StageHeader;

// Protobuf's JSON errors quote the input over several lines; one line
// of at most 160 characters is kept.
std::string OneLine(std::string_view message) {
  std::string out;
  for (char c : message) out += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  if (out.size() > 160) out = out.substr(0, 157) + "...";
  return out;
}

InputError NotBinary(const LoadedFile& file, const std::string& expected) {
  return InputError(file.path, 0,
                    "does not parse as binary protobuf — expected " + expected +
                        " (text files end in .txtpb, JSON files in .json)");
}

// A text or JSON file name on binary bytes (or the reverse) says so rather
// than what the parser makes of them.
void CheckLooksLike(const LoadedFile& file, Format format, const std::string& expected) {
  if (format == Format::kBinary) return;
  const bool binary = file.bytes.find('\0') != std::string::npos ||
                      std::any_of(file.bytes.begin(), file.bytes.end(), [](char c) {
                        const auto u = static_cast<unsigned char>(c);
                        return u < 0x20 && u != '\n' && u != '\r' && u != '\t';
                      });
  if (binary) {
    throw InputError(file.path, 0,
                     std::string("holds binary data, but its name says ") + FormatName(format) +
                         " — expected " + expected + " as " + FormatName(format) +
                         " (binary stage files end in .pb)");
  }
}

std::string Version(const Provenance& p) {
  return std::to_string(p.schema_major()) + "." + std::to_string(p.schema_minor());
}

}  // namespace

const Provenance& ProvenanceOf(const pb::Message& message) {
  const pb::FieldDescriptor* field = message.GetDescriptor()->FindFieldByNumber(1);
  Check(field != nullptr && field->message_type() == Provenance::descriptor(),
        std::string(message.GetDescriptor()->full_name()) + " has no Provenance as field 1");
  return static_cast<const Provenance&>(message.GetReflection()->GetMessage(message, field));
}

Format FormatFromPath(const std::string& path) {
  if (path.ends_with(".pb")) return Format::kBinary;
  if (path.ends_with(".txtpb") || path.ends_with(".textproto") || path.ends_with(".pbtxt")) {
    return Format::kText;
  }
  if (path.ends_with(".json")) return Format::kJson;
  throw InputError(path, 0,
                   "unknown file extension — expected .pb (binary), .txtpb (text) or .json");
}

const char* FormatName(Format format) {
  switch (format) {
    case Format::kBinary: return "binary";
    case Format::kText: return "text";
    case Format::kJson: return "JSON";
  }
  return "?";
}

SchemaVersion SchemaOf(const pb::Descriptor& type) {
  const pb::MessageOptions& options = type.options();
  Check(options.HasExtension(orc::v1::schema_major),
        std::string(type.full_name()) + " is not a stage message (no schema_major option)");
  return {std::string(type.full_name()), options.GetExtension(orc::v1::schema_major),
          options.GetExtension(orc::v1::schema_minor)};
}

LoadedFile LoadFile(const std::string& path) {
  LoadedFile file;
  file.path = path;
  file.bytes = ReadFileBytes(path);
  file.sha256 = Sha256Hex(file.bytes);
  return file;
}

void ParseAs(const LoadedFile& file, Format format, pb::Message* message) {
  const std::string type = SchemaExpected(message->GetDescriptor()->full_name());
  CheckLooksLike(file, format, type);
  const pb::LogSilencer quiet;  // protobuf's own lines would repeat ours, in its words
  switch (format) {
    case Format::kBinary:
      if (!message->ParseFromString(file.bytes)) throw NotBinary(file, type);
      return;
    case Format::kText: {
      pb::TextFormat::Parser parser;
      FirstError errors;
      parser.RecordErrorsTo(&errors);
      if (!parser.ParseFromString(file.bytes, message)) {
        if (errors.any()) {
          throw InputError(file.path, errors.line(),
                           "column " + std::to_string(errors.column()) + ": " + errors.message() +
                               " — expected " + type + " in text format");
        }
        throw InputError(file.path, 0, "not protobuf text format — expected " + type);
      }
      return;
    }
    case Format::kJson: {
      pb::util::JsonParseOptions options;
      auto status = pb::util::JsonStringToMessage(file.bytes, message, options);
      if (!status.ok()) {
        throw InputError(
            file.path, 0,
            OneLine(std::string(status.message())) + " — expected " + type + " in protobuf JSON");
      }
      return;
    }
  }
}

namespace {

struct SchemaWords {
  const char* name;
  const char* file;  // the file a user knows it as
  const char* what;  // what a file of it is, in words
};

constexpr SchemaWords kSchemaWords[] = {
    {"orc.v1.Hull", "hull.pb", "a hull file"},
    {"orc.v1.Lpp", "lpp.pb", "an lpp file"},
    {"orc.v1.RigAnalysis", "rig.pb", "a rig file"},
    {"orc.v1.Polar", "polar.pb", "a polar file"},
    {"orc.v1.Rated", "rated.pb", "a rated polar"},
    {"orc.v1.Certificate", "cert.pb", "a certificate"},
    {"orc.v1.Results", "results.pb", "race results"},
    {"orc.v1.Boat", "boat.txtpb", "a boat file"},
    {"orc.v1.Rules", "a rules file", "a rules file"},
    {"orc.v1.Race", "race.txtpb", "a race file"},
    {"orc.v1.RigHullInputs", "a file of hull inputs for riganal", "hull inputs for riganal"},
    {"orc.v1.RatingHullInputs", "a file of hull inputs for the rating",
     "hull inputs for the rating"},
};

const SchemaWords* WordsOf(std::string_view name) {
  for (const SchemaWords& w : kSchemaWords) {
    if (name == w.name) return &w;
  }
  return nullptr;
}

std::string Expected(const std::vector<const pb::Descriptor*>& types) {
  std::string out;
  for (size_t i = 0; i < types.size(); ++i) {
    out += i == 0 ? "" : i + 1 == types.size() ? " or " : ", ";
    out += SchemaExpected(types[i]->full_name());
  }
  return out;
}

bool HasProvenance(const pb::Descriptor& type) {
  const pb::FieldDescriptor* field = type.FindFieldByNumber(1);
  return field != nullptr && field->message_type() == Provenance::descriptor();
}

// Field 1 alone, ignoring the rest, tells the schema of a file. Nothing
// protobuf says goes to the user as it is.
StageHeader ReadHeader(const LoadedFile& file, Format format, const std::string& expected) {
  CheckLooksLike(file, format, expected);
  const pb::LogSilencer quiet;
  StageHeader header;
  switch (format) {
    case Format::kBinary:
      if (!header.ParseFromString(file.bytes)) throw NotBinary(file, expected);
      break;
    case Format::kText: {
      pb::TextFormat::Parser parser;
      parser.AllowUnknownField(true);
      FirstError errors;
      parser.RecordErrorsTo(&errors);
      if (!parser.ParseFromString(file.bytes, &header)) {
        throw InputError(
            file.path, errors.line(),
            (errors.any() ? "column " + std::to_string(errors.column()) + ": " + errors.message()
                          : std::string("not protobuf text format")) +
                " — expected " + expected + " in text format");
      }
      break;
    }
    case Format::kJson: {
      pb::util::JsonParseOptions options;
      options.ignore_unknown_fields = true;
      auto status = pb::util::JsonStringToMessage(file.bytes, &header, options);
      if (!status.ok()) {
        throw InputError(file.path, 0,
                         OneLine(std::string(status.message())) + " — expected " + expected +
                             " in protobuf JSON");
      }
      break;
    }
  }
  return header;
}

// The type among types that the file's Provenance names, or InputError
// "expected lpp.pb (orc.v1.Lpp), got a hull file (orc.v1.Hull)". A file
// without a schema passes when optional (a boat file written by hand).
const pb::Descriptor* CheckSchema(const LoadedFile& file, Format format,
                                  const std::vector<const pb::Descriptor*>& types, bool optional) {
  const std::string expected = Expected(types);
  const Provenance p = ReadHeader(file, format, expected).provenance();
  if (p.schema().empty()) {
    if (optional) return types.front();
    throw InputError(file.path, 0,
                     "no schema name in its Provenance (field 1) — expected " + expected +
                         ", a file written by this pipeline");
  }
  for (const pb::Descriptor* type : types) {
    if (p.schema() != type->full_name()) continue;
    const SchemaVersion known = SchemaOf(*type);
    if (p.schema_major() != known.major) {
      throw InputError(
          file.path, 0,
          "expected " + expected + " version " + std::to_string(known.major) + ".x, got version " +
              Version(p) +
              (p.tool().empty() ? "" : " made by " + p.tool() + " " + p.tool_version()) +
              " — this build reads major version " + std::to_string(known.major));
    }
    return type;
  }
  throw InputError(file.path, 0,
                   "expected " + expected + ", got " + SchemaWhat(p.schema()) +
                       (p.tool().empty() ? "" : ", made by " + p.tool()));
}

}  // namespace

std::string SchemaExpected(std::string_view name) {
  const SchemaWords* w = WordsOf(name);
  return w ? std::string(w->file) + " (" + std::string(name) + ")" : std::string(name);
}

std::string SchemaWhat(std::string_view name) {
  const SchemaWords* w = WordsOf(name);
  return w ? std::string(w->what) + " (" + std::string(name) + ")"
           : "a file of schema " + std::string(name);
}

std::string ReadStageFile(const std::string& path, pb::Message* message) {
  LoadedFile file = LoadFile(path);
  const Format format = FormatFromPath(path);
  CheckSchema(file, format, {message->GetDescriptor()}, false);
  ParseAs(file, format, message);
  return file.sha256;
}

std::unique_ptr<pb::Message> ReadStageOf(const std::string& path,
                                         const std::vector<const pb::Descriptor*>& types) {
  LoadedFile file = LoadFile(path);
  const Format format = FormatFromPath(path);
  const pb::Descriptor* type = CheckSchema(file, format, types, false);
  std::unique_ptr<pb::Message> message(
      pb::MessageFactory::generated_factory()->GetPrototype(type)->New());
  ParseAs(file, format, message.get());
  return message;
}

void CheckHumanInput(const LoadedFile& file, Format format, const pb::Descriptor& type) {
  if (HasProvenance(type)) {
    CheckSchema(file, format, {&type}, true);
    return;
  }
  // A type without a Provenance (the race file) can still be told from a
  // stage file given in its place.
  CheckLooksLike(file, format, SchemaExpected(type.full_name()));
  Provenance p;
  try {
    p = ReadHeader(file, format, SchemaExpected(type.full_name())).provenance();
  } catch (const InputError&) {
    return;  // not even a header: the parse of the file itself will say what is wrong
  }
  if (!p.schema().empty()) {
    throw InputError(file.path, 0,
                     "expected " + SchemaExpected(type.full_name()) + ", got " +
                         SchemaWhat(p.schema()) +
                         (p.tool().empty() ? "" : ", made by " + p.tool()));
  }
}

std::unique_ptr<pb::Message> ReadAnyStage(const std::string& path) {
  LoadedFile file = LoadFile(path);
  const Format format = FormatFromPath(path);
  const std::string any = "any stage file of this pipeline";
  const Provenance p = ReadHeader(file, format, any).provenance();
  if (p.schema().empty()) {
    throw InputError(path, 0, "no schema name in its Provenance (field 1) — expected " + any);
  }
  const pb::Descriptor* type =
      pb::DescriptorPool::generated_pool()->FindMessageTypeByName(p.schema());
  if (type == nullptr || !type->options().HasExtension(orc::v1::schema_major)) {
    throw InputError(path, 0,
                     "got " + SchemaWhat(p.schema()) +
                         ", a schema this build does not know — expected " + any +
                         " (proto/*.proto)");
  }
  return ReadStageOf(path, {type});
}

std::string Serialize(const pb::Message& message, Format format) {
  std::string out;
  switch (format) {
    case Format::kBinary: {
      pb::io::StringOutputStream stream(&out);
      pb::io::CodedOutputStream coded(&stream);
      coded.SetSerializationDeterministic(true);
      Check(message.SerializeToCodedStream(&coded), "binary serialization failed");
      break;
    }
    case Format::kText: {
      pb::TextFormat::Printer printer;
      Check(printer.PrintToString(message, &out), "text serialization failed");
      break;
    }
    case Format::kJson: {
      pb::util::JsonPrintOptions options;
      options.add_whitespace = true;
      options.preserve_proto_field_names = true;
      auto status = pb::util::MessageToJsonString(message, &out, options);
      Check(status.ok(), "JSON serialization failed: " + std::string(status.message()));
      break;
    }
  }
  return out;
}

void WriteStage(const std::string& path, const pb::Message& message) {
  WriteStage(path, message, FormatFromPath(path));
}

void WriteStage(const std::string& path, const pb::Message& message, Format format) {
  OutputTransaction out;
  WriteStage(&out, path, message, format);
  out.Commit();
}

void WriteStage(OutputTransaction* out, const std::string& path, const pb::Message& message) {
  WriteStage(out, path, message, FormatFromPath(path));
}

void WriteStage(OutputTransaction* out, const std::string& path, const pb::Message& message,
                Format format) {
  const SchemaVersion schema = SchemaOf(*message.GetDescriptor());
  const Provenance& provenance = ProvenanceOf(message);
  Check(provenance.schema() == schema.name,
        "refusing to write " + schema.name + " without its Provenance schema");
  CheckFinite(message);
  out->Add(path, Serialize(message, format));
}

}  // namespace orc::io
