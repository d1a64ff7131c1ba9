#pragma once

#include <cmath>
#include <cstddef>
#include <span>

#include "proto/rules_aero.pb.h"

namespace orc::aero {

// One sail's part in the sail set at an AWA (5.4.1).
struct SailTerm {
  double cl = 0;         // CL_max_i
  double cd = 0;         // CD0_max_i
  double kp = 0;         // KPP_i
  double weight_m2 = 0;  // bk_i A_i: blanketing times the current area
  double height_m = 0;   // Z_ce_i above the base of I
  bool jib = false;      // counts in f_cdj (eq 5.47)
};

// The collective coefficients, normalised by the reference area.
struct SailSetCoefficients {
  double cl_max = 0;   // eq 5.36
  double cd0_max = 0;  // eq 5.37
  // KPP CL_max^2 (eq 5.41 times CL_max^2), kept as the product so that a
  // sail set without lift has no 0/0.
  double kpp_cl2 = 0;
  double zce_m = 0;  // eq 5.39, flat = 1
  double fcdj = 0;   // the jib's part of the parasitic drag (eq 5.47)
  double Kpp() const { return cl_max != 0 ? kpp_cl2 / (cl_max * cl_max) : 0; }
};

// Eqs 5.36-5.39, 5.41 and f_cdj. Eq 5.39 divides the height moments by
// A_ref |(CL_max, CD0_max)|, the magnitude of the summed force, while it
// weights each height by the magnitude of that sail's force; the two differ
// when the sails' forces are not parallel, and the printed quotient can then
// lie above every sail. It is read as the weighted mean it stands for, the
// sum of the weights in the denominator (equal to the printed one when the
// forces are parallel). With no weight at all, the mean of the heights.
SailSetCoefficients CombineSails(std::span<const SailTerm> sails, double reference_area_m2);

// The sums of CombineSails taken one sail at a time, for the model's inner
// loop (no array of terms to fill): Add each sail in turn, then Result is
// CombineSails of the sails added, to the bit.
class SailSetSum {
 public:
  void Add(const SailTerm& s) {
    set_.cl_max += s.cl * s.weight_m2;                      // eq 5.36
    set_.cd0_max += s.cd * s.weight_m2;                     // eq 5.37
    set_.kpp_cl2 += s.kp * s.cl * s.cl * s.weight_m2;       // eq 5.41
    const double w = std::hypot(s.cl, s.cd) * s.weight_m2;  // eq 5.39
    moment_ += s.height_m * w;
    weight_ += w;
    heights_ += s.height_m;
    if (s.jib) jib_drag_ += s.cd * s.weight_m2;
    ++count_;
  }
  SailSetCoefficients Result(double reference_area_m2) const;

 private:
  SailSetCoefficients set_;
  double moment_ = 0, weight_ = 0, heights_ = 0, jib_drag_ = 0;
  size_t count_ = 0;
};

// Eq 5.40: Z_CE / Z_CE(flat = 1). The overlap bracket 1 - (overlap - 0.9) /
// 0.6 is held within [0, 1]: the text calibrates it between a jib without
// overlap (0.9) and a 150 % genoa, and beyond those it would raise the
// centre of effort as the sails flatten, or lower it below the no-overlap
// rig's. Never below 0.
double TwistFactor(double flat, double fractionality, double overlap,
                   const orc::v1::AeroTwistRules& rules);

// The sail-set coefficients at a flat (eqs 5.46-5.48).
struct SailSetTotals {
  double cl = 0;          // eq 5.48
  double cd = 0;          // eq 5.47
  double efficiency = 0;  // CE of eq 5.46 (0 without lift)
};

// heff_m: the effective rig height; fcdmult: f_cdmult at flat.
SailSetTotals TotalCoefficients(const SailSetCoefficients& set, double flat, double heff_m,
                                double reference_area_m2, double fcdmult);

}  // namespace orc::aero
