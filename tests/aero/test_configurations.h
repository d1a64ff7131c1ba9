#pragma once

#include "lib/aero/aero_constants.h"
#include "lib/aero/configuration.h"
#include "lib/rules/rules.h"

namespace orc::aero::testing {

inline const orc::v1::Rules& Rules() { return rules::DefaultRules().rules; }

// The aero constants compiled from the default rules, once.
inline const AeroConstants& Constants() {
  static const AeroConstants c = CompileAeroRules(Rules().aero());
  return c;
}

// A mainsail alone with the same coefficients at every angle (CL 1.2, CD0
// 0.05, KPP 0.01), 20 m^2 with its centre of effort 4 m above a 1 m boom:
// 5 m above the base of I, 6 m above the water. P 10, BAS 1, IG 9.9 (the
// fractionality 0.9), roach 0.2, no headsail, no windage: every quantity of
// the model can be worked by hand.
inline AeroConfiguration SingleSail() {
  AeroConfiguration c;
  c.name = "single sail";
  Sail s;
  s.name = "M";
  s.role = SailRole::kMainsail;
  s.area_m2 = 20;
  s.datum_m = 1;
  s.ce_height_m = 4;
  s.coefficients = {{0.0}, {1.2}, {0.05}, 0.01};
  s.blanketing = Blanketing::kMainsail;
  c.sails = {s};
  c.reference_area_m2 = 20;
  c.depowering = Depowering::kJibRed;
  c.flat_min = 0.53;
  c.rig = {10, 1, 9.9, 1};
  c.effective_height = {0, 0.2, 0, 0};
  return c;
}

}  // namespace orc::aero::testing
