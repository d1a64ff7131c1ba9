#include "lib/aero/sail_set.h"

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"

namespace orc::aero {

SailSetCoefficients CombineSails(std::span<const SailTerm> sails, double reference_area_m2) {
  SailSetSum sum;
  for (const SailTerm& s : sails) sum.Add(s);
  return sum.Result(reference_area_m2);
}

SailSetCoefficients SailSetSum::Result(double reference_area_m2) const {
  SailSetCoefficients set = set_;
  set.fcdj = set.cd0_max > 0 ? jib_drag_ / set.cd0_max : 0;
  set.zce_m = weight_ > 0 ? moment_ / weight_ : (count_ == 0 ? 0 : heights_ / double(count_));
  set.cl_max /= reference_area_m2;
  set.cd0_max /= reference_area_m2;
  set.kpp_cl2 /= reference_area_m2;
  return set;
}

double TwistFactor(double flat, double fractionality, double overlap,
                   const orc::v1::AeroTwistRules& r) {
  const double eased = 1 - flat;
  const double lowering =
      r.flat_coefficient() * eased + r.fractionality_coefficient() * eased * (1 - fractionality);
  const double overlap_term =
      std::clamp(1 - (overlap - r.overlap_reference()) / r.overlap_span(), 0.0, 1.0);
  return std::max(0.0, 1 - lowering * overlap_term);  // eq 5.40
}

SailSetTotals TotalCoefficients(const SailSetCoefficients& set, double flat, double heff_m,
                                double reference_area_m2, double fcdmult) {
  SailSetTotals t;
  t.cl = flat * set.cl_max;  // eq 5.48
  const double cl2 = set.cl_max * set.cl_max;
  // CE CL_max^2 of eq 5.46 as a product: without lift there is no induced
  // drag, whatever heff.
  const double induced = cl2 > 0 ? cl2 * reference_area_m2 / (units::kPi * heff_m * heff_m) : 0;
  t.efficiency = cl2 > 0 ? set.Kpp() + reference_area_m2 / (units::kPi * heff_m * heff_m) : 0;
  t.cd = set.cd0_max * (flat * fcdmult * set.fcdj + (1 - set.fcdj)) +
         (set.kpp_cl2 + induced) * flat * flat * fcdmult;  // eq 5.47
  return t;
}

}  // namespace orc::aero
