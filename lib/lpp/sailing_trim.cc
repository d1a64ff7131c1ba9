#include "lib/lpp/sailing_trim.h"

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"

namespace orc::lpp {

double DefaultCrewWeight(double lsm0, double light_mass, const orc::v1::SailingTrimRules& r) {
  const double crew = r.crew_coefficient() * std::pow(lsm0, r.crew_exponent());  // eq 4.1
  return std::min(crew, r.crew_max_displacement_fraction() * light_mass);
}

orc::v1::SailWeights SailWeightsOf(const SailInputs& s, double lsm0, double rm25_nm, double hbi_m,
                                   double dhk_m, const orc::v1::SailingTrimRules& r) {
  orc::v1::SailWeights w;
  // eq 4.6: RM25 in kg m, so k1 is a pressure in kg/m2.
  const double arm = s.p_m + s.bas_m + hbi_m + dhk_m;
  const double sa = s.mainsail_area_m2 + s.jib_area_m2 + s.mizzen_area_m2;
  const double rm25_kgm = rm25_nm / units::kGravity;
  const double k1 = arm > 0 && sa > 0 ? rm25_kgm / (r.k1_factor() * arm * sa) : 0;
  w.set_k1(k1);
  w.set_arm_m(arm);
  auto luffed = [&](double area, double k1_area2, double per_area, double kg) {
    return area > 0 ? k1 * k1_area2 * area * area + per_area * area + kg : 0.0;
  };
  auto flying = [&](double area) {
    return std::max(k1 * r.spin_k1_area2() * area * area, r.spin_area() * area);
  };
  w.set_mainsail_kg(luffed(s.mainsail_area_m2, r.main_k1_area2(), r.main_area(), r.main_kg()));
  w.set_jib_kg(luffed(s.jib_area_m2, r.jib_k1_area2(), r.jib_area(), r.jib_kg()));
  w.set_spinnaker_kg(flying(s.spinnaker_area_m2));
  w.set_flying_headsails_kg(flying(s.flying_headsails_area_m2));
  const double rnjibs = std::max(
      0.0, std::clamp(r.rnjibs_base() + r.rnjibs_lsm0() * lsm0, r.rnjibs_min(), r.rnjibs_max()) -
               s.flying_headsails);
  const double rnspins =
      std::clamp(r.rnspins_base() + r.rnspins_lsm0() * lsm0, r.rnspins_min(), r.rnspins_max());
  w.set_rnjibs(rnjibs);
  w.set_rnspins(rnspins);
  w.set_other_sails_kg(w.jib_kg() * std::max(rnjibs * r.jib_count_factor(), 1.0) +
                       w.spinnaker_kg() * std::max(rnspins * r.spin_count_factor(), 1.0) +
                       w.flying_headsails_kg());
  return w;
}

orc::v1::SailingTrim SailingTrimWeights(const LightShip& light, const SailInputs& sails,
                                        double rm25_nm, double hbi_m, double dhk_m,
                                        const orc::v1::SailingTrimRules& r) {
  orc::v1::SailingTrim t;
  const double lsm0 = light.lsm0_m, lcb = light.lcb_m;
  auto add = [&](const char* name, double mass, double x, double height) {
    if (!(mass > 0)) return;
    auto* w = t.add_weights();
    w->set_name(name);
    w->set_mass_kg(mass);
    w->set_x_m(x);
    w->set_height_m(height);
    w->set_z_m(light.plane.Offset(x) + height);  // heights above the measurement plane
  };
  {
    auto* w = t.add_weights();
    w->set_name("light ship");
    w->set_mass_kg(light.mass_kg);
    w->set_x_m(light.g.x);
    w->set_z_m(light.g.z);
    w->set_height_m(light.g.z - light.plane.Offset(light.g.x));
  }
  const double crew = DefaultCrewWeight(lsm0, light.mass_kg, r);
  t.set_crew_default_kg(crew);
  add("crew", crew, r.crewl_lsm0() * lsm0 + lcb,
      r.crewv_lsm0() * lsm0 + r.crewv_m());  // eq 4.2, 4.3
  // eq 4.5, displacement in light ship trim.
  const double crew_gear =
      std::min(r.crew_gear_displacement() * light.mass_kg, r.crew_gear_crew() * crew);
  const double boat_gear =
      std::min(r.boat_gear_displacement() * light.mass_kg,
               r.boat_gear_kg() + r.boat_gear_lsm0() * std::pow(lsm0, r.boat_gear_exponent()));
  t.set_crew_gear_kg(crew_gear);
  t.set_boat_gear_kg(boat_gear);
  t.set_gear_kg(crew_gear + boat_gear);
  add("gear", crew_gear + boat_gear, r.gear_lcl_lsm0() * lsm0 + lcb, r.gear_vcg_m());
  *t.mutable_sails() = SailWeightsOf(sails, lsm0, rm25_nm, hbi_m, dhk_m, r);
  add("mainsail", t.sails().mainsail_kg(), r.mswl_lsm0() * lsm0 + lcb,  // eq 4.7, 4.9
      r.mswv_p() * sails.p_m + sails.bas_m + hbi_m);
  add("other sails", t.sails().other_sails_kg(), r.oswl_lsm0() * lsm0 + lcb,  // eq 4.8, 4.10
      r.oswv_lsm0() * lsm0 + r.oswv_m());
  double mass = 0, mx = 0, mz = 0;
  for (const auto& w : t.weights()) {
    mass += w.mass_kg();
    mx += w.mass_kg() * w.x_m();
    mz += w.mass_kg() * w.z_m();
  }
  t.set_displacement_kg(mass);
  t.set_lcg_m(mx / mass);
  t.set_vcg_m(mz / mass);
  return t;
}

}  // namespace orc::lpp
