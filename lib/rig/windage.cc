#include "lib/rig/windage.h"

#include <algorithm>
#include <cmath>

#include "lib/core/interpolation.h"
#include "lib/core/units.h"
#include "lib/rig/repeated.h"

namespace orc::rig {

double RiggingWireDiameter(double rigging_weight_kg, double ig_m, bool non_round,
                           const orc::v1::WindageRules& rules) {
  // eq 5.32: the square root turns the cross section into a diameter; the
  // factor 2 stands for four stays.
  const double d =
      2 * std::sqrt(4 * rigging_weight_kg / ig_m / rules.steel_density_kgm3() / units::kPi);
  return non_round ? rules.non_round_diameter_factor() * d : d;
}

orc::v1::Windage AnalyseWindage(const orc::v1::Boat& boat, const HullInputs& hull,
                                const orc::v1::WindageRules& rules, double ehm_m,
                                double rigging_weight_kg) {
  const auto& rig = boat.rig();
  orc::v1::Windage out;
  out.set_ehm_m(ehm_m);
  const double aspect = rig.mdl1_m() / rig.mdt1_m();
  out.set_edm_front(InterpolateLinear(AsSpan(rules.edm().aspect_ratio()),
                                      AsSpan(rules.edm().front_factor()), aspect));
  out.set_edm_side(InterpolateLinear(AsSpan(rules.edm().aspect_ratio()),
                                     AsSpan(rules.edm().side_factor()), aspect));
  out.set_rigging_weight_kg(rigging_weight_kg);
  out.set_rigging_wire_diameter_m(
      RiggingWireDiameter(rigging_weight_kg, rig.ig_m(), rig.rigging_non_round(), rules));
  // 2019: the crew windage comes from the default crew weight; 89 kg a head (4.4.3).
  out.set_crew_number(hull.default_crew_weight_kg / rules.crew_body_weight_kg());

  auto* hull_element = out.add_elements();
  hull_element->set_kind(orc::v1::WINDAGE_KIND_HULL);
  hull_element->set_cd_front(rules.hull_cd());
  hull_element->set_area_front_m2(hull.fbav_m * hull.bmax_m);
  hull_element->set_cd_side(rules.hull_cd());
  hull_element->set_area_side_m2(hull.hsa0_m2);
  hull_element->set_zce_m(rules.hull_zce_factor() * hull.fbav_m);
  hull_element->set_zce_heel_m(rules.hull_zce_factor() * hull.bmax_m);
  hull_element->set_note(
      "side area HSA0 upright (eq 5.28, the integral of the weighted freeboard); heeled, HSA(phi) "
      "of eq 5.30");

  // A rotating mast has no windage: its side area is in the mainsail (5.3).
  if (!rig.rotating_mast()) {
    // Mean diameters over EHM: the lower section up to the hounds (IG).
    const double lower = std::min(rig.ig_m(), ehm_m);
    const double mdt = (rig.mdt1_m() * lower + rig.mdt2_m() * (ehm_m - lower)) / ehm_m;
    const double mdl = (rig.mdl1_m() * lower + rig.mdl2_m() * (ehm_m - lower)) / ehm_m;
    auto* sail = out.add_elements();
    sail->set_kind(orc::v1::WINDAGE_KIND_MAST_SAIL);
    sail->set_cd_front(rules.mast_sail_cd_front() * out.edm_front());
    sail->set_area_front_m2(mdt * ehm_m);
    sail->set_cd_side(rules.mast_sail_cd_side() * out.edm_side());
    sail->set_area_side_m2(mdl * ehm_m);
    sail->set_reef_share(orc::v1::REEF_SHARE_RFM);
    sail->set_zce_m(hull.hbi_m);
    sail->set_zce_rfm_m(ehm_m / 2);
    sail->set_note("Table 5.12: ZCE = HBI + EHM rfm / 2");
    auto* bare = out.add_elements();
    bare->set_kind(orc::v1::WINDAGE_KIND_MAST_BARE);
    bare->set_cd_front(rules.mast_bare_cd() * out.edm_front());
    bare->set_area_front_m2(mdt * ehm_m);
    bare->set_cd_side(rules.mast_bare_cd() * out.edm_side());
    bare->set_area_side_m2(mdl * ehm_m);
    bare->set_reef_share(orc::v1::REEF_SHARE_ONE_MINUS_RFM);
    // Table 5.12 prints HBI + EHM (1 - rfm)/2, the middle of a segment as long
    // as the bare mast but starting at the sheer; the bare mast is above the
    // reefed sail, so its middle is at HBI + EHM (1 + rfm)/2.
    bare->set_zce_m(hull.hbi_m + ehm_m / 2);
    bare->set_zce_rfm_m(ehm_m / 2);
    bare->set_note("Table 5.12 read as ZCE = HBI + EHM (1 + rfm) / 2, above the reefed sail");
  }

  auto* rigging = out.add_elements();
  rigging->set_kind(orc::v1::WINDAGE_KIND_RIGGING);
  const double spreaders = rig.spreader_sets() > 0 ? rules.spreader_factor() : 0;
  const double cd = rules.rigging_cd() * (1 + spreaders);          // eq 5.34
  const double area = rig.ig_m() * out.rigging_wire_diameter_m();  // eq 5.33
  rigging->set_cd_front(cd);
  rigging->set_area_front_m2(area);
  rigging->set_cd_side(cd);
  rigging->set_area_side_m2(area);
  rigging->set_zce_m(hull.hbi_m + rig.ig_m() / 2);

  auto* crew = out.add_elements();
  crew->set_kind(orc::v1::WINDAGE_KIND_CREW);
  crew->set_cd_front(rules.crew_cd());
  crew->set_area_front_m2(rules.crew_front_area_m2());
  crew->set_cd_side(rules.crew_cd());
  crew->set_area_side_m2(rules.crew_side_area_per_crew_m2() * out.crew_number());
  crew->set_zce_m(hull.hbi_m + rules.crew_height_m());
  crew->set_zce_heel_m(hull.bmax_m / 2);
  return out;
}

}  // namespace orc::rig
