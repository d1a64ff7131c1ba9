#include "lib/hydro/friction.h"

#include <algorithm>
#include <cmath>

namespace orc::hydro {

double Polynomial(const google::protobuf::RepeatedField<double>& coefficients, double x) {
  double sum = 0;
  for (int k = coefficients.size() - 1; k >= 0; --k) sum = sum * x + coefficients[k];
  return sum;
}

double CanoeFrictionCoefficient(double reynolds, const orc::v1::HydroViscousRules& rules) {
  const double d = std::log10(std::max(reynolds, kMinReynolds)) - rules.hughes_offset();
  return rules.hughes_numerator() / (d * d);
}

double AppendageFrictionCoefficient(double reynolds,
                                    const orc::v1::HydroAppendageViscousRules& rules) {
  return Polynomial(rules.cf0_log_coefficients(), std::log10(std::max(reynolds, kMinReynolds)));
}

double FinFormFactor(double thickness_chord, const orc::v1::HydroAppendageViscousRules& rules) {
  return Polynomial(rules.form_factor_tc_coefficients(),
                    std::clamp(thickness_chord, 0.0, rules.tc_max()));
}

double BulbFormFactor(double thickness_chord, const orc::v1::HydroAppendageViscousRules& rules) {
  return Polynomial(rules.bulb_form_factor_tc_coefficients(),
                    std::clamp(thickness_chord, 0.0, rules.bulb_tc_max()));
}

double LiftDragIncrement(double cl, const orc::v1::HydroAppendageViscousRules& rules) {
  const double c = std::min(std::fabs(cl), rules.lift_drag_cl_cap());
  return rules.lift_drag_linear() * c + rules.lift_drag_quadratic() * c * c;
}

double TrimTabReduction(double side_force_n, double q_pa, double keel_area_m2,
                        const orc::v1::HydroAppendageViscousRules& rules) {
  if (!(q_pa > 0 && keel_area_m2 > 0)) return 0;
  const double cl = rules.trim_tab_side_force() * std::fabs(side_force_n) / (q_pa * keel_area_m2);
  const double cd = Polynomial(rules.trim_tab_cd_coefficients(), cl);            // eq 6.14
  return rules.trim_tab_reduction() * (cd - rules.trim_tab_cd_coefficients(0));  // eq 6.15
}

double CentreboardArea(const CentreboardData& board,
                       const orc::v1::HydroAppendageViscousRules& rules) {
  if (board.cbtc_m > 0 || board.cbmc_m > 0 || board.cbrc_m > 0) {
    return 2 * board.ecm_m * (board.cbtc_m + 2 * board.cbmc_m + board.cbrc_m) / 4;  // eq 6.11
  }
  return 2 * rules.centreboard_no_chord() * board.ecm_m * board.ecm_m;  // eq 6.12
}

}  // namespace orc::hydro
