// off2hull: an ORC offset file (.OFF, Appendix A) to a Hull stage file.
#include "lib/core/text.h"
#include "lib/io/output_paths.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/offsets/off_parser.h"
#include "tools/common/tool.h"

int main(int argc, char** argv) {
  orc::tools::Tool tool({"off2hull",
                         "Parse and validate an ORC offset file (pre-2021 .OFF format of "
                         "Appendix A) into a Hull stage file in SI units.",
                         "off2hull boat.off -o hull.pb",
                         "hullgen (writes .OFF files), lpp (reads hull.pb), orcdump"});
  std::string input, output;
  tool.app().add_option("offsets", input, "Offset file (.off)")->required();
  tool.app()
      .add_option("-o,--output", output, "Hull file to write (.pb, .txtpb or .json)")
      ->required();

  return tool.Run(argc, argv, [&]() {
    orc::io::CheckOutputs({{"-o", output, orc::io::OutputKind::kStage}}, {input});
    const orc::io::LoadedFile file = orc::io::LoadFile(input);
    std::vector<std::string> warnings;
    orc::v1::Hull hull = orc::offsets::ParseOffsetFile(file.bytes, input, &warnings);
    orc::io::ProvenanceBuilder provenance(*orc::v1::Hull::descriptor(), "off2hull");
    provenance.Input("offsets", file.sha256);
    for (const std::string& w : warnings) {
      provenance.Warning(w);
      tool.Warn(w);
    }
    provenance.StampInto(&hull);
    orc::io::WriteStage(output, hull);
    int points = 0;
    for (const auto& s : hull.stations()) {
      points += s.points_size();
      tool.Detail("station " + std::to_string(s.number()) + " (line " +
                  std::to_string(s.source_line()) + "): X " + orc::FormatNumber(s.x_m()) + " m, " +
                  std::to_string(s.points_size()) + " points, side " +
                  orc::v1::StationSide_Name(s.side()) + ", " + orc::v1::StationCode_Name(s.code()) +
                  ", sheer Z " + orc::FormatNumber(s.points(s.sheer_index()).z_m()) + " m");
    }
    tool.Summary("wrote " + output + ": " + std::to_string(hull.stations_size()) + " stations, " +
                 std::to_string(points) + " points, LOA " +
                 orc::FormatNumber(hull.header().loa_m()) + " m" +
                 (warnings.empty() ? "" : ", " + std::to_string(warnings.size()) + " warnings"));
    return warnings.empty() ? 0 : 2;
  });
}
