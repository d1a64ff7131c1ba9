#pragma once

#include <google/protobuf/message.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lib/io/atomic_file.h"
#include "proto/common.pb.h"

namespace orc::io {

// On-disk forms of a stage file, chosen by file extension.
enum class Format {
  kBinary,  // .pb
  kText,    // .txtpb (also .textproto, .pbtxt)
  kJson,    // .json
};

// The format for a path; InputError for an unknown extension.
Format FormatFromPath(const std::string& path);
const char* FormatName(Format format);

// Schema name and version of a top-level stage message type, from the
// (orc.v1.schema_major/minor) options in its .proto.
struct SchemaVersion {
  std::string name;
  unsigned major = 0;
  unsigned minor = 0;
};
// InternalError if the type is not a stage message.
SchemaVersion SchemaOf(const google::protobuf::Descriptor& type);

// Field 1 of a stage message; InternalError for a message without one.
const orc::v1::Provenance& ProvenanceOf(const google::protobuf::Message& message);

// A file read into memory, with its digest for the reader's Provenance.
struct LoadedFile {
  std::string path;
  std::string bytes;
  std::string sha256;
};
LoadedFile LoadFile(const std::string& path);

// Parses bytes in a format into a message; InputError naming the path (and
// for text, the line) when they do not parse. Unknown fields are an error in
// text and JSON; in binary they are kept, as protobuf does.
void ParseAs(const LoadedFile& file, Format format, google::protobuf::Message* message);

// Reads a stage file of message's type: parses by extension, then checks that
// the Provenance names this schema and the same major version. Returns the
// file's SHA-256.
std::string ReadStageFile(const std::string& path, google::protobuf::Message* message);

template <class M>
M ReadStage(const std::string& path) {
  M message;
  ReadStageFile(path, &message);
  return message;
}

// Reads a stage file that may be of any of types (lpp.pb, or a file of hull
// quantities written in its place): InputError "expected lpp.pb
// (orc.v1.Lpp) or ..., got a hull file (orc.v1.Hull)" for another schema.
std::unique_ptr<google::protobuf::Message> ReadStageOf(
    const std::string& path, const std::vector<const google::protobuf::Descriptor*>& types);

// For a file written by hand (the boat file): when it names a schema in its
// Provenance, that must be type's.
void CheckHumanInput(const LoadedFile& file, Format format,
                     const google::protobuf::Descriptor& type);

// A stage schema in a user's words: SchemaExpected("orc.v1.Lpp") is
// "lpp.pb (orc.v1.Lpp)", SchemaWhat("orc.v1.Hull") "a hull file (orc.v1.Hull)".
std::string SchemaExpected(std::string_view full_name);
std::string SchemaWhat(std::string_view full_name);

// Reads any stage file, taking its type from the schema name in its
// Provenance (every schema in proto/ is linked in).
std::unique_ptr<google::protobuf::Message> ReadAnyStage(const std::string& path);

// Deterministic serialization in a format: same message, same bytes.
std::string Serialize(const google::protobuf::Message& message, Format format);

// Writes a stage file atomically in the format of its extension (or the one
// given). Refuses (InternalError) a message without its Provenance schema, or
// with a NaN or infinite number anywhere.
void WriteStage(const std::string& path, const google::protobuf::Message& message);
void WriteStage(const std::string& path, const google::protobuf::Message& message, Format format);
// The same into a transaction of several outputs (written at its Commit).
void WriteStage(OutputTransaction* out, const std::string& path,
                const google::protobuf::Message& message);
void WriteStage(OutputTransaction* out, const std::string& path,
                const google::protobuf::Message& message, Format format);

}  // namespace orc::io
