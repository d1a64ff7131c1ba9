#include "lib/io/output_paths.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "lib/core/error.h"
#include "lib/io/stage_file.h"

namespace orc::io {
namespace {

struct KindNames {
  const char* what;
  std::vector<const char*> extensions;
};

KindNames NamesOf(OutputKind kind) {
  switch (kind) {
    case OutputKind::kStage: return {"a stage file", {".pb", ".txtpb", ".json"}};
    case OutputKind::kHtml: return {"an HTML page", {".html", ".htm"}};
    case OutputKind::kText: return {"plain text", {".txt"}};
    case OutputKind::kCsv: return {"CSV", {".csv"}};
    case OutputKind::kSvg: return {"an SVG drawing", {".svg"}};
    case OutputKind::kOffsets: return {"an ORC offset file", {".off"}};
    case OutputKind::kJsonLines: return {"JSON Lines", {".jsonl", ".ndjson"}};
  }
  return {"?", {}};
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string List(const std::vector<const char*>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) {
    out += i == 0 ? "" : i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

void CheckName(const OutputPath& out) {
  const KindNames names = NamesOf(out.kind);
  const std::string base = std::filesystem::path(out.path).filename().string();
  bool ok = false;
  if (out.kind == OutputKind::kStage) {
    try {
      FormatFromPath(out.path);
      ok = !base.empty() && base[0] != '.';
    } catch (const InputError&) {
    }
  } else {
    for (const char* ext : names.extensions) ok = ok || EndsWith(Lower(base), ext);
  }
  if (!ok) {
    throw InputError(out.option + " " + out.path + ": " + names.what +
                     " is written here, so the file name must end in " + List(names.extensions) +
                     " (the file name decides the format)");
  }
}

}  // namespace

std::string PathKey(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  if (!ec) return p.string();
  return std::filesystem::absolute(path).lexically_normal().string();
}

void CheckOutputs(const std::vector<OutputPath>& outputs, const std::vector<std::string>& inputs) {
  for (const OutputPath& out : outputs) {
    if (!out.path.empty()) CheckName(out);
  }
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].path.empty()) continue;
    const std::string key = PathKey(outputs[i].path);
    for (size_t j = 0; j < i; ++j) {
      if (!outputs[j].path.empty() && PathKey(outputs[j].path) == key) {
        throw InputError(outputs[j].option + " and " + outputs[i].option + " both name " +
                         outputs[i].path + " — each output needs a file of its own");
      }
    }
    for (const std::string& input : inputs) {
      if (!input.empty() && PathKey(input) == key) {
        throw InputError(outputs[i].option + " " + outputs[i].path +
                         ": is also an input — writing it would replace the input; choose "
                         "another output name");
      }
    }
  }
}

}  // namespace orc::io
