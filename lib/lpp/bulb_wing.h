#pragma once

#include "lib/hull/sections.h"
#include "lib/hull/waterplane.h"
#include "proto/lpp.pb.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

// The bulb and winglet detection and the effective draft correction of
// 4.2.7 on the keel body, at the sailing waterplane (upright).
//
// The section examined is the keel station holding the widest measured
// point (the first met going down). From it the 10 degree line test moves
// down to the lowest measured point outside the line inclined 10 degrees
// inboard (MAXW, TMAXW). Winglets exist when a line from there to a point of
// the centreplane less than MAXW/4 above or below (within the section's
// height: below the tip nothing is keel) leaves the keel's section; otherwise a bulb exists
// when such a line within MAXW does. With winglets, a bulb is looked for at
// the widest point that fails the winglet test (a thick body), and
// MAXW = WBULB + WWING. UPBULBF is f4(Abu/Ar) of the rectangle from the
// widest point to the bulb's top at 0.05 DHK0 off the centreline (1 when the
// bulb is narrower than that). DeltaD follows the ERRATA reading of eq 4.27:
//   DeltaD/MHSD = f1((DHK0 - TMAXW) / (0.5 MAXW)) (FLAGBULB UPBULBF 0.5
//     f2(WBULB/DHK0) WBULB / (FLAGWING WWING + WBULB) + FLAGWING f3(MAXW/DHK0))
// then the limitations: DeltaD >= -0.025 DHK0, faded linearly to 0 as
// TMAXW + MAXW/2 rises from DHK0 to DHK0 - MAXW.
// Fills the bulb/wing fields of draft and sets delta_d_m and mhsd_m
// (mhsd_hull_keel_m and mhsd_centreboard_m must be set).
void ApplyBulbWing(const hull::HullGeometry& geometry, int keel_body,
                   const hull::Waterplane& sailing, const orc::v1::BulbWingRules& rules,
                   orc::v1::EffectiveDraft* draft);

// f1, f2, f3 of eq 4.27 and f4 of UPBULBF.
double BulbF1(double x, const orc::v1::BulbWingRules& r);
double BulbF2(double x, const orc::v1::BulbWingRules& r);
double BulbF3(double x, const orc::v1::BulbWingRules& r);
double BulbF4(double x, const orc::v1::BulbWingRules& r);

}  // namespace orc::lpp
