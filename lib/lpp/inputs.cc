#include "lib/lpp/inputs.h"

#include <cmath>

#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::lpp {
namespace {

bool Fail(std::string* why, const std::string& what) {
  if (why) *why = what;
  return false;
}

bool NonNegative(double v) { return std::isfinite(v) && v >= 0; }

}  // namespace

bool LppInputs::IsValid(std::string* why) const {
  for (const auto* f : {&freeboard_forward_m, &freeboard_aft_m}) {
    if (f->has_value() && !NonNegative(**f)) {
      return Fail(why, "freeboard " + FormatNumber(**f) + " m is negative — expected >= 0");
    }
  }
  if (freeboard_forward_m.has_value() != freeboard_aft_m.has_value()) {
    return Fail(why, "only one freeboard is given — expected both forward and aft");
  }
  if (!(measurement_water_density_kgm3 >= 990 && measurement_water_density_kgm3 <= 1040)) {
    return Fail(why, "measurement water density " + FormatNumber(measurement_water_density_kgm3) +
                         " kg/m3 — expected fresh to sea water, 990 to 1040");
  }
  for (size_t i = 0; i < inclining.size(); ++i) {
    const InclineReading& r = inclining[i];
    if (!(r.weight_kg > 0) || !std::isfinite(r.shift_m) || r.shift_m == 0 ||
        !std::isfinite(r.heel_rad) || std::fabs(r.heel_rad) >= units::Radians(15)) {
      return Fail(why, "inclining reading " + std::to_string(i + 1) + " (weight " +
                           FormatNumber(r.weight_kg) + " kg, shift " + FormatNumber(r.shift_m) +
                           " m, heel " + FormatNumber(r.heel_rad) +
                           " rad) — expected a weight > 0, a shift not 0 and a heel below 15 deg");
    }
  }
  if (declared_crew_kg && !(*declared_crew_kg > 0 && *declared_crew_kg < 5000)) {
    return Fail(why, "declared crew weight " + FormatNumber(*declared_crew_kg) +
                         " kg — expected 0 to 5000");
  }
  if (trapeze_crew < 0) return Fail(why, "negative count of trapeze crew — expected >= 0");
  if (measured_rm1_nm && !(*measured_rm1_nm > 0)) {
    return Fail(why,
                "measured RM at 1 deg " + FormatNumber(*measured_rm1_nm) + " N m — expected > 0");
  }
  if (mast_x_m && !NonNegative(*mast_x_m)) {
    return Fail(why,
                "mast position " + FormatNumber(*mast_x_m) + " m — expected >= 0 from the stem");
  }
  const SailInputs& s = sails;
  for (double v :
       {s.p_m, s.bas_m, s.mainsail_area_m2, s.jib_area_m2, s.mizzen_area_m2, s.spinnaker_area_m2,
        s.flying_headsails_area_m2, s.upwind_area_m2, s.ce_height_m}) {
    if (!NonNegative(v)) return Fail(why, "sail input " + FormatNumber(v) + " — expected >= 0");
  }
  if (s.flying_headsails < 0)
    return Fail(why, "negative number of flying headsails — expected >= 0");
  for (const DimensionedAppendageInput& a : appendages) {
    const std::string name = a.name.empty() ? "appendage" : a.name;
    if (a.kind == orc::v1::APPENDAGE_KIND_UNSPECIFIED || a.kind == orc::v1::APPENDAGE_KIND_KEEL ||
        a.kind == orc::v1::APPENDAGE_KIND_RUDDER || a.kind == orc::v1::APPENDAGE_KIND_SKEG) {
      return Fail(why, name + ": kind " + orc::v1::AppendageKind_Name(a.kind) +
                           " — expected a dimensioned kind (twin rudder, centreboard, "
                           "daggerboard, bilgeboard, canard, twin keel, DSS, foil, bulb)");
    }
    for (double v : {a.x_m, a.y_offset_m, a.span_m, a.root_chord_m, a.tip_chord_m, a.mid_chord_m,
                     a.root_thickness_m, a.tip_thickness_m, a.bulb_length_m, a.bulb_width_m,
                     a.bulb_height_m}) {
      if (!NonNegative(v))
        return Fail(why, name + ": dimension " + FormatNumber(v) + " — expected >= 0");
    }
    if (!(std::fabs(a.angle_rad) < units::Radians(90))) {
      return Fail(why,
                  name + ": angle " + FormatNumber(a.angle_rad) + " rad — expected below 90 deg");
    }
    if (!(a.retracted_fraction >= 0 && a.retracted_fraction <= 1)) {
      return Fail(why, name + ": retracted fraction " + FormatNumber(a.retracted_fraction) +
                           " — expected 0 to 1");
    }
    const bool bulb = a.kind == orc::v1::APPENDAGE_KIND_BULB;
    if (bulb && !(a.bulb_length_m > 0 && a.bulb_width_m > 0 && a.bulb_height_m > 0)) {
      return Fail(why, name + ": a bulb needs length, width and height > 0");
    }
    const bool centreboard =
        a.kind == orc::v1::APPENDAGE_KIND_CENTREBOARD;  // chords optional, eq 6.12
    if (!bulb && a.leading_edge.empty() && !(a.span_m > 0 && (a.root_chord_m > 0 || centreboard))) {
      return Fail(why, name + ": span " + FormatNumber(a.span_m) + " m, root chord " +
                           FormatNumber(a.root_chord_m) + " m — expected both > 0");
    }
    if (!a.leading_edge.empty() && a.leading_edge.size() < 2) {
      return Fail(why, name + ": a foil needs at least 2 leading-edge points");
    }
    const double axis = std::hypot(a.power_axis[0], a.power_axis[1], a.power_axis[2]);
    if (!(axis > 0)) return Fail(why, name + ": power axis of zero length");
  }
  for (const WaterBallastInput& w : water_ballast) {
    if (!(w.volume_m3 > 0) || !(w.density_kgm3 >= 990 && w.density_kgm3 <= 1040)) {
      return Fail(why, "water ballast volume " + FormatNumber(w.volume_m3) + " m3, density " +
                           FormatNumber(w.density_kgm3) + " — expected a volume > 0 and water");
    }
    if (w.arm_m && !(*w.arm_m > 0)) return Fail(why, "water ballast arm must be > 0");
  }
  if (canting_keel) {
    const CantingKeelInput& k = *canting_keel;
    if (!(k.bulb_mass_kg > 0 && k.fin_mass_kg >= 0 && k.max_cant_rad > 0 &&
          k.max_cant_rad < units::Radians(90))) {
      return Fail(why, "canting keel bulb " + FormatNumber(k.bulb_mass_kg) + " kg, fin " +
                           FormatNumber(k.fin_mass_kg) + " kg, cant " +
                           FormatNumber(k.max_cant_rad) +
                           " rad — expected a bulb mass > 0 and a cant between 0 and 90 deg");
    }
  }
  return true;
}

LppOptions::LppOptions() {
  for (int deg = 0; deg <= 60; deg += 5) heel_table_rad.push_back(units::Radians(deg));
}

bool LppOptions::IsValid(std::string* why) const {
  if (heel_table_rad.empty() || heel_table_rad.front() != 0) {
    return Fail(why, "the heel table must start at 0");
  }
  for (size_t i = 1; i < heel_table_rad.size(); ++i) {
    if (!(heel_table_rad[i] > heel_table_rad[i - 1]) || heel_table_rad[i] > units::Radians(90)) {
      return Fail(why, "heel table angles must increase, up to 90 deg");
    }
  }
  if (!(rm_curve_step_rad >= units::Radians(0.5) && rm_curve_step_rad <= units::Radians(10))) {
    return Fail(why, "righting arm curve step " + FormatNumber(units::Degrees(rm_curve_step_rad)) +
                         " deg — expected 0.5 to 10");
  }
  if (volume_rows < 2 || volume_rows > 101) {
    return Fail(why, "volume table rows " + std::to_string(volume_rows) + " — expected 2 to 101");
  }
  if (mesh_samples < 16 || mesh_samples > 1024) {
    return Fail(why, "mesh samples " + std::to_string(mesh_samples) + " — expected 16 to 1024");
  }
  return true;
}

std::string LppOptions::Canonical() const {
  std::string out = "heel_table_rad=";
  for (double h : heel_table_rad) out += FormatNumber(h) + ",";
  out += ";rm_curve_step_rad=" + FormatNumber(rm_curve_step_rad);
  out += ";volume_rows=" + std::to_string(volume_rows);
  out += ";mesh_samples=" + std::to_string(mesh_samples);
  return out;
}

}  // namespace orc::lpp
