#pragma once

#include "lib/lpp/flotation.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

// The reduced draft xxy1 of eq 4.16-4.19 (or xy1 of eq 4.21-4.25) of a
// station with immersed canoe section area section_m2 and centreline
// immersed depth depth_m, treating hull and keel as half of a slender body
// of elliptic section of beam-depth ratio btr. 0 where a radicand of eq
// 4.17 or 4.18 is negative (a station without a keel reaching below the
// equivalent body).
double ReducedDraft(double section_m2, double depth_m, double btr);

struct HullKeelDraft {
  double trmax_m = 0;  // max xxy1 over the stations (TRMAX)
  double x_m = 0;      // its station
  double mhsd_m = 0;   // eq 4.20
};

// MHSD of eq 4.20 at a flotation: at every measured station, S(i) the canoe
// body's immersed section and xxy the depth of the deepest point of any body
// there below the waterline.
// With canoe_only, xxy is the canoe body's own depth (its lift line, 6.5).
HullKeelDraft MhsdOfHullAndKeel(const Flotation& f, double btr,
                                const orc::v1::BeamDepthRules& rules, bool canoe_only = false);

// The canoe section area at x (linear between the measured stations of a
// flotation; 0 outside the immersed waterline).
double CanoeSectionAt(const Flotation& f, double x);
// The depth below the waterline of the deepest point of any body at x.
double DepthAt(const Flotation& f, double x);

}  // namespace orc::lpp
