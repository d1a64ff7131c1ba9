#include "lib/lpp/boat_inputs.h"

#include <cmath>

#include "lib/core/units.h"

namespace orc::lpp {
namespace {

using orc::v1::AppendageKind;

AppendageKind KindOf(orc::v1::BoardKind kind) {
  switch (kind) {
    case orc::v1::BOARD_KIND_DAGGERBOARD: return orc::v1::APPENDAGE_KIND_DAGGERBOARD;
    case orc::v1::BOARD_KIND_BILGEBOARD: return orc::v1::APPENDAGE_KIND_BILGEBOARD;
    case orc::v1::BOARD_KIND_CANARD: return orc::v1::APPENDAGE_KIND_CANARD;
    case orc::v1::BOARD_KIND_TWIN_RUDDER: return orc::v1::APPENDAGE_KIND_TWIN_RUDDER;
    case orc::v1::BOARD_KIND_TWIN_KEEL: return orc::v1::APPENDAGE_KIND_TWIN_KEEL;
    default: return orc::v1::APPENDAGE_KIND_UNSPECIFIED;
  }
}

InclineReading ReadingOf(const orc::v1::InclineReading& r) {
  InclineReading out;
  out.weight_kg = r.weight_kg();
  out.shift_m = r.arm_m();
  out.heel_rad = r.has_heel_deg() ? units::Radians(r.heel_deg())
                                  : std::atan2(r.deflection_m(), r.pendulum_length_m());
  return out;
}

DimensionedAppendageInput BoardOf(const orc::v1::Board& b) {
  DimensionedAppendageInput a;
  a.kind = KindOf(b.kind());
  a.name = b.name();
  a.x_m = b.x_m();
  a.y_offset_m = std::fabs(b.y_m());
  a.angle_rad = units::Radians(b.angle_deg());
  a.span_m = b.span_m();
  a.root_chord_m = b.chord_root_m();
  a.tip_chord_m = b.has_chord_tip_m() ? b.chord_tip_m() : b.chord_root_m();
  a.root_thickness_m = b.thickness_root_m();
  a.tip_thickness_m = b.has_thickness_tip_m() ? b.thickness_tip_m() : b.thickness_root_m();
  a.retractable = b.retractable();
  a.retracted_fraction =
      b.has_retract_fraction() ? b.retract_fraction() : (b.retractable() ? 1.0 : 0.0);
  return a;
}

}  // namespace

LppInputs InputsFromBoat(const orc::v1::Boat& boat, const SailAreas& areas,
                         const std::string& source, const orc::v1::LppRules& rules) {
  LppInputs in;
  in.defaults = false;
  in.source = source;
  const auto& af = boat.afloat();
  if (af.has_ffm_m()) in.freeboard_forward_m = af.ffm_m();
  if (af.has_fam_m()) in.freeboard_aft_m = af.fam_m();
  if (af.has_water_density_kgm3()) in.measurement_water_density_kgm3 = af.water_density_kgm3();
  for (const auto& r : af.inclining().readings()) in.inclining.push_back(ReadingOf(r));
  if (af.inclining().has_measured_rm1_nm()) in.measured_rm1_nm = af.inclining().measured_rm1_nm();

  if (boat.crew().has_crew_weight_kg()) in.declared_crew_kg = boat.crew().crew_weight_kg();
  in.sportboat = boat.identity().division() == orc::v1::DIVISION_SPORTBOAT;
  in.crew_hiking = boat.crew().arm_extension() != orc::v1::CREW_ARM_EXTENSION_NONE;
  if (boat.crew().arm_extension() == orc::v1::CREW_ARM_EXTENSION_TRAPEZE) {
    in.trapeze_crew = boat.crew().trapeze_crew();
  }

  const auto& rig = boat.rig();
  in.mast_x_m = rig.sfj_m() + rig.j_m();  // SFBI = SFJ + J
  SailInputs& s = in.sails;
  s.p_m = rig.p_m();
  s.bas_m = rig.bas_m();
  s.mainsail_area_m2 = areas.main_m2;
  s.jib_area_m2 = areas.jib_m2;
  s.mizzen_area_m2 = areas.mizzen_m2;
  s.spinnaker_area_m2 = areas.spinnaker_m2;
  s.flying_headsails_area_m2 = areas.flying_headsails_m2;
  s.flying_headsails = areas.flying_headsails;
  // eq 4.33: the sails' area-weighted centre of effort above the sheer.
  const double k = rules.stability().default_rm_ce_hoist();
  const double sa = areas.main_m2 + areas.jib_m2 + areas.mizzen_m2;
  if (sa > 0) {
    const double mizzen = rig.has_mizzen() ? rig.mizzen().basy_m() + k * rig.mizzen().py_m() : 0.0;
    s.ce_height_m = (areas.main_m2 * (rig.bas_m() + k * rig.p_m()) + areas.jib_m2 * k * rig.ig_m() +
                     areas.mizzen_m2 * mizzen) /
                    sa;
  }

  const auto& ap = boat.appendages();
  for (const orc::v1::Board& b : ap.boards()) {
    in.appendages.push_back(BoardOf(b));
    if (b.kind() == orc::v1::BOARD_KIND_TWIN_KEEL && b.has_bulb_length_m()) {
      DimensionedAppendageInput bulb;
      bulb.kind = orc::v1::APPENDAGE_KIND_BULB;
      bulb.name = (b.name().empty() ? std::string("twin keel") : b.name()) + " bulb";
      bulb.x_m = b.x_m();
      bulb.bulb_length_m = b.bulb_length_m();
      bulb.bulb_width_m = b.bulb_width_m();
      bulb.bulb_height_m = b.bulb_height_m();
      in.appendages.push_back(bulb);
    }
  }
  if (ap.has_centreboard()) {
    const auto& c = ap.centreboard();
    DimensionedAppendageInput cb;
    cb.kind = orc::v1::APPENDAGE_KIND_CENTREBOARD;
    cb.name = "centreboard";
    cb.x_m = c.x_m();
    cb.span_m = c.ecm_m();
    cb.mhsd_span_m = c.has_ece_m() ? c.ece_m() : 0.0;
    cb.root_chord_m = c.cbrc_m();
    cb.mid_chord_m = c.cbmc_m();
    cb.tip_chord_m = c.cbtc_m();
    in.appendages.push_back(cb);
  }
  for (const orc::v1::Foil& f : ap.foils()) {
    DimensionedAppendageInput a;
    a.kind = f.kind() == orc::v1::FOIL_KIND_DSS ? orc::v1::APPENDAGE_KIND_DSS
                                                : orc::v1::APPENDAGE_KIND_FOIL;
    a.name = f.name();
    for (const auto& p : f.leading_edge()) {
      a.leading_edge.push_back({p.x_m(), p.y_m(), p.z_m(), p.chord_m(), p.thickness_m()});
    }
    if (!a.leading_edge.empty()) a.x_m = a.leading_edge.front().x_m;
    if (f.has_power_axis()) {
      a.power_axis[0] = f.power_axis().x();
      a.power_axis[1] = f.power_axis().y();
      a.power_axis[2] = f.power_axis().z();
    }
    in.appendages.push_back(a);
  }

  const auto& mb = boat.movable_ballast();
  for (const auto& t : mb.water_ballast()) {
    WaterBallastInput w;
    w.name = t.name();
    w.volume_m3 = t.volume_m3();
    w.fresh_water = t.kind() == orc::v1::WATER_BALLAST_KIND_FRESH_WATER;
    // Fresh water ballast is fresh water (1000 kg/m3); the standard tanks
    // are filled from the sea.
    if (w.fresh_water) w.density_kgm3 = 1000;
    if (t.has_lcg_m()) w.x_m = t.lcg_m();
    if (t.has_vcg_m()) w.z_m = t.vcg_m();
    if (t.has_arm_m()) w.arm_m = t.arm_m();
    in.water_ballast.push_back(w);
  }
  if (mb.has_canting_keel()) {
    const auto& ck = mb.canting_keel();
    CantingKeelInput c;
    c.bulb_mass_kg = ck.bulb_mass_kg();
    c.fin_mass_kg = ck.fin_mass_kg();
    c.max_cant_rad = units::Radians(ck.max_cant_deg());
    if (ck.has_pivot_z_m()) c.pivot_z_m = ck.pivot_z_m();
    if (ck.has_bulb_cg_depth_m()) c.bulb_cg_z_m = -ck.bulb_cg_depth_m();
    in.canting_keel = c;
  }
  return in;
}

}  // namespace orc::lpp
