#pragma once

#include <string>
#include <vector>

#include "lib/lpp/flotation.h"
#include "lib/lpp/inputs.h"
#include "proto/lpp.pb.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

// GM of the inclining test: the least-squares slope through the origin of
// tan(heel) against the heeling moment w d / displacement.
double InclinedGm(const std::vector<InclineReading>& readings, double displacement_kg);

// KM, the height of the transverse metacentre (z in the hull's frame), at
// the upright plane floating volume: GZ / sin(phi) of a centre of gravity
// at z = 0, heeled 1 and 2 deg at the plane's trim and extrapolated to zero
// heel (removing the BM tan^2(phi) / 2 of wall-sided growth).
double MetacentreZ(const HullModel& model, const hull::Waterplane& upright, double volume);

// The mass and centre the righting arm is computed for.
struct Loading {
  double volume_m3 = 0;  // immersed volume it floats
  hull::Point3 g;        // centre of gravity
  double density_kgm3 = 1025;
};

// Solves the free-trim flotation at every heel, continuing from the last
// ones; unconverged points are named in warnings. With planes, also the
// solved waterplane of every heel (starts for solves near the curve's heels).
std::vector<orc::v1::RightingArm> RightingArmCurve(const HullModel& model,
                                                   const hull::Waterplane& upright,
                                                   const Loading& loading,
                                                   const std::vector<double>& heels,
                                                   std::vector<std::string>* warnings,
                                                   std::vector<hull::Waterplane>* planes = nullptr);

// The limit of positive stability: the first heel after the greatest
// righting arm at which it vanishes (found by bisection between the curve's
// points); the last heel of the curve when it never does. planes, the
// curve's (RightingArmCurve), start the bisection near its root.
double LimitOfPositiveStability(const HullModel& model, const hull::Waterplane& upright,
                                const Loading& loading,
                                const std::vector<orc::v1::RightingArm>& curve,
                                const std::vector<hull::Waterplane>* planes = nullptr);

// A start for a free-trim solve at heel: the planes of the two curve heels
// around it, interpolated (upright without planes, or outside the curve).
hull::Waterplane CurveStart(const std::vector<orc::v1::RightingArm>& curve,
                            const std::vector<hull::Waterplane>& planes,
                            const hull::Waterplane& upright, double heel);

// The righting arm of the loading at one heel, free trim, the solve
// starting from the plane from (its heel replaced): the upright plane, or
// a solved plane near heel.
double RightingArmAt(const HullModel& model, const hull::Waterplane& from, const Loading& loading,
                     double heel, hull::Waterplane* plane = nullptr);

// The crew on the rail (4.4.3, eq 4.30, 4.31). lsm0_m decides the rail
// rule; crewl_m is the crew's centre (eq 4.2); the lever arm is the mean
// half-breadth of the sheer over the rail length occupied.
orc::v1::CrewArm CrewRighting(const hull::HullGeometry& g, double crew_kg, double lsm0_m,
                              double crewl_m, const LppInputs& inputs,
                              const orc::v1::StabilityRules& rules);

// RMV of eq 4.32. The printed bracket "(1 - 6.25 B/sqrt(AMS1) - 2.1)" is
// garbled; it is read as (1 - 6.25 (B / sqrt(AMS1) - 2.1)), which is zero
// for B / sqrt(AMS1) = 2.26, a loss of stability with speed for narrow deep
// hulls and a gain for beamy shallow ones, of a few per cent of RM at 20 deg
// and SLR 1 on real hulls; the other readings give brackets of -18 or a
// sign that does not change with the hull. DSPL in kg, LSM1 in m, so the
// coefficient is in kg m per (SLR deg), here times g.
orc::v1::Rmv RmvTerms(double displacement_kg, double lsm1_m, double b_m, double ams1_m2,
                      const orc::v1::StabilityRules& rules);

// HA of eq 4.33: the sails' centre of effort above the sheer, HBI and 0.45
// DHKA.
double HeelingArm(double ce_height_m, double hbi_m, double dhka_m,
                  const orc::v1::StabilityRules& rules);

// For a boat without an inclining test (4.4.5): the sailing-trim VCG whose
// RM at one degree is the default of eq 4.33, lowered if need be to the one
// that gives the minimum LPS (103 deg, 90 for sportboats); hs describes the
// sailing trim.
orc::v1::DefaultRm DefaultRmTrim(const HullModel& model, const hull::Waterplane& sailing_plane,
                                 const Loading& sailing, const orc::v1::Hydrostatics& hs,
                                 double sail_area_m2, double ce_height_m, double hbi_m,
                                 double dhka_m, bool sportboat,
                                 const orc::v1::StabilityRules& rules);

// RM at one degree of eq 4.33 (N m) for the sailing trim.
double DefaultRm1(double btr, double volume_m3, double imsl_m, double sail_area_m2,
                  double heeling_arm_m, double imsb_m, double displacement_kg,
                  const orc::v1::StabilityRules& rules);

}  // namespace orc::lpp
