#include "lib/vpp/yacht_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lib/aero/depowering.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::vpp {

YachtModel::YachtModel(const YachtParts& parts, const orc::v1::VppRules& rules,
                       const std::string& name)
    : parts_(parts), name_(name) {
  Check(parts.aero && parts.hydro && parts.righting, "YachtModel: a part is missing");
  const aero::TrimLimits lim = parts.aero->Limits(parts.flat8);
  controls_ = {{"flat", lim.flat_min, lim.flat_max, lim.flat_max, 1e-6, lim.flat_min, {}},
               {"reef", lim.reef_min, lim.reef_max, lim.reef_max, 1e-6, lim.reef_min, {}},
               {"crew", std::min(rules.crew_leeward(), 1.0), 1.0, 1.0, 1e-6, 1.0, {}, true}};
  // RED = 1 (5.1.3): the jib has reached its minimum and the mainsail starts
  // to shrink with it; the forces kink there.
  if (parts.aero->configuration().depowering == aero::Depowering::kJibRed && lim.reef_min < 1 &&
      lim.reef_max > 1) {
    controls_[kReef].breakpoints = {1.0};
  }
  const hydro::HydroParameters& p = parts.hydro->parameters();
  // Full foiling (3.5.3) the CL is fixed by eq 3.19: no control.
  if (!p.foils.empty() && !p.full_foiling) {
    controls_.push_back({"foil_cl",
                         0.0,
                         parts.foil_cl_max,
                         0.5 * parts.foil_cl_max,
                         1e-6,
                         std::numeric_limits<double>::quiet_NaN(),
                         {}});
  }

  weight_n_ = p.displacement_kg * units::kGravity;
  const aero::AeroConfiguration& config = parts.aero->configuration();
  force_per_q_m2_ = config.reference_area_m2;
  double area = 0, moment = 0;
  for (const aero::Sail& sail : config.sails) {
    area += sail.area_m2;
    moment += sail.area_m2 * (sail.datum_m + sail.ce_height_m);
  }
  force_arm_m_ = config.rig.hbi_m + (area > 0 ? moment / area : 0.0);
  max_heel_rad_ = std::min(units::Radians(rules.max_heel_deg()), p.heel_rad.back());
  if (!(max_heel_rad_ > 0)) max_heel_rad_ = units::Radians(rules.max_heel_deg());
  max_heel_rad_ = std::min(max_heel_rad_, units::Radians(89));
  max_leeway_rad_ = units::Radians(rules.max_leeway_deg());
  // Well above any displacement or planing yacht's speed: Fn 3 on LSM1.
  max_speed_ms_ = 3 * std::sqrt(units::kGravity * p.conditions.front().lsm1_m);
  heel_onset_rad_ = units::Radians(rules.spinnaker_heel_onset_deg());
  heel_drag_per_deg2_ = rules.spinnaker_heel_drag_per_deg2();
  flying_windage_factor_ = rules.flying_hull_windage_factor();
  if (!(flying_windage_factor_ >= 0)) {
    throw InputError("rules data: vpp.flying_hull_windage_factor: " +
                     FormatNumber(flying_windage_factor_) + " — expected zero or more (3.5.3)");
  }
  if (!(weight_n_ > 0 && force_per_q_m2_ > 0 && force_arm_m_ > 0 && max_speed_ms_ > 0)) {
    throw InputError(
        name + ": displacement, LSM1 or righting moment not positive — expected a floating yacht");
  }
}

YachtModel::State YachtModel::Compute(const solver::Wind& wind, const solver::Motion& motion,
                                      std::span<const double> u) const {
  State s;
  const double heel = std::clamp(motion.heel_rad, 0.0, max_heel_rad_);
  aero::AeroState a;
  a.tws_ms = wind.tws_ms;
  a.twa_rad = wind.twa_rad;
  a.speed_ms = motion.speed_ms;
  a.heel_rad = heel;
  a.flat = u[kFlat];
  a.reef = u[kReef];
  s.aero = parts_.aero->Evaluate(a);
  // Flying (3.5.3, decided by eq 3.19 at this speed and heel alone), the
  // hull has emerged: its windage grows (vpp.flying_hull_windage_factor).
  const hydro::HydroParameters& hp = parts_.hydro->parameters();
  if (hp.full_foiling && flying_windage_factor_ > 0 &&
      parts_.hydro->FlyingCl(motion.speed_ms, heel) <= parts_.foil_cl_max) {
    const aero::WindageForces& hull = s.aero.windage[size_t(aero::WindageKind::kHull)];
    s.flying_windage_n = flying_windage_factor_ * hull.thrust_n;
    s.aero.thrust_n += s.flying_windage_n;
    s.aero.heeling_force_n += flying_windage_factor_ * hull.heeling_force_n;
    s.aero.heeling_moment_nm += flying_windage_factor_ * hull.heeling_moment_nm;
  }

  hydro::HydroState h;
  h.speed_ms = motion.speed_ms;
  h.heel_rad = heel;
  h.side_force_n = s.aero.heeling_force_n;  // eq 3.7 with the rigging (5.54, ERRATA)
  h.drive_force_n = s.aero.thrust_n;
  h.tws_ms = wind.tws_ms;
  h.twa_rad = wind.twa_rad;
  h.upwind = parts_.upwind;
  h.foil_cl = u.size() > kFoilCl ? u[kFoilCl] : 0.0;
  s.hydro = parts_.hydro->Evaluate(h);

  if (parts_.heel_limit && heel > heel_onset_rad_) {
    const double excess_deg = units::Degrees(heel - heel_onset_rad_);
    s.heel_limit_n = heel_drag_per_deg2_ * weight_n_ * excess_deg * excess_deg;  // 5.2.3
  }
  s.drag_n = s.hydro.total_n + s.heel_limit_n;
  s.heeling_moment_nm = s.aero.heeling_moment_nm + parts_.rm4_m * s.aero.heeling_force_n;  // eq 3.5
  // Flying (3.5.3), the hull's stability is gone: the foils' roll moment
  // alone holds the boat, and the solver de-powers to match it. Semi-foiling
  // (3.5.2) the hull's is that of the volume it floats at (eq 3.17).
  s.righting_moment_nm = s.hydro.foil_roll_moment_nm;
  if (!s.hydro.flying) {
    s.righting_moment_nm += parts_.righting->Total(heel, motion.speed_ms, u[kCrew],
                                                   s.hydro.buoyancy_fraction);  // eq 3.8
  }
  s.residuals = {s.aero.thrust_n - s.drag_n, s.heeling_moment_nm - s.righting_moment_nm};
  return s;
}

double YachtModel::ForceScale(const solver::Wind& wind) const {
  const double tws = std::max(wind.tws_ms, 1.0);
  return 0.5 * parts_.aero->constants().air_density_kgm3 * tws * tws * force_per_q_m2_;
}

solver::Residuals YachtModel::Evaluate(const solver::Wind& wind, const solver::Motion& motion,
                                       std::span<const double> controls) const {
  return Compute(wind, motion, controls).residuals;
}

bool YachtModel::ControlDerivative(const solver::Wind&, const solver::Motion& motion,
                                   std::span<const double> u, size_t control,
                                   solver::Residuals* d) const {
  if (control != kCrew || u.size() > kFoilCl || parts_.hydro->parameters().full_foiling)
    return false;
  const double heel = std::clamp(motion.heel_rad, 0.0, max_heel_rad_);
  *d = {0.0, -parts_.righting->Crew(heel, 1.0)};
  return true;
}

bool YachtModel::InRegime(const solver::Wind& wind, const solver::Motion& motion,
                          std::span<const double> controls) const {
  if (!parts_.hydro->parameters().full_foiling) return true;
  return Compute(wind, motion, controls).hydro.flying;
}

std::vector<double> YachtModel::HeelKinks(const solver::Wind& wind, const solver::Motion& motion,
                                          std::span<const double> controls, double lo,
                                          double hi) const {
  double fraction = 1;
  if (!parts_.hydro->parameters().foils.empty()) {
    const State s = Compute(wind, motion, controls);
    if (s.hydro.flying) return {};
    fraction = s.hydro.buoyancy_fraction;
  }
  return parts_.hydro->RootKinkHeels(motion.speed_ms, wind.tws_ms, fraction,
                                     std::clamp(lo, 0.0, max_heel_rad_),
                                     std::clamp(hi, 0.0, max_heel_rad_));
}

std::string YachtModel::Unsailable(const solver::Wind& wind, const solver::Motion& motion,
                                   std::span<const double> controls) const {
  const State s = Compute(wind, motion, controls);
  if (std::fabs(s.hydro.induced.leeway_rad) > max_leeway_rad_) {
    return "leeway " +
           FormatNumber(std::round(units::Degrees(s.hydro.induced.leeway_rad) * 10) / 10) +
           " deg, beyond the bound of " + FormatNumber(units::Degrees(max_leeway_rad_)) +
           " deg (vpp.max_leeway_deg)";
  }
  return "";
}

void YachtModel::Describe(const solver::Wind& wind, const solver::Motion& motion,
                          std::span<const double> u, orc::v1::PolarPoint* p) const {
  const State s = Compute(wind, motion, u);
  const aero::AeroConfiguration& config = parts_.aero->configuration();
  p->set_leeway_rad(s.hydro.induced.leeway_rad);
  p->set_flat(u[kFlat]);
  p->set_reef(aero::ReportedReef(config.depowering, u[kReef]));
  p->set_crew_position(u[kCrew]);
  p->set_crew_arm_m(u[kCrew] * parts_.righting->crew_arm_m());
  p->set_awa_rad(s.aero.sails.awa_rad);
  p->set_aws_ms(s.aero.sails.aws_ms);
  p->set_thrust_n(s.aero.thrust_n);
  p->set_sail_thrust_n(s.aero.sails.thrust_n);
  p->set_side_force_n(s.aero.heeling_force_n);
  p->set_heeling_moment_nm(s.heeling_moment_nm);
  p->set_righting_moment_nm(s.righting_moment_nm);
  p->set_foil_cl(s.hydro.foil_cl);
  p->set_flying(s.hydro.flying);
  orc::v1::DragComponents* d = p->mutable_drag();
  d->set_viscous_hull_n(s.hydro.viscous_canoe_n);
  d->set_viscous_appendages_n(s.hydro.viscous_appendages_n);
  d->set_residuary_hull_n(s.hydro.residuary_canoe_n);
  d->set_residuary_appendages_n(s.hydro.residuary_appendages_n);
  d->set_induced_n(s.hydro.induced_n);
  d->set_transom_n(s.hydro.transom_n);
  d->set_rail_under_n(s.hydro.rail_under_n);
  d->set_added_waves_n(s.hydro.added_waves_n);
  d->set_propeller_n(s.hydro.propeller_n);
  d->set_centreboard_n(s.hydro.centreboard_n);
  d->set_induced_foils_n(s.hydro.induced_foils_n);
  d->set_heel_limit_n(s.heel_limit_n);
  d->set_total_n(s.drag_n);
}

}  // namespace orc::vpp
