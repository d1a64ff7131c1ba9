#include "lib/rating/dynamic_allowance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lib/core/error.h"
#include "lib/core/units.h"

namespace orc::rating {
namespace {

double Ratio(const orc::v1::DynamicAllowanceRules& rules, const std::string& name,
             const DaMeasures& m) {
  const double vol_sa = std::pow(m.volume_m3, rules.sail_area_volume_exponent());
  const double vol_l = std::pow(m.volume_m3, rules.length_volume_exponent());
  if (name == "btgsa/vol") return m.main_foretriangle_area_m2 / vol_sa;
  if (name == "runsa/vol") return m.running_sail_area_m2 / vol_sa;
  if (name == "btgsa/ws") return m.beating_sail_area_m2 / m.wetted_surface_m2;
  if (name == "runsa/ws") return m.running_sail_area_m2 / m.wetted_surface_m2;
  if (name == "L/vol") return m.imsl_m / vol_l;
  throw InternalError("unchecked rules: DA ratio " + name);
}

}  // namespace

std::vector<orc::v1::DaRatioCredit> DaCredits(const orc::v1::DynamicAllowanceRules& rules,
                                              const DaMeasures& m) {
  Check(m.imsl_m > 0 && m.volume_m3 > 0 && m.wetted_surface_m2 > 0, "DA measures must be positive");
  std::vector<orc::v1::DaRatioCredit> out;
  for (const auto& r : rules.ratios()) {
    orc::v1::DaRatioCredit c;
    c.set_name(r.name());
    c.set_ratio(Ratio(rules, r.name(), m));
    c.set_racer_line(r.racer_slope() * m.imsl_m + r.racer_intercept());
    c.set_cruiser_line(r.cruiser_slope() * m.imsl_m + r.cruiser_intercept());
    const double span = c.racer_line() - c.cruiser_line();
    // eq 3.20; lines crossed at this L would make the credit meaningless: none.
    const double credit =
        span > 0 ? r.max_credit_percent() * (c.racer_line() - c.ratio()) / span : 0;
    c.set_credit_percent(std::clamp(credit, 0.0, r.max_credit_percent()));
    out.push_back(c);
  }
  return out;
}

DaCreditField::DaCreditField(const orc::v1::DynamicAllowanceRules& rules,
                             const std::vector<orc::v1::DaRatioCredit>& credits)
    : rules_(rules), credits_(credits) {}

double DaCreditField::Credit(const char* name) const {
  for (const auto& c : credits_) {
    if (c.name() == name) return c.credit_percent();
  }
  throw InternalError(std::string("no DA credit ") + name);
}

double DaCreditField::Blend(double wetted, double volume, double tws_kt) const {
  const double lo = rules_.blend_lower_tws_kt(), hi = rules_.blend_upper_tws_kt();
  const double zero = rules_.blend_volume_zero_tws_kt();
  const double tws = std::clamp(tws_kt, lo, hi);  // the formula's 6..20 kt (stand-in)
  return wetted * (hi - tws) / (hi - lo) + volume * (tws - zero) / (hi - zero);
}

// eq 3.21
double DaCreditField::Beating(double tws_kt) const {
  return Blend(Credit("btgsa/ws"), Credit("btgsa/vol"), tws_kt);
}

// eq 3.22, read as a sum like eq 3.21 (ERRATA: the product is a slip).
double DaCreditField::Running(double tws_kt) const {
  return Blend(Credit("runsa/ws"), Credit("runsa/vol"), tws_kt);
}

double DaCreditField::At(double tws_kt, double twa_rad, double beat_twa_rad,
                         double run_twa_rad) const {
  const double beat_zero = units::Radians(rules_.beating_zero_twa_deg());
  const double run_zero = units::Radians(rules_.running_zero_twa_deg());
  // Full at the optimum, linear to zero at the fade angle.
  const double beating =
      twa_rad <= beat_twa_rad ? 1
      : beat_zero > beat_twa_rad
          ? std::clamp((beat_zero - twa_rad) / (beat_zero - beat_twa_rad), 0.0, 1.0)
          : 0;
  const double running = twa_rad >= run_twa_rad ? 1
                         : run_twa_rad > run_zero
                             ? std::clamp((twa_rad - run_zero) / (run_twa_rad - run_zero), 0.0, 1.0)
                             : 0;
  return beating * Beating(tws_kt) + running * Running(tws_kt) + Credit("L/vol");
}

}  // namespace orc::rating
