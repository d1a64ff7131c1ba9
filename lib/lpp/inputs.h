#pragma once

#include <optional>
#include <string>
#include <vector>

#include "proto/lpp.pb.h"

namespace orc::lpp {

// Everything the LPP needs that is not in the offset file: the afloat
// measurements, the crew, the sails whose weights trim the boat, movable
// ballast and the appendages entered by their dimensions (.DXT). Filled from
// the boat file by the adapter (boat_inputs.h), or by tests directly; a bare
// hull uses the defaults below.
//
// Lengths in m, masses in kg, angles in rad, in the offsets' frame (x aft
// from the stem, y to starboard, z up).

// One reading of the inclining test: a weight moved across the boat by
// shift_m gave the heel heel_rad (positive to the side it was moved to).
struct InclineReading {
  double weight_kg = 0;
  double shift_m = 0;
  double heel_rad = 0;
};

// The sail inventory and rig heights of the sail weights (eq 4.6-4.10) and
// of the default righting moment (eq 4.33). Areas are the rated areas of
// the largest sail of each kind (riganal's), 0 when there is none.
struct SailInputs {
  double p_m = 0;                       // P, mainsail hoist
  double bas_m = 0;                     // BAS, boom above sheer
  double mainsail_area_m2 = 0;          // A_main
  double jib_area_m2 = 0;               // A_jib
  double mizzen_area_m2 = 0;            // A_miz
  double spinnaker_area_m2 = 0;         // A_spin
  double flying_headsails_area_m2 = 0;  // A_tothsf, all headsails set flying
  int flying_headsails = 0;             // nhsf
  // Default RM (eq 4.33): the upwind sail area SA (0: main + jib + mizzen)
  // and the area-weighted height of the sails' centres of effort above the
  // sheer, sum(CEH A) / SA.
  double upwind_area_m2 = 0;
  double ce_height_m = 0;
};

// An appendage entered by its dimensions (3.4.3, 4.2.6, 4.3.2), or the
// offsets' double-rudder line. Kinds: twin rudder, centreboard, daggerboard,
// bilgeboard, canard, twin keel, DSS, foil, bulb (of a twin keel or a
// canting keel, 4.2.6).
struct DimensionedAppendageInput {
  orc::v1::AppendageKind kind = orc::v1::APPENDAGE_KIND_UNSPECIFIED;
  std::string name;
  double x_m = 0;          // longitudinal position of the centroid
  double y_offset_m = 0;   // root off the centreline; > 0 makes a pair, one each side
  double angle_rad = 0;    // inclination from the vertical, tip outboard positive
  double span_m = 0;       // along its axis (centreboard: extension ECM below the hull/keel)
  double mhsd_span_m = 0;  // centreboard: corrected extension ECE of eq 4.22; 0: span
  double root_chord_m = 0;
  double tip_chord_m = 0;  // 0: same as the root (a mean chord)
  double mid_chord_m = 0;  // centreboard CBMC (eq 6.11); 0: mean of root and tip
  double root_thickness_m = 0;
  double tip_thickness_m = 0;  // 0: same as the root
  bool retractable = false;
  double retracted_fraction = 0;  // bilgeboard fraction still down when retracted
  // Foil (3.5.1): the leading edge as points with their chord and thickness;
  // the power axis (default y). When given, these replace span and chords.
  struct FoilPoint {
    double x_m = 0, y_m = 0, z_m = 0, chord_m = 0, thickness_m = 0;
  };
  std::vector<FoilPoint> leading_edge;
  double power_axis[3] = {0, 1, 0};
  // Bulb (4.2.6).
  double bulb_length_m = 0, bulb_width_m = 0, bulb_height_m = 0;
};

// Water ballast (3.4.4), one pair of tanks, one each side.
struct WaterBallastInput {
  std::string name;
  double volume_m3 = 0;  // one side's tank
  double density_kgm3 = 1025;
  // Fresh water ballast (3.4.4, 2016): never emptied, shifted to windward
  // upwind and kept aboard downwind.
  bool fresh_water = false;
  // Position; unset takes the defaults of 3.4.4 (VCG 0.5 freeboard aft, LCG
  // 0.70 LOA, arm 0.90 crew arm).
  std::optional<double> x_m, z_m, arm_m;
};

// Canting keel (3.4.1): the masses that cant and the maximum cant.
struct CantingKeelInput {
  double bulb_mass_kg = 0;
  double fin_mass_kg = 0;  // its centre midway between the pivot and the bulb's
  double max_cant_rad = 0;
  // The canting axis; unset: the keel's root (from the offsets).
  std::optional<double> pivot_z_m;
  // The bulb's centre of gravity; unset: the centre of the keel's bottom
  // strip (from the offsets).
  std::optional<double> bulb_cg_z_m;
};

struct LppInputs {
  // Measured freeboards at the freeboard stations (mean of port and
  // starboard). Unset: the hull floats at the offsets' Z = 0.
  std::optional<double> freeboard_forward_m;
  std::optional<double> freeboard_aft_m;
  double measurement_water_density_kgm3 = 1025;  // water of the afloat measurement
  // Inclining test; empty: the VCG comes from the default RM of eq 4.33.
  std::vector<InclineReading> inclining;
  // Declared crew weight for the crew righting moment; unset: the default
  // of eq 4.1.
  std::optional<double> declared_crew_kg;
  bool sportboat = false;    // ORC sportboat: CEXT, LPS limit 90 deg
  bool crew_hiking = false;  // sportboat rail crew hiking (CEXT 0.5 m)...
  int trapeze_crew = 0;      // ...except these, on trapezes (CEXT 1.2 m)
  // A righting moment at 1 degree measured directly instead of inclining
  // readings (N m), for the VCG.
  std::optional<double> measured_rm1_nm;
  // Stem to mast (SFBI) for HBI; unset: the offsets' header SFBI when not 0.
  std::optional<double> mast_x_m;
  SailInputs sails;
  std::vector<DimensionedAppendageInput> appendages;
  std::vector<WaterBallastInput> water_ballast;
  std::optional<CantingKeelInput> canting_keel;
  // Where these came from, for messages ("defaults", or the boat file).
  std::string source = "defaults";
  bool defaults = true;  // no boat file: every input is a default

  // False with the broken constraint named in why.
  bool IsValid(std::string* why) const;
};

// How the LPP computes (not what): grids of the tables and mesh density.
struct LppOptions {
  // Heel angles of the VPP table (rad), increasing from 0. Default 0 to 60
  // degrees by 5.
  std::vector<double> heel_table_rad;
  // Step of the righting arm curve from 0 to 180 degrees. Default 2 degrees.
  double rm_curve_step_rad = 0.03490658503988659;
  // Rows of the volume table, sailing volume down to 50 % of the
  // measurement volume. Default 11.
  int volume_rows = 11;
  // Points per girth of the surface mesh for wetted areas. Default 96.
  int mesh_samples = 96;

  LppOptions();
  bool IsValid(std::string* why) const;
  // A canonical rendering for the provenance digest.
  std::string Canonical() const;
};

}  // namespace orc::lpp
