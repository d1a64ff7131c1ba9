#pragma once

#include <array>
#include <optional>

#include "lib/core/interpolation.h"
#include "lib/hydro/parameters.h"
#include "proto/rules_hydro.pb.h"

// Induced drag of 6.5: the lift-area lines of the canoe body and of the
// appendages, the hull's yaw asymmetry, the heel-dependent rudder area, the
// effective-draft corrections of 6.5.1, the special configurations and the
// multiplier of Figure 6.10; eq 3.14 for yachts with foils.

namespace orc::hydro {

// What the induced drag needs of the sailing state and the hull condition.
struct InducedInputs {
  double q_pa = 0;          // 0.5 rho V^2
  double side_force_n = 0;  // carried by hull and appendages (eq 3.15 with foils)
  double heel_rad = 0;
  double fn = 0;   // V / sqrt(g LSM1)
  double lvr = 0;  // LSM1 / Vol^(1/3)
  double tws_kt = 0;
  double drive_side_ratio = 0;  // aero driving force over side force (Figure 6.10)
  double lsm1_m = 0;
  double btr = 0;
  double canoe_volume_m3 = 0;
  double canoe_lateral_area_m2 = 0;
  double canoe_effective_draft_m = 0;
  double hull_yaw_asymmetry_rad = 0;
  double effective_draft_m = 0;  // MHSD at this heel
  double keel_root_depth_m = 0;
  double canard_root_depth_m = 0;
  double max_draft_m = 0;
  double fixed_lift_area_m2 = 0;   // keels and boards
  double rudder_lift_area_m2 = 0;  // rudders' physical area
  bool foils = false;              // eq 3.14 instead of eq 6.37
};

struct InducedResult {
  double drag_n = 0;
  double hull_drag_n = 0;  // eq 6.37 components (before the multiplier)
  double appendage_drag_n = 0;
  double leeway_rad = 0;
  double hull_force_n = 0;  // side-force shares at that leeway
  double appendage_force_n = 0;
  double appendage_lift_area_m2 = 0;  // keels, boards and rudders at this heel
  double rudder_area_factor = 0;      // rudder lift area over its physical area
  double effective_draft_m = 0;       // of the appendages, corrections applied
  double root_factor = 1;             // beffav_mult (6.39) with the configuration's weight
  double funsteady = 1;               // eq 6.48
  double multiplier = 1;              // Figure 6.10 as applied
};

class InducedModel {
 public:
  InducedModel(const orc::v1::HydroInducedRules& rules, double water_density_kgm3,
               InducedConfiguration configuration, bool hull_lift, const CanardData& canard);

  InducedResult Compute(const InducedInputs& in) const;

  // The pieces, for tests and reports.
  double RudderAreaFactor(double heel_rad) const;
  double LiftSlope(double aspect_ratio) const;  // dCL/dbeta per rad
  double KeelRootFactor(const InducedInputs& in) const;
  // dist_min and dist_max of eqs 6.44 and 6.43, m (the keel root below the
  // wave's trough and crest); none where the configuration keeps no share
  // of the loss (twin daggerboards). Where one of them is zero, tratio
  // meets its lower bound of 0 (6.41-6.42) and the induced drag kinks.
  std::optional<std::array<double, 2>> RootDistances(const InducedInputs& in) const;
  double Funsteady(double tws_kt, double canoe_volume_m3) const;
  double Multiplier(double heel_rad, double drive_side_ratio) const;
  double WaveEnergy(double tws_kt) const;  // eq 6.47

 private:
  orc::v1::HydroInducedRules rules_;
  orc::v1::HydroInducedConfiguration config_;
  double rho_ = 0;
  bool hull_lift_ = true;
  CanardData canard_;
  Table1D hdyn_, multiplier_;
  Table2D efficiency_;
};

}  // namespace orc::hydro
