#pragma once

#include <string>
#include <vector>

// The hull and appendage quantities the hydrodynamic model of chapter 6
// needs, in SI units (m, m^2, m^3, kg, rad). The heel- and volume-dependent
// part (HullCondition) is what the LPP tabulates for the sailing trim at a
// set of heel angles and, for foiling yachts, of submerged volumes (3.5.2);
// the rest does not depend on the sailing state. adapter.h fills this
// from lpp.pb and the boat file; tests fill it directly.

namespace orc::hydro {

// One horizontal strip of an appendage (4.3.1, Figure 6.1). The keel and
// rudder have five, numbered from the bottom (strip 1 is the deepest);
// boards, twin keels and foils one (4.2.6, 3.5.1).
struct AppendageStrip {
  double area_m2 = 0;  // wetted area (both sides) at this heel
  // Mean chord; for a bulb strip the longest fore-and-aft extent of its
  // offsets (6.1.2).
  double chord_m = 0;
  // t/c; for a bulb strip (1.6 volume / area) / 0.66 over the chord (6.1.2).
  double thickness_chord = 0;
  double volume_m3 = 0;  // strip volume (6.3.3)
  double depth_m = 0;    // centroid below the sailing waterplane (6.3.3)
  // The LPP flagged strip 1 as a bulb (chord more than 1.2 that of strip 2,
  // 6.1.2): viscous form factor of eq 6.6.
  bool bulb = false;
};

enum class AppendageKind {
  kKeel,    // fin keel (canted or not) with its bulb, twin keels
  kRudder,  // aft rudder or each of twin rudders: lift area grows with heel (6.5)
  kBoard,   // daggerboard, bilgeboard, canard, centreline lifting board (3.4)
  kFoil,    // lifting foil or DSS of 3.5: friction here, lift in FoilGeometry
};

// What does not change with heel: the appendage's name (for messages) and kind.
struct Appendage {
  std::string name;
  AppendageKind kind = AppendageKind::kKeel;
};

// The appendage at one heel angle and submerged volume.
struct AppendageCondition {
  std::vector<AppendageStrip> strips;  // bottom first
  // Area that carries side force in the lift-area line of 6.5 (lateral
  // projected area; a canted keel's projection on the hull centreplane; 0
  // for an appendage raised or not lifting). Rudders: the physical area,
  // which the model scales with heel.
  double lift_area_m2 = 0;
};

// The hull at one heel angle and submerged volume, sailing trim (4.2.2).
// Lengths LSM are eq 4.11 at the flotation planes of Table 6.1.
struct HullCondition {
  double heel_rad = 0;
  // Submerged displacement over the sailing displacement (1 unless foils
  // lift the hull, 3.5.2).
  double buoyancy_fraction = 1;

  double canoe_volume_m3 = 0;  // Vol, canoe body volume (LVR, eqs 6.48, 6.50)
  double volume_m3 = 0;        // immersed volume of hull and appendages (eq 3.17)
  double lsm1_m = 0;           // LSM1 = RRLSM1, sailing waterplane
  double rrlsm4_m = 0;         // RRLSM4 (Table 6.1)
  double rrlsm6_m = 0;         // RRLSM6
  double btr = 0;              // BTR = B / T (eq 4.13)
  double beam_m = 0;           // B, effective beam (eq 4.14), for L/B of eq 6.70
  double wetted_area_m2 = 0;   // canoe-body wetted area (eq 6.2, 6.4)

  // Network inputs 6-14 of Table 6.2 (positions normalised by the LWL, from
  // the bow).
  double lsm1_ratio_xya = 0;  // LSM1RATIOXYA = LSM1_YA / LSM1_XA
  double lsm4_ratio_xya = 0;  // LSM4RATIOXYA
  double lsm1_ratio_xyb = 0;  // LSM1RATIOXYB
  double lsm4_ratio_xyb = 0;  // LSM4RATIOXYB
  double x_max_section = 0;   // X_MAX_SECT_AREA
  double lcb_fraction = 0;    // LCB
  double lcf_fraction = 0;    // LCF
  double cwpa = 0;            // CWPA, waterplane area coefficient
  double cm = 0;              // CM, maximum section coefficient

  // Lift-area line of the canoe body (6.5).
  double canoe_lateral_area_m2 = 0;  // centreplane projection below the waterplane
  // Effective canoe-body draft (span of its lift line): eqs 4.16-4.20 on the
  // canoe body alone, which vanish for a shallow canoe body upright (the
  // streamline contraction of the reduced draft); the canoe then carries no
  // lift.
  double canoe_effective_draft_m = 0;
  // Hull yaw at zero leeway from the asymmetry of the heeled hull (the
  // transverse shift of the centres of buoyancy of the fore and aft
  // bodies), positive where it adds to the leeway.
  double hull_yaw_asymmetry_rad = 0;

  // Appendages (6.5): effective draft MHSD at this heel for the
  // configuration (4.2.6, Table of 6.5), depth of the keel root chord below
  // the waterplane (z_root of eqs 6.43-6.44), depth of the canard root (t_c
  // root of eq 6.38, 0 without a canard) and the maximum draft (Tmax of eq
  // 3.14).
  double effective_draft_m = 0;
  double keel_root_depth_m = 0;
  double canard_root_depth_m = 0;
  double max_draft_m = 0;

  std::vector<AppendageCondition> appendages;  // HydroParameters::appendages, same order
};

// The special configurations of the table of 6.5.
enum class InducedConfiguration {
  kConventional,
  kCantingKeel,
  kCantingKeelCanard,  // canting keel with a centreline canard or daggerboard
  kCantingKeelTwinDaggerboards,
};

enum class HullMaterial { kCarbon, kLight, kCored, kSolid };  // Table 6.4

enum class PropellerInstallation { kNone, kShaft, kStrutDrive, kInAperture, kTractor };
enum class PropellerType { kFolding, kFeathering, kSolid };

// Propeller measurements of 6.2 (Figure 6.3).
struct PropellerData {
  PropellerInstallation installation = PropellerInstallation::kNone;
  PropellerType type = PropellerType::kSolid;
  int blades = 2;
  bool twin = false;   // 6.2.5
  double prd_m = 0;    // PRD, diameter
  double phd_m = 0;    // PHD, hub diameter
  double phl_m = 0;    // PHL, hub length
  double psd_m = 0;    // PSD, shaft diameter
  double esl_m = 0;    // ESL, exposed shaft length
  double psa_rad = 0;  // PSA, shaft angle
  double st1_m = 0;    // ST1 .. ST5, strut (Figure 6.3)
  double st2_m = 0;
  double st4_m = 0;
  double st5_m = 0;
  double apt_m = 0;  // APT, APH, APB: aperture
  double aph_m = 0;
  double apb_m = 0;
  // Wetted area of a skeg in front of a strut drive (note 4 of 6.2.2), 0 if none.
  double skeg_area_m2 = 0;
};

// Centreboard of eqs 6.10-6.12 (absent when ecm_m is 0).
struct CentreboardData {
  double ecm_m = 0;  // ECM, extension
  // CBTC, CBMC, CBRC; all zero when the chords were not measured (eq 6.12).
  double cbtc_m = 0;
  double cbmc_m = 0;
  double cbrc_m = 0;
};

// Canard or centreline daggerboard of eq 6.38 (span 0 when there is none).
struct CanardData {
  double span_m = 0;     // c_span
  double angle_rad = 0;  // c_angle, to the longitudinal centreplane
};

// The transom of 6.6 in sailing trim upright. Heights are above the sailing
// waterplane (negative below it).
struct TransomData {
  bool present = false;
  double lower_edge_height_m = 0;  // z_tran, the lowest point of the transom
  // H_Tprof: where the regression line of the afterbody profile meets the
  // transom (eq 6.62).
  double profile_height_m = 0;
  double overhang_m = 0;  // LSM5c - LSM1c (eq 6.61); 0 when immersed
  // Growth of the overhang per metre the transom edge rises above the
  // waterplane (LSM5c recomputed by the LPP at a raised stern), for the
  // crew-shift iteration; 0 when not given.
  double overhang_per_rise = 0;
  double ams1_m2 = 0;  // AMS1c, maximum section area (eq 6.63)
  // Area of the transom below a horizontal plane at each height (ascending).
  std::vector<double> area_height_m;
  std::vector<double> area_m2;
  // Trim by a forward crew shift (2012 iteration): the crew mass, the
  // longitudinal metacentric height and the distance from the centre of
  // flotation aft to the transom.
  double crew_mass_kg = 0;
  double gml_m = 0;
  double lcf_to_transom_m = 0;
};

// The inputs of the pitch gyradius of 6.8.2 (eqs 6.75-6.77, items 1-9).
struct GyradiusInputs {
  // Mast and rigging as used (measured MWT/MCG, or the defaults scaled for
  // carbon masts and fibre rigging) and the default aluminium mast and
  // rigging, masses and heights of their centres of gravity above the sheer
  // (riganal's RigWeights).
  bool mast_measured = false;
  double mast_rigging_kg = 0;
  double mast_rigging_vcg_m = 0;
  double default_mast_rigging_kg = 0;
  double default_mast_rigging_vcg_m = 0;
  double hbi_m = 0;         // sheer at the mast above the waterplane
  int spreader_sets = 0;    // including jumpers (item 3)
  int inner_forestays = 0;  // adjustable inner forestays
  int running_backstay_pairs = 0;
  bool mizzen = false;                 // item 4
  bool forward_accommodation = false;  // item 5
  bool carbon_rudder = false;          // item 6
  bool cruiser_racer_division = false;
  bool cruiser_racer_appendix1 = false;  // item 7
  double sail_area_m2 = 0;               // AREA_MAIN + AREA_GENOA (item 8)
  bool light_lifelines = false;          // item 9
  // Anchor and chain of the Cruiser/Racer allowance: mass, and the
  // longitudinal positions (from the stem) of it and of the centre of
  // gravity, with the LOA for the forward-30 % test.
  double anchor_chain_kg = 0;
  double anchor_chain_x_m = 0;
  double lcg_x_m = 0;
  double loa_m = 0;
};

// A lifting foil or DSS of 3.5.1 active on this tack (only the leeward foil
// lifts, 3.5.3): its planform projected on the plane parallel to the power
// axis, and the direction of its lift in boat axes (y to leeward, z up,
// upright), a unit vector. Its wetted strips for friction are an appendage
// of kind kFoil.
struct FoilGeometry {
  std::string name;
  double area_m2 = 0;  // A_F
  double span_m = 0;   // b_F
  double normal_y = 0;
  double normal_z = 1;
  // Centre of pressure in boat axes, from the centreline (to leeward) and
  // the sailing waterplane (up), for the roll moment.
  double centre_y_m = 0;
  double centre_z_m = 0;
};

struct HydroParameters {
  // Grid of conditions: heel angles ascending from 0, buoyancy fractions
  // descending from 1; conditions[v * heel_rad.size() + h] is at heel_rad[h]
  // and buoyancy_fraction[v].
  std::vector<double> heel_rad;
  std::vector<double> buoyancy_fraction = {1.0};
  std::vector<HullCondition> conditions;
  // The full-foiling run (3.5.3) flying: one condition per heel_rad, the
  // hull raised until its canoe body clears the water, the appendages and
  // foils cut to their wetted portion there (3.5.1); empty otherwise.
  std::vector<HullCondition> flying;
  std::vector<Appendage> appendages;

  double displacement_kg = 0;  // sailing trim (W of eqs 3.17-3.19)
  // 3.5.3: the full-foiling run, the foils' CL fixed by eq 3.19 (else the
  // semi-foiling one of 3.5.2, CL a control).
  bool full_foiling = false;
  HullMaterial material = HullMaterial::kCored;
  InducedConfiguration configuration = InducedConfiguration::kConventional;
  bool keel_trim_tab = false;  // eqs 6.13-6.15
  CanardData canard;
  CentreboardData centreboard;
  PropellerData propeller;
  TransomData transom;
  GyradiusInputs gyradius;
  std::vector<FoilGeometry> foils;
};

// The first thing wrong with the parameters ("" when they are usable): a
// field path, the value and what was expected.
std::string ParametersProblem(const HydroParameters& p);

}  // namespace orc::hydro
