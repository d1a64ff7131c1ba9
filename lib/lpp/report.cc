#include "lib/lpp/report.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::lpp {
namespace {

using orc::v1::Hydrostatics;

constexpr auto Line = AppendLine;

void Title(std::string* out, const char* title) {
  *out += "\n";
  Line(out, "%s", title);
  Line(out, "%s", std::string(std::string(title).size(), '-').c_str());
}

double Deg(double rad) { return units::Degrees(rad); }
double KgM(double nm) { return nm / units::kGravity; }

// One row of the two-trim hydrostatics table.
void Pair(std::string* out, const char* name, const char* unit, double a, double b,
          const char* fmt = "%10.4f") {
  char fa[32], fb[32];
  std::snprintf(fa, sizeof(fa), fmt, a);
  std::snprintf(fb, sizeof(fb), fmt, b);
  Line(out, "  %-34s %-5s %12s %12s", name, unit, fa, fb);
}

void Hydro(std::string* out, const Hydrostatics& m, const Hydrostatics& s) {
  Line(out, "  %-34s %-5s %12s %12s", "", "", "measurement", "sailing");
  Pair(out, "Displacement DSPL", "kg", m.displacement_kg(), s.displacement_kg(), "%10.1f");
  Pair(out, "Volume (hull + appendages)", "m3", m.volume_m3(), s.volume_m3());
  Pair(out, "Canoe body volume VOL", "m3", m.canoe_volume_m3(), s.canoe_volume_m3());
  Pair(out, "Appendage volume", "m3", m.appendage_volume_m3(), s.appendage_volume_m3());
  Pair(out, "Water density", "kg/m3", m.water_density_kgm3(), s.water_density_kgm3(), "%10.1f");
  Pair(out, "Trim (+ by the stern)", "deg", Deg(m.plane().trim_rad()), Deg(s.plane().trim_rad()));
  Pair(out, "Waterline at the stem, z", "m", m.plane().height_m(), s.plane().height_m());
  Pair(out, "LWL", "m", m.lwl_m(), s.lwl_m());
  Pair(out, "  waterline from x", "m", m.x_waterline_forward_m(), s.x_waterline_forward_m());
  Pair(out, "  waterline to x", "m", m.x_waterline_aft_m(), s.x_waterline_aft_m());
  Pair(out, "BWL", "m", m.bwl_m(), s.bwl_m());
  Pair(out, "Canoe body draft Tc", "m", m.tc_m(), s.tc_m());
  Pair(out, "Maximum draft Tmax", "m", m.tmax_m(), s.tmax_m());
  Pair(out, "LCB from the stem", "m", m.lcb_m(), s.lcb_m());
  Pair(out, "LCB (canoe, fraction of LWL)", "", m.lcb_fraction(), s.lcb_fraction());
  Pair(out, "VCB", "m", m.vcb_m(), s.vcb_m());
  Pair(out, "LCF from the stem", "m", m.lcf_m(), s.lcf_m());
  Pair(out, "LCF (fraction of LWL)", "", m.lcf_fraction(), s.lcf_fraction());
  Pair(out, "Waterplane area Aw", "m2", m.waterplane_area_m2(), s.waterplane_area_m2());
  Pair(out, "Max section AMS1", "m2", m.ams1_m2(), s.ams1_m2());
  Pair(out, "Attenuated max section AMS2", "m2", m.ams2_m2(), s.ams2_m2());
  Pair(out, "X_MAX_SECT_AREA (fraction of LWL)", "", m.x_max_section_fraction(),
       s.x_max_section_fraction());
  Pair(out, "Wetted area, canoe body", "m2", m.wetted_area_canoe_m2(), s.wetted_area_canoe_m2());
  Pair(out, "Wetted area, appendages", "m2", m.wetted_area_appendages_m2(),
       s.wetted_area_appendages_m2());
  Pair(out, "Cb", "", m.cb(), s.cb());
  Pair(out, "Cp", "", m.cp(), s.cp());
  Pair(out, "Cm", "", m.cm(), s.cm());
  Pair(out, "Cwp", "", m.cwp(), s.cwp());
  Pair(out, "Effective beam B (IMSB)", "m", m.b_m(), s.b_m());
  Pair(out, "Effective depth T", "m", m.t_m(), s.t_m());
  Pair(out, "BTR", "", m.btr(), s.btr());
  Pair(out, "Average freeboard fb0", "m", m.freeboard_average_m(), s.freeboard_average_m());
  Pair(out, "Hull side area HSA0", "m2", m.hull_side_area_m2(), s.hull_side_area_m2());
}

void Lengths(std::string* out, const orc::v1::Lpp& l) {
  const auto& s = l.sailing_trim().lengths();
  Line(out, "  LSM0 (measurement trim)         %9.4f m", l.lsm0_m());
  Line(out, "  LSM1 = RRLSM1                   %9.4f m", s.lsm1_m());
  Line(out, "  RRLSM4                          %9.4f m   sunk %.4f fwd, %.4f aft", s.lsm4_m(),
       s.lsm4_forward_height_m(), s.lsm4_aft_height_m());
  Line(out, "  RRLSM6                          %9.4f m   sunk %.4f fwd, %.4f aft", s.lsm6_m(),
       s.lsm6_forward_height_m(), s.lsm6_aft_height_m());
  Line(out, "  LSM5 (transom)                  %9.4f m   overhang %.4f m", l.transom().lsm5_m(),
       l.transom().overhang_m());
  Line(out, "  IMSL = 0.3194 (2 LSM1 + LSM4)   %9.4f m", s.imsl_m());
  Line(out, "  LVR / LVR4 / LVR6               %9.4f %9.4f %9.4f", s.lvr(), s.lvr4(), s.lvr6());
  Line(out, "  LSM1RATIOXYA / LSM4RATIOXYA     %9.5f %9.5f", s.lsm1_ratio_xya(),
       s.lsm4_ratio_xya());
  Line(out, "  LSM1RATIOXYB / LSM4RATIOXYB     %9.5f %9.5f", s.lsm1_ratio_xyb(),
       s.lsm4_ratio_xyb());
}

}  // namespace

std::string LppReport(const orc::v1::Lpp& l) {
  std::string out;
  Line(&out, "ORC LINES PROCESSING PROGRAM");
  Line(&out, "%s %s, rules %s", l.provenance().tool().c_str(),
       l.provenance().tool_version().c_str(), l.provenance().rules_id().c_str());
  for (const auto& w : l.provenance().warnings()) Line(&out, "warning: %s", w.c_str());

  const auto& in = l.inputs();
  Title(&out, "MEASUREMENT INPUTS");
  Line(&out, "  Freeboards (%s)              %.4f m forward, %.4f m aft",
       in.freeboard_source() == orc::v1::VALUE_SOURCE_MEASURED ? "measured" : "offsets' Z = 0",
       in.freeboard_forward_m(), in.freeboard_aft_m());
  Line(&out, "  Water density at measurement       %.1f kg/m3",
       in.measurement_water_density_kgm3());
  if (in.vcg_source() == orc::v1::VALUE_SOURCE_MEASURED) {
    Line(&out, "  Inclining test                     GM %.4f m from %d readings",
         in.inclining_gm_m(), in.inclining_readings());
  } else {
    Line(&out, "  Inclining test                     none: VCG from the default RM (4.4.5)");
  }

  // Two crew weights, used for different things (4.1): say which is which.
  const auto& crew = l.stability().crew();
  const double default_crew = l.sailing_trim_weights().crew_default_kg();
  Title(&out, "CREW");
  if (in.declared_crew_kg() > 0) {
    Line(&out,
         "  Declared crew weight               %.1f kg (%.2f persons): used for the crew righting "
         "moment (4.4.3)",
         in.declared_crew_kg(), crew.crew_count());
  } else {
    Line(&out,
         "  Declared crew weight               none: the default is used for the crew righting "
         "moment (4.4.3)");
  }
  Line(&out,
       "  Default crew weight (eq 4.1)       %.1f kg from LSM0 %.4f m: used for the sailing trim "
       "displacement (4.2.2) and the crew windage",
       default_crew, l.lsm0_m());
  if (in.declared_crew_kg() > 0 && std::fabs(in.declared_crew_kg() - default_crew) > 0.05) {
    Line(&out,
         "  The sailing trim always carries the default crew (4.1); the declared crew, %.1f kg %s, "
         "acts only in the crew righting moment",
         std::fabs(in.declared_crew_kg() - default_crew),
         in.declared_crew_kg() > default_crew ? "heavier" : "lighter");
  }

  const auto& h = l.hull();
  Title(&out, "HULL");
  Line(&out, "  LOA %.4f m   BMAX %.4f m   %d stations", h.loa_m(), h.bmax_m(), h.stations());
  Line(&out, "  Freeboard stations at x %.4f and %.4f m, sheer z %.4f and %.4f m",
       h.x_forward_freeboard_m(), h.x_aft_freeboard_m(), h.sheer_forward_z_m(), h.sheer_aft_z_m());
  Line(&out, "  Sailing freeboard at the bow %.4f m, at the stern %.4f m", h.freeboard_bow_m(),
       h.freeboard_stern_m());
  if (h.x_mast_m() > 0) Line(&out, "  Mast at x %.4f m: HBI %.4f m", h.x_mast_m(), h.hbi_m());

  Title(&out, "HYDROSTATICS (upright)");
  Hydro(&out, l.measurement_trim(), l.sailing_trim());

  Title(&out, "LENGTHS (sailing trim)");
  Lengths(&out, l);

  const auto& d = l.draft();
  Title(&out, "DRAFTS");
  Line(&out, "  MHSD hull and keel (eq 4.20)       %.4f m   TRMAX %.4f m at x %.4f m",
       d.mhsd_hull_keel_m(), d.trmax_m(), d.mhsd_station_x_m());
  if (d.mhsd_centreboard_m() > 0)
    Line(&out, "  MHSD with boards (eq 4.26)         %.4f m", d.mhsd_centreboard_m());
  Line(&out,
       "  Bulb/wing: DHK0 %.4f MAXW %.4f TMAXW %.4f  bulb %s wing %s  WBULB %.4f WWING %.4f "
       "UPBULBF %.3f",
       d.dhk0_m(), d.maxw_m(), d.tmaxw_m(), d.flag_bulb() ? "yes" : "no",
       d.flag_wing() ? "yes" : "no", d.wbulb_m(), d.wwing_m(), d.upbulbf());
  Line(&out, "  DeltaD %.4f m (before limits %.4f)   MHSD %.4f m", d.delta_d_m(), d.delta_d_raw_m(),
       d.mhsd_m());
  Line(&out, "  RM4 = 0.43 Tmax                    %.4f m", d.rm4_m());

  const auto& t = l.sailing_trim_weights();
  Title(&out, "SAILING TRIM WEIGHTS (heights above the measurement waterplane)");
  Line(&out, "  %-14s %10s %10s %10s", "", "kg", "x m", "height m");
  for (const auto& w : t.weights()) {
    Line(&out, "  %-14s %10.1f %10.4f %10.4f", w.name().c_str(), w.mass_kg(), w.x_m(),
         w.height_m());
  }
  Line(&out, "  %-14s %10.1f %10.4f   VCG z %.4f m", "sailing", t.displacement_kg(), t.lcg_m(),
       t.vcg_m());
  Line(&out,
       "  crew default %.1f kg; gear %.1f kg (crew %.1f + boat %.1f); sails k1 %.3f: main %.1f, "
       "other %.1f kg",
       t.crew_default_kg(), t.gear_kg(), t.crew_gear_kg(), t.boat_gear_kg(), t.sails().k1(),
       t.sails().mainsail_kg(), t.sails().other_sails_kg());

  Title(&out, "APPENDAGES (sailing trim)");
  for (const auto& a : l.appendages()) {
    Line(&out,
         "  %s: x %.3f to %.3f m, span %.4f m, tip depth %.4f m, volume %.5f m3, wetted %.4f m2, "
         "lateral %.4f m2, chord %.4f m",
         a.name().c_str(), a.x_forward_m(), a.x_aft_m(), a.span_m(), a.depth_tip_m(), a.volume_m3(),
         a.wetted_area_m2(), a.lateral_area_m2(), a.mean_chord_m());
    if (a.strips_size() == 0) continue;
    Line(&out, "    %5s %9s %9s %9s %9s %9s %8s %10s", "strip", "depth m", "wet m2", "lat m2",
         "chord m", "thick m", "t/c", "vol m3");
    for (int k = 0; k < a.strips_size(); ++k) {
      const auto& s = a.strips(k);
      Line(&out, "    %4d%s %9.4f %9.4f %9.4f %9.4f %9.4f %8.4f %10.6f", k + 1,
           s.bulb() ? "b" : " ", s.mean_depth_m(), s.wetted_area_m2(), s.lateral_area_m2(),
           s.mean_chord_m(), s.max_thickness_m(), s.tc(), s.volume_m3());
    }
    Line(&out, "    chord ratios: bottom/next %.3f, top/mean(2-4) %.3f, top/LSM1 %.3f",
         a.bulb_chord_ratio(), a.top_chord_ratio(), a.chord_lsm1_fraction());
  }
  for (const auto& a : l.dimensioned_appendages()) {
    Line(&out,
         "  %s (x%d): x %.3f m, span %.4f m, chord %.4f m, t/c %.4f, wetted %.4f m2 (immersed "
         "%.4f), "
         "tip depth %.4f m",
         a.name().c_str(), a.count(), a.x_m(), a.span_m(), a.mean_chord_m(), a.tc(),
         a.wetted_area_m2(), a.immersed_wetted_area_m2(), a.depth_tip_m());
  }
  const auto& tr = l.transom();
  if (tr.present()) {
    Line(&out,
         "  transom at x %.4f m: width %.4f m, lowest point %.4f m above the water, H_Tprof %.4f m",
         tr.x_m(), tr.width_m(), tr.z_tran_m(), tr.h_tprof_m());
  }

  const auto& s = l.stability();
  Title(&out, "STABILITY");
  Line(&out, "  KM %.4f m   VCG light ship %.4f m   GM measurement %.4f m   GM sailing %.4f m",
       s.km_m(), s.vcg_measurement_m(), s.gm_measurement_m(), s.gm_sailing_m());
  Line(&out,
       "  RM at 1 deg %.2f kg m   RM at 25 deg %.1f kg m   LPS %.2f deg   GZmax %.4f m at %.1f deg",
       KgM(s.rm1_nm()), KgM(s.rm25_nm()), Deg(s.lps_rad()), s.gz_max_m(), Deg(s.heel_gz_max_rad()));
  const auto& c = s.crew();
  Line(&out,
       "  Crew %.1f kg (%.2f persons): %.1f kg on %.3f m of rail at CARM %.4f m%s; crew RM %.1f kg "
       "m "
       "x cos(heel), arm %.4f m",
       c.crew_kg(), c.crew_count(), c.rail_crew_kg(), c.rail_length_m(), c.carm_m(),
       c.cext_m() > 0 ? " (with CEXT)" : "", KgM(c.crew_rm_upright_nm()), c.crew_arm_m());
  Line(&out, "  RMV bracket %.4f: RMV = %.3f kg m x SLR x heel(deg)", s.rmv().bracket(),
       KgM(s.rmv().coefficient_nm()));
  if (s.has_default_rm()) {
    Line(&out, "  Default RM@1 (eq 4.33) %.2f kg m with SA %.2f m2, HA %.4f m%s",
         KgM(s.default_rm().rm1_nm()), s.default_rm().sail_area_m2(),
         s.default_rm().heeling_arm_m(),
         s.default_rm().lps_limited() ? "; raised to the minimum LPS" : "");
  }
  Line(&out, "  %8s %10s %12s %9s", "heel deg", "GZ m", "RM kg m", "trim deg");
  for (const auto& r : s.curve()) {
    const double deg = Deg(r.heel_rad());
    if (std::fabs(deg - 10 * std::round(deg / 10)) > 1e-6) continue;
    Line(&out, "  %8.0f %10.4f %12.1f %9.3f", deg, r.gz_m(), KgM(r.righting_moment_nm()),
         Deg(r.trim_rad()));
  }
  if (s.movable_ballast().curve_size() > 0) {
    Line(&out, "  Movable ballast %.1f kg, arm %.4f m: RM at +/-25 deg",
         s.movable_ballast().mass_kg(), s.movable_ballast().arm_m());
  }

  Title(&out, "HEEL TABLE (sailing displacement, free trim)");
  Line(&out, "  %5s %8s %8s %8s %7s %7s %8s %8s %8s %8s %8s", "heel", "Sc m2", "Sa m2", "LSM1",
       "BTR", "LVR", "LSM4", "yaw deg", "fb m", "HSA m2", "GZ m");
  for (const auto& r : l.heel_table()) {
    Line(&out, "  %5.1f %8.4f %8.4f %8.4f %7.4f %7.4f %8.4f %8.4f %8.4f %8.4f %8.4f",
         Deg(r.plane().heel_rad()), r.wetted_area_canoe_m2(), r.wetted_area_appendages_m2(),
         r.lengths().lsm1_m(), r.btr(), r.lengths().lvr(), r.lengths().lsm4_m(), Deg(r.yaw_rad()),
         r.freeboard_average_m(), r.hull_side_area_m2(), r.gz_m());
  }
  Title(&out, "VOLUME TABLE (upright, free trim)");
  Line(&out, "  %9s %8s %8s %8s %7s %8s %8s %8s %8s", "vol m3", "LWL", "Sc m2", "LSM1", "BTR",
       "IMSL", "B", "LCB", "Cp");
  for (const auto& r : l.volume_table()) {
    Line(&out, "  %9.4f %8.4f %8.4f %8.4f %7.4f %8.4f %8.4f %8.4f %8.4f", r.volume_m3(), r.lwl_m(),
         r.wetted_area_canoe_m2(), r.lengths().lsm1_m(), r.btr(), r.lengths().imsl_m(), r.b_m(),
         r.lcb_m(), r.cp());
  }
  return out;
}

}  // namespace orc::lpp
