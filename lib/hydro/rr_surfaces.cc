#include "lib/hydro/rr_surfaces.h"

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"
#include "lib/hydro/rules_tables.h"

namespace orc::hydro {

RrSurfaces::RrSurfaces(const orc::v1::HydroRrSurfaces& rules)
    : scale_(rules.value_to_rr_per_weight()) {
  const size_t nl = size_t(rules.lvr_size()), nb = size_t(rules.btr_size());
  RulesCheck(nl >= 2 && nb >= 2, "rr_surfaces", "expected at least two LVR rows and BTR columns");
  RulesCheck(rules.surfaces_size() >= 2, "rr_surfaces.surfaces", "expected at least two surfaces");
  RulesCheck(scale_ > 0, "rr_surfaces.value_to_rr_per_weight", "expected a positive scale");
  for (int i = 1; i < rules.lvr_size(); ++i) {
    RulesCheck(rules.lvr(i) > rules.lvr(i - 1), "rr_surfaces.lvr", "not strictly increasing");
  }
  for (int j = 1; j < rules.btr_size(); ++j) {
    RulesCheck(rules.btr(j) > rules.btr(j - 1), "rr_surfaces.btr", "not strictly increasing");
  }
  const std::vector<double> lvr(rules.lvr().begin(), rules.lvr().end());
  const std::vector<double> btr(rules.btr().begin(), rules.btr().end());
  for (int k = 0; k < rules.surfaces_size(); ++k) {
    const auto& s = rules.surfaces(k);
    const std::string field = "rr_surfaces.surfaces[" + std::to_string(k) + "]";
    RulesCheck(size_t(s.rr_size()) == nl * nb, field + ".rr",
               std::to_string(s.rr_size()) + " values — expected " + std::to_string(nl * nb) +
                   " (LVR rows x BTR columns)");
    RulesCheck(k == 0 || s.fn() > fn_.back(), field + ".fn", "Froude numbers not increasing");
    for (double v : s.rr()) RulesCheck(std::isfinite(v) && v >= 0, field + ".rr", "negative value");
    fn_.push_back(s.fn());
    surfaces_.emplace_back(lvr, btr, std::vector<double>(s.rr().begin(), s.rr().end()));
  }
}

double RrSurfaces::RrPerWeight(size_t k, double lvr, double btr) const {
  return scale_ * surfaces_[k](lvr, btr);
}

CompositeLength::CompositeLength(const orc::v1::HydroCompositeLength& rules)
    : w1_(RulesTable(rules.fn(), rules.rrlsm1(), "composite_length.rrlsm1")),
      w4_(RulesTable(rules.fn(), rules.rrlsm4(), "composite_length.rrlsm4")),
      w6_(RulesTable(rules.fn(), rules.rrlsm6(), "composite_length.rrlsm6")) {}

double CompositeLength::Length(double fn, double rrlsm1_m, double rrlsm4_m, double rrlsm6_m) const {
  return w1_(fn) * rrlsm1_m + w4_(fn) * rrlsm4_m + w6_(fn) * rrlsm6_m;
}

RrCurve::RrCurve(const RrSurfaces& surfaces, const CompositeLength& length, double rrlsm1_m,
                 double rrlsm4_m, double rrlsm6_m, double volume_m3, double btr,
                 double length_factor) {
  const double cube_root = std::cbrt(volume_m3);
  std::vector<double> speed, rr;
  for (size_t k = 0; k < surfaces.fn().size(); ++k) {
    const double fn = surfaces.fn()[k];
    const double l = length_factor * length.Length(fn, rrlsm1_m, rrlsm4_m, rrlsm6_m);
    const double v = fn * std::sqrt(units::kGravity * l);  // eq 6.36
    // A mixture shortening faster than Fn grows would fold the curve back;
    // Table 6.1 never does, but such a point is dropped rather than trusted.
    if (!speed.empty() && v <= speed.back()) continue;
    speed.push_back(v);
    rr.push_back(surfaces.RrPerWeight(k, l / cube_root, btr));
  }
  v0_ = speed[0];
  r0_ = rr[0];
  // Power law below the grid through the first two points, its exponent
  // kept within [2, 8] (between dynamic-head and wave-making growth).
  exponent_ =
      (rr[0] > 0 && rr[1] > 0) ? std::log(rr[1] / rr[0]) / std::log(speed[1] / speed[0]) : 2;
  exponent_ = std::clamp(exponent_, 2.0, 8.0);
  spline_ = CubicSpline(std::move(speed), std::move(rr));
}

double RrCurve::RrPerWeight(double speed_ms) const {
  if (speed_ms >= v0_) return std::max(spline_(speed_ms), 0.0);
  if (speed_ms <= 0) return 0;
  return r0_ * std::pow(speed_ms / v0_, exponent_);
}

}  // namespace orc::hydro
