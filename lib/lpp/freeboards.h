#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/hull/sections.h"
#include "lib/hull/waterplane.h"
#include "proto/hull.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

// Where the freeboards are measured and the sheer height there.
struct FreeboardStations {
  double x_forward = 0, x_aft = 0;
  double sheer_forward_z = 0, sheer_aft_z = 0;
  bool found = false;  // false: neither station codes nor header positions
};

// The stations coded 1 and 2 (SCD), else the header's SFFP and SAFP (mean of
// the two sides); the sheer is the station's sheer point raised by the
// header's FFPV / FAPV (for stations where it could not be taken).
FreeboardStations FindFreeboardStations(const orc::v1::Hull& hull, const hull::HullGeometry& g);

// The measurement-trim waterplane (4.2.1): upright, through the points
// freeboard_forward below the sheer at the forward freeboard station and
// freeboard_aft below it at the aft one.
hull::Waterplane MeasurementPlane(const FreeboardStations& stations, double freeboard_forward,
                                  double freeboard_aft);

// Height of the sheer (mean of the two sides) at x, linear between stations.
double SheerZ(const hull::HullGeometry& g, double x);
// Half-breadth at the sheer (mean of the two sides) at x.
double SheerHalfBreadth(const hull::HullGeometry& g, double x);

// The weighted average freeboard of 5.28 / 5.30 at a waterplane: at each
// station the height of the highest point of the canoe body above the
// water (the sheer upright, the windward sheer heeled), weighted from
// hsa_weight_stern at the last station to hsa_weight_bow at the first.
double AverageFreeboard(const hull::HullGeometry& g, const hull::Waterplane& plane,
                        const orc::v1::StabilityRules& rules);

// The hull side area of eqs 5.28 and 5.30, HSA = the integral over LOA of
// freeboard w(x), from the average freeboard of AverageFreeboard: with w
// linear from stern to bow its integral is LOA (w_stern + w_bow) / 2, half
// the LOA with the text's 0.375 and 0.625. The text also writes the area as
// fb LOA, which holds only for weights averaging 1; the integral is taken
// (docs/fidelity.md item 11: the two readings on the certificates).
double HullSideArea(double average_freeboard_m, double loa_m, const orc::v1::StabilityRules& rules);

// The sheer table of every station above the two trims.
std::vector<orc::v1::SheerPoint> SheerTable(const hull::HullGeometry& g,
                                            const hull::Waterplane& measurement,
                                            const hull::Waterplane& sailing);

}  // namespace orc::lpp
