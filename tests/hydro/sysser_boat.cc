#include "tests/hydro/sysser_boat.h"

#include <cmath>

#include "lib/core/units.h"

namespace orc::hydro::testing {
namespace {

// Five strips of height h from the bottom, with their chords, under a root
// at root_depth (the deepest strip replaced when a bulb is given).
std::vector<AppendageStrip> FinStrips(const std::vector<double>& chords, double h,
                                      double root_depth, double tc, double depth_scale) {
  std::vector<AppendageStrip> strips;
  const double n = double(chords.size());
  for (size_t i = 0; i < chords.size(); ++i) {
    AppendageStrip s;
    s.chord_m = chords[i];
    s.area_m2 = 2 * h * chords[i];
    s.thickness_chord = tc;
    s.volume_m3 = 0.66 * chords[i] * chords[i] * tc * h;
    s.depth_m = (root_depth + (n - double(i) - 0.5) * h) * depth_scale;
    strips.push_back(s);
  }
  return strips;
}

HullCondition ConditionAt(double heel_deg, double fraction) {
  const double heel = units::Radians(heel_deg);
  const double x = heel_deg / 40;
  const double c = std::cos(heel);
  // Lighter flotation (foils) shrinks the volume and lengths a little.
  const double sink = fraction;
  HullCondition h;
  h.heel_rad = heel;
  h.buoyancy_fraction = fraction;
  h.canoe_volume_m3 = 9.183 * sink;
  h.volume_m3 = 9840.0 / 1025 * fraction;  // the displacement (9840 kg) at this buoyancy
  h.lsm1_m = (9.45 + 0.15 * x * x) * std::pow(sink, 0.15);
  h.rrlsm4_m = (10.05 + 0.10 * x * x) * std::pow(sink, 0.15);
  h.rrlsm6_m = (9.70 + 0.12 * x * x) * std::pow(sink, 0.15);
  h.btr = (3.6 + 0.5 * x * x) / std::pow(sink, 0.5);
  h.beam_m = 3.25 - 0.25 * x * x;
  h.wetted_area_m2 = (25.1 + 1.6 * x * x) * std::pow(sink, 0.67);
  h.lsm1_ratio_xya = 0.0075;
  h.lsm4_ratio_xya = 0.0110;
  h.lsm1_ratio_xyb = 0.0063;
  h.lsm4_ratio_xyb = 0.0090;
  h.x_max_section = 0.56;
  h.lcb_fraction = 0.523 + 0.004 * x;
  h.lcf_fraction = 0.533 + 0.006 * x;
  h.cwpa = 0.688 - 0.01 * x;
  h.cm = 0.646;
  h.canoe_lateral_area_m2 = 5.16 * c * sink;
  h.canoe_effective_draft_m = 0.794 * c * sink;
  h.hull_yaw_asymmetry_rad = 0.03 * x * x;
  h.effective_draft_m = 1.90 * c;
  h.keel_root_depth_m = 0.60 * c * sink;
  h.max_draft_m = 2.10 * c;
  const double rise = 0.794 * (1 - sink);  // the hull lifted by the foils
  AppendageCondition keel;
  keel.strips = FinStrips({2.0, 0.95, 1.05, 1.15, 1.25}, 0.24, 0.87 - rise, 0.12, c);
  keel.strips[0].thickness_chord = 0.20;  // the bulb (6.1.2: (1.6 vol / area) / 0.66 / chord)
  keel.strips[0].volume_m3 = 0.30;
  keel.strips[0].area_m2 = 2.6;
  keel.strips[0].bulb = true;
  keel.lift_area_m2 = 1.70 * c;
  AppendageCondition rudder;
  rudder.strips = FinStrips({0.40, 0.45, 0.50, 0.55, 0.60}, 0.28, 0.30, 0.12, c);
  rudder.lift_area_m2 = 0.70;
  h.appendages = {keel, rudder};
  return h;
}

}  // namespace

HydroParameters SysserLike() {
  HydroParameters p;
  for (int deg = 0; deg <= 40; deg += 10) {
    p.heel_rad.push_back(units::Radians(deg));
    p.conditions.push_back(ConditionAt(deg, 1.0));
  }
  p.appendages = {{"keel", AppendageKind::kKeel}, {"rudder", AppendageKind::kRudder}};
  p.displacement_kg = 9840;
  p.material = HullMaterial::kCored;

  PropellerData& prop = p.propeller;
  prop.installation = PropellerInstallation::kShaft;
  prop.type = PropellerType::kFolding;
  prop.blades = 2;
  prop.prd_m = 0.40;
  prop.phd_m = 0.08;
  prop.phl_m = 0.15;
  prop.psd_m = 0.025;
  prop.esl_m = 0.60;
  prop.psa_rad = units::Radians(10);
  prop.st1_m = 0.25;
  prop.st2_m = 0.10;
  prop.st4_m = 0.05;
  prop.st5_m = 0.20;

  TransomData& t = p.transom;
  t.present = true;
  t.lower_edge_height_m = -0.03;
  t.profile_height_m = -0.02;
  t.overhang_m = 0;
  t.ams1_m2 = 1.627;
  t.area_height_m = {-0.03, 0.0, 0.1, 0.3};
  t.area_m2 = {0.0, 0.024, 0.20, 0.56};
  t.crew_mass_kg = 700;
  t.gml_m = 25;
  t.lcf_to_transom_m = 4.67;

  GyradiusInputs& g = p.gyradius;
  g.mast_rigging_kg = 180;
  g.mast_rigging_vcg_m = 6.5;
  g.default_mast_rigging_kg = 180;
  g.default_mast_rigging_vcg_m = 6.5;
  g.hbi_m = 1.2;
  g.spreader_sets = 2;
  g.sail_area_m2 = 70;
  g.loa_m = 11.5;
  g.lcg_x_m = 5.23;
  return p;
}

HydroParameters SysserLikeWithFoil() {
  HydroParameters p = SysserLike();
  p.buoyancy_fraction = {1.0, 0.75, 0.5};
  p.conditions.clear();
  for (double f : p.buoyancy_fraction) {
    for (double heel : p.heel_rad) p.conditions.push_back(ConditionAt(units::Degrees(heel), f));
  }
  p.appendages.push_back({"foil", AppendageKind::kFoil});
  for (HullCondition& c : p.conditions) {
    AppendageCondition foil;
    AppendageStrip s;
    s.area_m2 = 2.4;
    s.chord_m = 0.4;
    s.thickness_chord = 0.12;
    s.volume_m3 = 0.03;
    s.depth_m = 1.0;
    foil.strips = {s};
    c.appendages.push_back(foil);
  }
  FoilGeometry foil;
  foil.name = "leeward foil";
  foil.area_m2 = 1.2;
  foil.span_m = 3.0;
  const double cant = units::Radians(20);  // lift up and to windward
  foil.normal_y = -std::sin(cant);
  foil.normal_z = std::cos(cant);
  foil.centre_y_m = 2.2;
  foil.centre_z_m = -1.0;
  p.foils = {foil};
  return p;
}

}  // namespace orc::hydro::testing
