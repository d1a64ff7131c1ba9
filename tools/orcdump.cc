// orcdump: print or convert any stage file of the pipeline.
#include <iostream>

#include "lib/core/error.h"
#include "lib/io/output_paths.h"
#include "lib/io/stage_file.h"
#include "proto/common.pb.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool({"orcdump",
                         "Print any stage file (hull.pb, lpp.pb, ...) as text or JSON, or "
                         "convert it between binary, text and JSON; the type is read from "
                         "the file's Provenance.",
                         "orcdump out/fleet/cr10/hull.pb --json -o hull.json",
                         "off2hull, lpp, riganal, vpp-solve, da-nmp, certify, score"});
  std::string input, output;
  bool text = false, json = false, binary = false, provenance_only = false;
  CLI::App& app = tool.app();
  app.add_option("file", input, "Stage file (.pb, .txtpb or .json)")->required();
  app.add_option("-o,--output", output,
                 "Write to this file instead of printing; its extension (.pb, .txtpb or .json) "
                 "decides the format");
  auto* text_flag = app.add_flag("--text", text, "Text format (the default when printing)");
  auto* json_flag = app.add_flag("--json", json, "Protobuf JSON");
  auto* binary_flag = app.add_flag("--binary", binary, "Binary protobuf (needs -o FILE.pb)");
  text_flag->excludes(json_flag)->excludes(binary_flag);
  json_flag->excludes(binary_flag);
  app.add_flag("--provenance", provenance_only, "Print only the Provenance (field 1)");

  return tool.Run(argc, argv, [&]() {
    using orc::io::Format;
    const char* flag = json ? "--json" : binary ? "--binary" : text ? "--text" : nullptr;
    Format format = json ? Format::kJson : binary ? Format::kBinary : Format::kText;
    if (!output.empty()) {
      if (provenance_only) throw orc::InputError("--provenance prints; it does not go with -o");
      orc::io::CheckOutputs({{"-o", output, orc::io::OutputKind::kStage}});
      const Format named = orc::io::FormatFromPath(output);
      if (flag != nullptr && named != format) {
        throw orc::InputError(std::string(flag) + " asks for " + orc::io::FormatName(format) +
                              ", but -o " + output + " names a " + orc::io::FormatName(named) +
                              " file — the file name decides the format: rename the output or "
                              "leave out " +
                              flag);
      }
      format = named;
    } else if (binary) {
      throw orc::InputError("--binary needs -o FILE.pb: binary is not printed");
    }
    auto message = orc::io::ReadAnyStage(input);
    std::unique_ptr<google::protobuf::Message> shown;
    if (provenance_only) {
      shown = std::make_unique<orc::v1::Provenance>();
      shown->CopyFrom(message->GetReflection()->GetMessage(
          *message, message->GetDescriptor()->FindFieldByNumber(1)));
    }
    const google::protobuf::Message& out = shown ? *shown : *message;
    if (!output.empty()) {
      orc::io::WriteStage(output, out, format);
      tool.Summary("wrote " + std::string(message->GetDescriptor()->full_name()) + " as " +
                   orc::io::FormatName(format) + " to " + output);
    } else {
      std::cout << orc::io::Serialize(out, format);
    }
    return 0;
  });
}
