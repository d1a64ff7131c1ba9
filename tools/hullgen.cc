// hullgen: synthesize an ORC offset file from a yacht's main dimensions.
#include <map>

#include "lib/core/text.h"
#include "lib/io/atomic_file.h"
#include "lib/io/output_paths.h"
#include "lib/offsets/hullgen.h"
#include "lib/offsets/off_writer.h"
#include "tools/common/tool.h"

namespace {

using orc::offsets::HullgenOptions;
using orc::offsets::KeelType;

// One CLI11 binding for the options struct.
void Bind(CLI::App& app, HullgenOptions* o) {
  auto optional = [&](const char* name, std::optional<double>* target, const char* help) {
    app.add_option_function<double>(
           name, [target](double v) { *target = v; }, help)
        ->type_name("M");
  };
  auto* a = &app;
  a->add_option("--loa", o->loa_m, "LOA, m")->capture_default_str();
  a->add_option("--lwl", o->lwl_m, "Design waterline length, m")->capture_default_str();
  a->add_option("--beam", o->beam_m, "Maximum beam MB, m")->capture_default_str();
  a->add_option("--canoe-draft", o->canoe_draft_m, "Canoe body depth below the DWL Tc, m")
      ->capture_default_str();
  a->add_option("--displacement", o->displacement_kg, "Displacement target in sea water, kg")
      ->capture_default_str();
  optional("--bow-overhang", &o->bow_overhang_m,
           "Stem to the DWL's forward end, m (default 55 % of LOA - LWL)");
  a->add_option("--freeboard-bow", o->freeboard_bow_m, "Sheer above the DWL at the stem, m")
      ->capture_default_str();
  a->add_option("--freeboard-stern", o->freeboard_stern_m, "Sheer above the DWL at the transom, m")
      ->capture_default_str();
  a->add_option("--max-beam-position", o->max_beam_position, "Widest point, fraction of LOA")
      ->capture_default_str();
  a->add_option("--transom-beam", o->transom_beam_fraction, "Transom width / beam")
      ->capture_default_str();
  a->add_option("--transom-height", o->transom_height_m,
                "Transom bottom above the DWL when there is a stern overhang, m")
      ->capture_default_str();
  a->add_option("--transom-immersion", o->transom_immersion_m,
                "Transom depth below the DWL when the DWL runs to the transom, m")
      ->capture_default_str();
  a->add_option("--keel-line-exponent", o->keel_line_exponent,
                "Rise of the keel line towards the bow: larger gives finer ends")
      ->capture_default_str();
  optional("--wetted-surface", &o->wetted_surface_m2,
           "Wetted surface target of hull and appendages below the DWL, m2 (fits the canoe draft)");
  optional("--prismatic", &o->prismatic,
           "Prismatic coefficient target of the canoe body (fits the keel line)");
  std::map<std::string, orc::offsets::YachtType> types{
      {"cruiser", orc::offsets::YachtType::kCruiser},
      {"racer", orc::offsets::YachtType::kRacer},
      {"sportboat", orc::offsets::YachtType::kSportboat}};
  a->add_option_function<orc::offsets::YachtType>(
       "--type", [o](orc::offsets::YachtType t) { o->type = t; },
       "Size keel and rudder for the draft as on a cruiser, racer or sportboat (default: fixed "
       "fractions of LWL)")
      ->transform(CLI::CheckedTransformer(types, CLI::ignore_case))
      ->option_text("cruiser|racer|sportboat");
  std::map<std::string, KeelType> keels{{"none", KeelType::kNone},
                                        {"fin", KeelType::kFin},
                                        {"bulb", KeelType::kBulb},
                                        {"stub", KeelType::kStub}};
  a->add_option("--keel", o->keel, "Keel: none, fin, bulb, or stub (a centreboard case)")
      ->transform(CLI::CheckedTransformer(keels, CLI::ignore_case))
      ->option_text("none|fin|bulb|stub (default fin)");
  a->add_option("--draft", o->draft_m, "Total draft below the DWL, m")->capture_default_str();
  optional("--keel-x", &o->keel_x_m, "Keel root leading edge from the stem, m");
  optional("--keel-root-chord", &o->keel_root_chord_m, "Keel root chord, m");
  optional("--keel-tip-chord", &o->keel_tip_chord_m, "Keel tip chord, m");
  a->add_option("--keel-sweep", o->keel_sweep_deg, "Keel leading-edge sweep, degrees aft")
      ->capture_default_str();
  a->add_option("--keel-tc", o->keel_thickness_ratio, "Keel thickness ratio t/c")
      ->capture_default_str();
  optional("--bulb-length", &o->bulb_length_m, "Bulb length, m");
  optional("--bulb-height", &o->bulb_height_m, "Bulb height, m");
  optional("--bulb-width", &o->bulb_width_m, "Bulb width, m");
  a->add_flag_callback(
      "--no-rudder", [o] { o->rudder = false; }, "No rudder");
  a->add_flag("--twin-rudders", o->twin_rudders, "Twin rudders (the double-rudder line)");
  optional("--rudder-x", &o->rudder_x_m, "Rudder root leading edge from the stem, m");
  optional("--rudder-root-chord", &o->rudder_root_chord_m, "Rudder root chord, m");
  optional("--rudder-tip-chord", &o->rudder_tip_chord_m, "Rudder tip chord, m");
  optional("--rudder-span", &o->rudder_span_m, "Rudder span below the canoe body, m");
  a->add_option("--rudder-tc", o->rudder_thickness_ratio, "Rudder thickness ratio t/c")
      ->capture_default_str();
  a->add_option("--twin-rudder-angle", o->twin_rudder_angle_deg,
                "Lateral inclination of twin rudders, degrees")
      ->capture_default_str();
  a->add_option("--name", o->file_name, "FILE field of line 1 (7 characters)")
      ->capture_default_str();
  a->add_option("--class", o->class_name, "CLASS field of line 1")->capture_default_str();
  a->add_option("--age-date", o->age_date, "Age date 1MYY of line 1")->capture_default_str();
  a->add_flag("--imperial", o->imperial, "Write ft*100 instead of mm");
  a->add_option("--points", o->points_per_station, "Points per station on the canoe body")
      ->capture_default_str();
}

}  // namespace

int main(int argc, char** argv) {
  orc::tools::Tool tool({"hullgen",
                         "Synthesize a complete, valid ORC offset file (.OFF) from a yacht's "
                         "main dimensions: canoe body, fin or bulb keel, rudder(s).",
                         "hullgen --loa 12 --lwl 10.8 --beam 3.7 --canoe-draft 0.42 "
                         "--displacement 5600 --keel bulb --draft 2.5 -o boat.off",
                         "off2hull (reads .OFF files), lpp"});
  HullgenOptions options;
  std::string output;
  Bind(tool.app(), &options);
  tool.app().add_option("-o,--output", output, "Offset file to write (.off)")->required();
  return tool.Run(argc, argv, [&]() {
    orc::io::CheckOutputs({{"-o", output, orc::io::OutputKind::kOffsets}});
    auto result = orc::offsets::GenerateHull(options);
    orc::io::WriteFileAtomic(output, orc::offsets::WriteOffsetFile(result.hull));
    using orc::FormatNumber;
    auto r3 = [](double v) { return FormatNumber(std::round(v * 1000) / 1000); };
    if (!result.target_note.empty()) tool.Warn(result.target_note);
    tool.Summary("wrote " + output + ": " + std::to_string(result.hull.stations_size()) +
                 " stations, displacement " + FormatNumber(std::round(result.displacement_kg)) +
                 " kg (section fullness " + r3(result.section_fullness) + "), wetted surface " +
                 FormatNumber(std::round(result.wetted_surface_m2 * 100) / 100) + " m2, Cp " +
                 r3(result.prismatic) + ", canoe draft " + r3(result.canoe_draft_m) +
                 " m, freeboards " + r3(result.freeboard_forward_m) + " m at X " +
                 r3(result.forward_station_x_m) + ", " + r3(result.freeboard_aft_m) + " m at X " +
                 r3(result.aft_station_x_m));
    return 0;
  });
}
