#pragma once

#include "lib/hull/waterplane.h"
#include "lib/lpp/inputs.h"
#include "proto/lpp.pb.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

// The measurement-trim facts the sailing trim is built on.
struct LightShip {
  double mass_kg = 0;      // displacement in light ship (measurement) trim
  hull::Point3 g;          // its centre of gravity (y = 0)
  double lsm0_m = 0;       // LSM0
  double lcb_m = 0;        // LCB in measurement trim
  hull::Waterplane plane;  // measurement-trim flotation plane
};

// Default crew weight of eq 4.1, at most the fraction of the light ship.
double DefaultCrewWeight(double lsm0, double light_mass, const orc::v1::SailingTrimRules& rules);

// Sail weights of eq 4.6. rm25_nm is the righting moment at 25 deg; hbi_m
// the sheer above the measurement waterplane at the mast; dhk_m the keel
// draft. A sail kind with no area weighs nothing (the 1.5 kg of mw and jibw
// is a part of a sail that exists). rnjibs is held in [5, 8] before the
// flying headsails are taken off it, and never below 0.
orc::v1::SailWeights SailWeightsOf(const SailInputs& sails, double lsm0, double rm25_nm,
                                   double hbi_m, double dhk_m,
                                   const orc::v1::SailingTrimRules& rules);

// The weights of the sailing trim (4.2.2): light ship, default crew (eq
// 4.1-4.3), gear (eq 4.5, at the rules' stand-in position), mainsail and
// other sails (eq 4.6-4.10), with their combined mass and centre.
orc::v1::SailingTrim SailingTrimWeights(const LightShip& light, const SailInputs& sails,
                                        double rm25_nm, double hbi_m, double dhk_m,
                                        const orc::v1::SailingTrimRules& rules);

}  // namespace orc::lpp
