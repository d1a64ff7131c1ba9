#include "lib/hydro/transom.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/hydro/rules_tables.h"

namespace orc::hydro {
namespace {

// Froude numbers of the grid on which eq 6.56 counts its index, up to here.
constexpr double kGridEndFn = 1.0;

}  // namespace

TransomModel::TransomModel(const TransomGeometry& geometry, double displacement_kg,
                           const orc::v1::HydroTransomRules& rules)
    : present_(geometry.data.present), g_(geometry), rules_(rules) {
  if (!present_) return;
  RulesCheck(rules.fn_grid_step() > 0, "transom.fn_grid_step", "expected > 0");
  RulesCheck(rules.a4_size() >= 1, "transom.a4", "expected the degradation factors of eq 6.58");
  RulesCheck(rules.standard_overhang_lsm1() > 0, "transom.standard_overhang_lsm1", "expected > 0");
  for (int k = 0; k * rules.fn_grid_step() <= kGridEndFn + 1e-9; ++k) {
    fn_.push_back(k * rules.fn_grid_step());
  }

  // 2012: raise the transom by the trim of a forward crew shift, 0.01 L at
  // a time, until it runs dry at Fn 0.35 or the crew has moved 0.15 L.
  const TransomData& t = g_.data;
  const double step = rules.crew_step_lsm1() * g_.lsm1_m;
  const double rise_per_step =
      t.crew_mass_kg * step / (displacement_kg * t.gml_m) * t.lcf_to_transom_m;
  const int steps = int(std::lround(rules.crew_max_lsm1() / rules.crew_step_lsm1()));
  const size_t check = size_t(std::lround(rules.check_fn() / rules.fn_grid_step()));
  for (int n = 0; n <= steps; ++n) {
    crew_shift_m_ = n * step;
    rise_m_ = n * rise_per_step;
    area_ = Areas(rise_m_);
    if (check >= area_.size() || area_[check] <= 0) break;
  }
}

std::vector<double> TransomModel::WaterLevels(double rise_m) const {
  const TransomData& t = g_.data;
  const auto& r = rules_;
  const double vlr = r.vlr_factor() * std::pow(std::cbrt(g_.canoe_volume_m3) / g_.lsm1_m,
                                               r.vlr_exponent());  // eq 6.50
  const double cvlr = std::min(vlr / r.cvlr_divisor(), 1.0);       // eq 6.52
  const double separation =
      r.separation_base() + std::pow(r.separation_vlr() / vlr, r.separation_exponent());  // eq 6.55
  const double standard = r.standard_overhang_lsm1() * g_.lsm1_m;
  // Raising the stern lowers the water on an immersed edge (eq 6.59's
  // min(z_tran, 0)) and lengthens the overhang of an edge above the water.
  const double edge = t.lower_edge_height_m + rise_m;
  const double overhang =
      t.overhang_m +
      t.overhang_per_rise * (std::max(edge, 0.0) - std::max(t.lower_edge_height_m, 0.0));
  // Share of WH_WLend at the real transom; eq 6.59 as WH_WLend frac +
  // WH_std (1 - frac), which is dWH frac + WH_std.
  const double frac = (standard - overhang) / standard;
  std::vector<double> levels;
  int separated_at = -1;  // the grid index i of eq 6.56
  for (size_t k = 0; k < fn_.size(); ++k) {
    const double fn = fn_[k];
    // Eq 6.51 is fitted above Fn 0.2, where it passes zero; below, no wave.
    const double a1 = fn > r.a2_fn() ? r.a1_log() * std::log(fn) + r.a1_offset() : 0.0;
    const double wh_end = std::max(a1, 0.0) * vlr / r.wave_divisor() * g_.lsm1_m * cvlr;  // eq 6.49
    const double a2 = fn > r.a2_fn()
                          ? r.a2_factor() * std::pow(fn - r.a2_fn(), r.a2_exponent()) * separation
                          : 0.0;  // eq 6.54
    if (separated_at < 0 && a2 >= 1) separated_at = int(k);
    double wh_std = -std::numeric_limits<double>::infinity();  // water far below the profile
    if (separated_at >= 0) {
      const size_t j = std::min(size_t(int(k) - separated_at), size_t(r.a4_size() - 1));
      wh_std = wh_end * (r.a3_fn() - fn) / r.a3_divisor() * r.a4(int(j));  // eqs 6.56-6.58
    } else if (a2 > 0) {
      wh_std = wh_end * (1 - 1 / a2);  // eq 6.53
    }
    const double wh_stern = (frac == 1 ? wh_end : wh_end * frac + wh_std * (1 - frac)) -
                            std::min(edge, 0.0);               // eq 6.59
    levels.push_back(wh_stern + t.profile_height_m + rise_m);  // eq 6.62
  }
  return levels;
}

double TransomModel::AreaBelow(double level_m, double rise_m) const {
  const TransomData& t = g_.data;
  if (!std::isfinite(level_m) || level_m <= t.area_height_m.front() + rise_m) return 0;
  return InterpolateLinear(t.area_height_m, t.area_m2, level_m - rise_m);
}

std::vector<double> TransomModel::Areas(double rise_m) const {
  std::vector<double> areas;
  for (double level : WaterLevels(rise_m)) areas.push_back(AreaBelow(level, rise_m));
  return areas;
}

double TransomModel::ImmersedArea(double fn) const {
  if (!present_) return 0;
  return InterpolateLinear(fn_, area_, fn);
}

double TransomModel::Drag(double q_pa, double fn, double rf_hull_n) const {
  const double area = ImmersedArea(fn);
  if (area <= 0 || !(rf_hull_n > 0) || !(q_pa > 0)) return 0;
  const double ams1 = g_.data.ams1_m2;
  const double cd_hull = rf_hull_n / (q_pa * ams1);
  const double cd = rules_.hoerner_factor() * std::pow(area / ams1, rules_.hoerner_exponent()) /
                    std::sqrt(cd_hull);  // eq 6.63, ERRATA reading
  return cd * q_pa * ams1;
}

}  // namespace orc::hydro
