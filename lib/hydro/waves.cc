#include "lib/hydro/waves.h"

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"
#include "lib/hydro/rules_tables.h"

namespace orc::hydro {

WavesModel::WavesModel(const orc::v1::HydroWavesRules& rules, double water_density_kgm3)
    : rules_(rules), rho_(water_density_kgm3) {
  RulesCheck(rules.baselines_size() >= 1, "waves.baselines", "expected at least one baseline");
  for (int i = 0; i < rules.baselines_size(); ++i) {
    const auto& b = rules.baselines(i);
    const std::string field = "waves.baselines[" + std::to_string(i) + "]";
    RulesCheck(i == 0 || b.length_ft() > lengths_ft_.back(), field + ".length_ft",
               "expected increasing lengths");
    lengths_ft_.push_back(b.length_ft());
    baselines_.push_back(RulesTable(b.tws_kt(), b.energy(), field + ".energy"));
  }
  RulesCheck(rules.length_reference_ft() > 0, "waves.length_reference_ft", "expected > 0");
  RulesCheck(rules.lb_divisor() != 0, "waves.lb_divisor", "expected a non-zero divisor");
}

double WavesModel::WaveEnergy(double tws_kt, double length_ft) const {
  if (baselines_.size() == 1 || length_ft <= lengths_ft_.front()) return baselines_.front()(tws_kt);
  if (length_ft >= lengths_ft_.back()) return baselines_.back()(tws_kt);
  const size_t i = FindSegment(lengths_ft_, length_ft);
  const double t = (length_ft - lengths_ft_[i]) / (lengths_ft_[i + 1] - lengths_ft_[i]);
  return (1 - t) * baselines_[i](tws_kt) + t * baselines_[i + 1](tws_kt);
}

double WavesModel::AddedResistance(const WavesInputs& in) const {
  const auto& r = rules_;
  // Eq 6.73; abeam and abaft it (where the cosine turns negative) none.
  if (std::fabs(std::remainder(in.twa_rad, 2 * units::kPi)) >= units::kPi / 2 ||
      !(in.length_m > 0)) {
    return 0;
  }
  const double heading = std::cos(in.twa_rad) / std::cos(r.heading_reference_rad());
  const double length_ft = units::MetresToFeet(in.length_m);
  const double fn = in.speed_ms / std::sqrt(units::kGravity * in.length_m);
  const double gyr = std::clamp(in.gyradius, r.gyr_min(), r.gyr_max());  // Table 6.3 range
  const double lb = std::clamp(in.length_m / in.beam_m, r.lb_min(), r.lb_max());
  const double terms = r.base() + r.fn_coefficient() * (fn - r.fn_base()) +  // eq 6.68
                       r.gyr_coefficient() * (gyr - r.gyr_base()) +          // eq 6.69
                       (std::pow(r.lb_base(), -lb) - std::pow(r.lb_base(), -r.lb_reference())) /
                           r.lb_divisor() +                          // eq 6.70
                       r.bt_coefficient() * (in.btr - r.bt_base());  // eq 6.71
  // Eq 6.72 with L in feet (the 30 ft base boat of the IMS series), log10.
  const double f_length =
      std::max(r.length_log() * std::log10(length_ft / r.length_reference_ft()) + 1, 0.0);
  const double raw = r.sea_factor() * 2 * rho_ * units::kGravity * in.length_m *
                     WaveEnergy(in.tws_kt, length_ft) * r.direction_factor() * heading * f_length *
                     terms;  // eq 6.66
  return std::max(raw, 0.0);
}

}  // namespace orc::hydro
