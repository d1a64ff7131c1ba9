#include "lib/hydro/induced.h"

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"
#include "lib/hydro/rules_tables.h"

namespace orc::hydro {
namespace {

const orc::v1::HydroInducedConfiguration& ConfigurationRules(
    const orc::v1::HydroInducedRules& rules, InducedConfiguration c) {
  switch (c) {
    case InducedConfiguration::kConventional: return rules.conventional();
    case InducedConfiguration::kCantingKeel: return rules.canting_keel();
    case InducedConfiguration::kCantingKeelCanard: return rules.canting_keel_canard();
    case InducedConfiguration::kCantingKeelTwinDaggerboards:
      return rules.canting_keel_twin_daggerboards();
  }
  return rules.conventional();
}

Table2D EfficiencyTable(const orc::v1::HydroInducedRules& r) {
  RulesCheck(r.efficiency_btr_size() >= 1 && r.efficiency_lvr_size() >= 1 &&
                 r.efficiency_size() == r.efficiency_btr_size() * r.efficiency_lvr_size(),
             "induced.efficiency", "expected one value per BTR x LVR point");
  for (int i = 1; i < r.efficiency_btr_size(); ++i) {
    RulesCheck(r.efficiency_btr(i) > r.efficiency_btr(i - 1), "induced.efficiency_btr",
               "not strictly increasing");
  }
  for (int j = 1; j < r.efficiency_lvr_size(); ++j) {
    RulesCheck(r.efficiency_lvr(j) > r.efficiency_lvr(j - 1), "induced.efficiency_lvr",
               "not strictly increasing");
  }
  return Table2D({r.efficiency_btr().begin(), r.efficiency_btr().end()},
                 {r.efficiency_lvr().begin(), r.efficiency_lvr().end()},
                 {r.efficiency().begin(), r.efficiency().end()});
}

// Induced drag of one lifting component (eq 6.37). draft_m is the span
// with its image: the hull and the free surface mirror a keel of draft T,
// so that it sheds the vortex wake of a wing of span 2 T carrying twice its
// force, F^2 / (pi q (sqrt(2) T)^2). The lift slopes here use the same
// mirrored aspect ratio 2 T^2 / A, and eq 3.14's Teff = 1.31 Tmax is sqrt(2)
// times the 0.92 of eq 4.20; eq 6.37 as printed, with T alone, gives a
// beat 3-11 deg wider than ORC's published ones (docs/fidelity.md).
double ComponentDrag(double force_n, double q_pa, double draft_m) {
  if (force_n == 0) return 0;
  return force_n * force_n / (units::kPi * q_pa * draft_m * draft_m);
}

}  // namespace

InducedModel::InducedModel(const orc::v1::HydroInducedRules& rules, double water_density_kgm3,
                           InducedConfiguration configuration, bool hull_lift,
                           const CanardData& canard)
    : rules_(rules),
      config_(ConfigurationRules(rules, configuration)),
      rho_(water_density_kgm3),
      hull_lift_(hull_lift),
      canard_(canard),
      hdyn_(RulesTable(rules.hdyn_fn(), rules.hdyn_factor(), "induced.hdyn_factor")),
      multiplier_(RulesTable(rules.multiplier_heel_rad(), rules.multiplier(), "induced.multiplier",
                             Interpolation::kMonotoneCubic)),
      efficiency_(EfficiencyTable(rules)) {
  RulesCheck(rules.rudder_full_heel_rad() > 0, "induced.rudder_full_heel_rad", "expected > 0");
  RulesCheck(rules.root_wave_lsm1() > 0, "induced.root_wave_lsm1", "expected > 0");
  RulesCheck(rules.multiplier_ratio_off() > rules.multiplier_ratio_full(),
             "induced.multiplier_ratio_off", "expected above multiplier_ratio_full");
  RulesCheck(rules.funsteady_divisor() > 0, "induced.funsteady_divisor", "expected > 0");
  RulesCheck(rules.foil_teff_tmax() > 0, "induced.foil_teff_tmax", "expected > 0");
  RulesCheck(rules.image_draft_factor() > 0, "induced.image_draft_factor", "expected > 0");
}

double InducedModel::RudderAreaFactor(double heel_rad) const {
  const double x = std::clamp(std::fabs(heel_rad) / rules_.rudder_full_heel_rad(), 0.0, 1.0);
  return rules_.rudder_area_max() * std::sin(0.5 * units::kPi * x);
}

double InducedModel::LiftSlope(double aspect_ratio) const {
  if (!(aspect_ratio > 0)) return 0;
  return rules_.lift_slope_2d() * aspect_ratio / (2 + std::sqrt(aspect_ratio * aspect_ratio + 4));
}

double InducedModel::WaveEnergy(double tws_kt) const {
  const double tws = std::max(tws_kt, 0.0);
  return tws * (1 - rules_.energy_dimple() *
                        std::pow(rules_.energy_base(),
                                 rules_.energy_exponent() * std::pow(tws, rules_.energy_power())));
}

std::optional<std::array<double, 2>> InducedModel::RootDistances(const InducedInputs& in) const {
  if (config_.wave_trough() == 0) return std::nullopt;
  const double hdyn = rules_.hdyn_coefficient() * in.lsm1_m * hdyn_(in.fn) *
                      std::exp(rules_.hdyn_lvr_exponent() * in.lvr);  // eq 6.45
  const double hw = rules_.wave_height_factor() * std::max(in.tws_kt, 0.0) *
                    std::sqrt(2 * WaveEnergy(in.tws_kt) / (rho_ * units::kGravity));  // eq 6.46
  return std::array<double, 2>{in.keel_root_depth_m + hdyn - 0.5 * hw,
                               in.keel_root_depth_m + hdyn + 0.5 * hw};  // eqs 6.44, 6.43
}

double InducedModel::KeelRootFactor(const InducedInputs& in) const {
  const std::optional<std::array<double, 2>> dist = RootDistances(in);
  if (!dist) return 1;  // twin daggerboards: no reduction
  const double span = rules_.root_wave_lsm1() * in.lsm1_m;
  auto beff = [&](double d) {  // eqs 6.40-6.42
    const double tratio = std::clamp(2 * d / span, 0.0, rules_.tratio_max());
    return rules_.beff_base() + (1 - rules_.beff_base()) * std::sin(units::kPi * tratio);
  };
  const double average = 0.5 * (beff((*dist)[0]) + beff((*dist)[1]));  // eq 6.39
  // The configuration keeps this share of the loss: 1 (conventional), 0.5
  // (single canard: beff + 0.5 (1 - beff)).
  return 1 - config_.wave_trough() * (1 - average);
}

double InducedModel::Funsteady(double tws_kt, double canoe_volume_m3) const {
  if (!config_.funsteady()) return 1;  // conventional yachts: 1.0 (table of 6.5)
  const double x =
      (tws_kt - rules_.funsteady_tws_kt()) / (canoe_volume_m3 + rules_.funsteady_volume_m3());
  return std::max(1 - x * x / rules_.funsteady_divisor(), rules_.funsteady_min());  // eq 6.48
}

double InducedModel::Multiplier(double heel_rad, double drive_side_ratio) const {
  const double full = rules_.multiplier_ratio_full(), off = rules_.multiplier_ratio_off();
  double active = 0;
  if (drive_side_ratio <= full) {
    active = 1;
  } else if (drive_side_ratio < off) {
    active = 0.5 * (1 + std::cos(units::kPi * (drive_side_ratio - full) / (off - full)));
  }
  return 1 + active * (multiplier_(std::fabs(heel_rad)) - 1);
}

InducedResult InducedModel::Compute(const InducedInputs& in) const {
  InducedResult r;
  r.rudder_area_factor = RudderAreaFactor(in.heel_rad);
  r.appendage_lift_area_m2 = in.fixed_lift_area_m2 + r.rudder_area_factor * in.rudder_lift_area_m2;

  // Span of the appendages: MHSD at this heel, or a deeper canard (eq 6.38),
  // capped for canting keels at 19 % of the length (table of 6.5).
  double draft = in.effective_draft_m;
  if (canard_.span_m > 0) {
    draft = std::max(
        draft, in.canard_root_depth_m + canard_.span_m * std::cos(canard_.angle_rad - in.heel_rad));
  }
  if (config_.mhsd_cutoff_lsm1() > 0)
    draft = std::min(draft, config_.mhsd_cutoff_lsm1() * in.lsm1_m);

  // Lift-area lines (6.5): slope times area for the hull and the appendages.
  double hull_cla = 0;
  if (hull_lift_ && in.canoe_lateral_area_m2 > 0) {
    const double ar =
        2 * in.canoe_effective_draft_m * in.canoe_effective_draft_m / in.canoe_lateral_area_m2;
    hull_cla = LiftSlope(ar) * in.canoe_lateral_area_m2;
  }
  double appendage_cla = 0;
  if (r.appendage_lift_area_m2 > 0) {
    const double ar = 2 * draft * draft / r.appendage_lift_area_m2;
    appendage_cla = efficiency_(in.btr, in.lvr) * LiftSlope(ar) * r.appendage_lift_area_m2;
  }
  const double yaw = config_.hull_asymmetry() ? in.hull_yaw_asymmetry_rad : 0;
  const double tcla = in.side_force_n / in.q_pa;  // required total lift area
  if (hull_cla + appendage_cla > 0) {
    r.leeway_rad = (tcla - hull_cla * yaw) / (hull_cla + appendage_cla);
    r.hull_force_n = in.q_pa * hull_cla * (r.leeway_rad + yaw);
    r.appendage_force_n = in.side_force_n - r.hull_force_n;
  } else {
    r.appendage_force_n = in.side_force_n;
  }

  r.root_factor = KeelRootFactor(in);
  r.funsteady = Funsteady(in.tws_kt, in.canoe_volume_m3);
  r.effective_draft_m = rules_.image_draft_factor() * draft * r.root_factor * r.funsteady;
  if (in.foils) {
    // Eq 3.14: hull and appendages together on 1.31 Tmax.
    r.drag_n = ComponentDrag(in.side_force_n, in.q_pa, rules_.foil_teff_tmax() * in.max_draft_m);
    return r;
  }
  r.hull_drag_n = hull_cla > 0
                      ? ComponentDrag(r.hull_force_n, in.q_pa,
                                      rules_.image_draft_factor() * in.canoe_effective_draft_m)
                      : 0;
  r.appendage_drag_n = ComponentDrag(r.appendage_force_n, in.q_pa, r.effective_draft_m);
  r.multiplier = Multiplier(in.heel_rad, in.drive_side_ratio);
  r.drag_n = r.multiplier * (r.hull_drag_n + r.appendage_drag_n);
  return r;
}

}  // namespace orc::hydro
