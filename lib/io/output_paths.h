#pragma once

#include <string>
#include <vector>

namespace orc::io {

// What a tool writes into an output file, which decides the names it may
// have: the file name says what the file holds, or the tool refuses it.
enum class OutputKind {
  kStage,      // a stage file: .pb (binary), .txtpb, .textproto, .pbtxt (text) or .json
  kHtml,       // .html, .htm
  kText,       // .txt
  kCsv,        // .csv
  kSvg,        // .svg
  kOffsets,    // an ORC offset file: .off
  kJsonLines,  // one JSON object a line: .jsonl, .ndjson
};

struct OutputPath {
  std::string option;  // as the user wrote it: "-o", "--html"
  std::string path;
  OutputKind kind = OutputKind::kStage;
};

// Checks a tool's outputs before it does any work: every name ends in an
// extension of its kind (upper or lower case for the kinds other than stage
// files, whose format the extension chooses), no two outputs share a path,
// and no output is one of the inputs. A usage error (InputError, exit 1)
// names the option, the path and what was expected. Empty paths (outputs not
// asked for) are skipped.
void CheckOutputs(const std::vector<OutputPath>& outputs,
                  const std::vector<std::string>& inputs = {});

// A key equal for two spellings of one file ("c.pb", "./c.pb", a symbolic
// link to it), also for files that do not exist yet.
std::string PathKey(const std::string& path);

}  // namespace orc::io
