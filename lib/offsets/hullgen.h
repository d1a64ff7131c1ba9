#pragma once

#include <optional>
#include <string>

#include "proto/hull.pb.h"

namespace orc::offsets {

// Keel types hullgen can build into the offsets.
enum class KeelType {
  kNone,
  kFin,   // a tapered, swept fin
  kBulb,  // a fin with a bulb at its tip
  kStub,  // a shallow stub keel: the case of a centreboard (the board itself
          // goes in the boat file, as ORC's DXT data does)
};

// The kind of yacht, for the proportions of keel and rudder hullgen sizes
// from the draft when their chords are not given.
enum class YachtType {
  kCruiser,    // long, moderately swept fin: aspect ratio about 1.3
  kRacer,      // deep, narrow fin: aspect ratio about 2.6
  kSportboat,  // deep, narrow fin on a light hull: aspect ratio about 3
};

// Main dimensions of a yacht, as a certificate gives them, from which hullgen
// synthesizes a complete, valid offset file. Lengths in m, from the stem
// (X), the centreline (Y) and the design waterline (Z = 0). Unset optional
// values are derived from the main dimensions (see Resolve()).
struct HullgenOptions {
  // Canoe body.
  double loa_m = 10.0;                   // LOA
  double lwl_m = 8.7;                    // design waterline length
  double beam_m = 3.35;                  // maximum beam MB
  double canoe_draft_m = 0.45;           // Tc, canoe body below the DWL
  double displacement_kg = 4600;         // target, in sea water of 1025 kg/m3
  std::optional<double> bow_overhang_m;  // stem to the DWL's forward end; default 55 % of LOA - LWL
  double freeboard_bow_m = 1.10;         // sheer above the DWL at the stem
  double freeboard_stern_m = 0.85;       // sheer above the DWL at the transom
  double max_beam_position = 0.58;       // fraction of LOA from the stem
  double transom_beam_fraction = 0.75;   // transom width / beam
  // Transom bottom above the DWL where there is a stern overhang; its depth
  // below the DWL (immersion) when the DWL runs to the transom.
  double transom_height_m = 0.12;
  double transom_immersion_m = 0.0;
  // Exponent of the keel line's rise towards the bow (see CanoeShape).
  double keel_line_exponent = 1.5;

  // Shape targets, at most one. The wetted surface of hull and appendages
  // below the DWL is reached by varying the canoe draft (canoe_draft_m is
  // then where the search starts); the canoe body's prismatic coefficient
  // Cp by varying the keel line exponent.
  std::optional<double> wetted_surface_m2;
  std::optional<double> prismatic;

  // Unset: keel and rudder chords as fractions of LWL (10-14 % and 7 %).
  // Set: keel and rudder sized for the draft, with this type's aspect
  // ratio, sweep and rudder depth.
  std::optional<YachtType> type;

  // Keel. The fin's root lies on the canoe body; for a bulb keel the fin
  // ends at the bulb's axis and the bulb bottom is at the draft.
  KeelType keel = KeelType::kFin;
  double draft_m = 1.9;                     // total draft below the DWL
  std::optional<double> keel_x_m;           // root leading edge; default 36 % of LOA
  std::optional<double> keel_root_chord_m;  // default 14 % of LWL
  std::optional<double> keel_tip_chord_m;   // default 60 % (fin) or 80 % (bulb) of the root
  double keel_sweep_deg = 10.0;             // leading-edge sweep, aft positive
  double keel_thickness_ratio = 0.12;       // t/c of the fin sections
  std::optional<double> bulb_length_m;      // default 40 % of LWL
  std::optional<double> bulb_height_m;      // default 9 % of the bulb length
  std::optional<double> bulb_width_m;       // default 120 % of its height

  // Rudder: a spade on the centreline, or twin rudders (written as the
  // double-rudder line of Appendix A, not as stations).
  bool rudder = true;
  bool twin_rudders = false;
  std::optional<double> rudder_x_m;  // root leading edge; default 88 % of LWL + bow overhang
  std::optional<double> rudder_root_chord_m;  // default 8 % of LWL
  std::optional<double> rudder_tip_chord_m;   // default 60 % of the root
  std::optional<double> rudder_span_m;        // below the canoe body; default 75 % of (draft - Tc)
  double rudder_thickness_ratio = 0.12;
  double twin_rudder_angle_deg = 15;  // lateral inclination of twin rudders

  // Offset file metadata (line 1).
  std::string file_name = "HULLGEN";
  std::string class_name = "hullgen";
  std::string age_date = "0";   // 1MYY
  bool imperial = false;        // write ft*100 instead of mm
  int points_per_station = 24;  // on the canoe body

  // The constraint broken, or "" when the options describe a buildable yacht.
  std::string Invalid() const;
  bool IsValid(std::string* why) const;
  // A copy with every optional value set.
  HullgenOptions Resolve() const;
};

// What hullgen built, beside the offsets.
struct HullgenResult {
  orc::v1::Hull hull;             // without Provenance: an .OFF is not a stage file
  double displacement_kg = 0;     // achieved, canoe body plus appendages
  double section_fullness = 0;    // the fitted superellipse exponent of the sections
  double wetted_surface_m2 = 0;   // hull and appendages below the DWL, hullgen's integral
  double prismatic = 0;           // Cp of the canoe body
  double canoe_draft_m = 0;       // as built (fitted with a wetted-surface target)
  double keel_line_exponent = 0;  // as built (fitted with a prismatic target)
  // The shape target could not be reached: what was built comes nearest.
  std::string target_note;
  double freeboard_forward_m = 0;  // sheer above the DWL at the forward freeboard station
  double freeboard_aft_m = 0;      // and at the aft one
  double forward_station_x_m = 0;
  double aft_station_x_m = 0;
};

// Synthesizes the hull. Stations follow Appendix A: every 5 % of LOA, every
// 2.5 % in the front 15 %, plus stations at every vertex of the appendages'
// profiles, three more along the keel root, one at each end of the DWL (so
// that lpp's waterline is the LWL given) and one at the widest section (so
// that its maximum beam is the beam given). Deterministic. InputError when
// the options are invalid or the displacement target cannot be reached with
// these dimensions; a wetted-surface or prismatic target out of reach is
// met as nearly as the dimensions allow (target_note says so).
HullgenResult GenerateHull(const HullgenOptions& options);

}  // namespace orc::offsets
