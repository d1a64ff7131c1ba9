#pragma once

#include "lib/hydro/parameters.h"
#include "proto/rules_hydro.pb.h"

// Pitch radius of gyration of 6.8.2 (eqs 6.75-6.77, items 1-9 and the
// Cruiser/Racer anchor allowance).

namespace orc::hydro {

// Each term of GYR, for the report of a boat's gyradius.
struct GyradiusTerms {
  double kyy_m = 0;          // eq 6.75
  double lsmh_m = 0;         // eq 6.76
  double base = 0;           // KYY / LSMH
  double mast = 0;           // items 1-2
  double rig_count = 0;      // item 3
  double mizzen = 0;         // item 4
  double accommodation = 0;  // items 5, 7, 8
  double carbon_rudder = 0;  // item 6
  double lifelines = 0;      // item 9
  double anchor = 0;         // Cruiser/Racer allowance
  double gyr = 0;            // eq 6.77: the sum
};

// lsm1_m and lsm4_m upright in sailing trim; imsl_coefficient the 0.3194 of
// eq 6.76 (rules.lpp.lengths); SA/VOL of item 8 takes the volume as the
// displacement over the water density.
GyradiusTerms Gyradius(const GyradiusInputs& in, double lsm1_m, double lsm4_m,
                       double displacement_kg, double imsl_coefficient, double water_density_kgm3,
                       const orc::v1::HydroGyradiusRules& rules);

}  // namespace orc::hydro
