#include "lib/hydro/adapter.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lib/core/error.h"
#include "lib/core/interpolation.h"
#include "lib/core/units.h"

namespace orc::hydro {
namespace {

using orc::v1::Boat;

PropellerData Propeller(const orc::v1::Propeller& b) {
  PropellerData p;
  switch (b.installation()) {
    case orc::v1::PROPELLER_INSTALLATION_SHAFT:
      p.installation = PropellerInstallation::kShaft;
      break;
    case orc::v1::PROPELLER_INSTALLATION_STRUT_DRIVE:
      p.installation = PropellerInstallation::kStrutDrive;
      break;
    case orc::v1::PROPELLER_INSTALLATION_IN_APERTURE:
      p.installation = PropellerInstallation::kInAperture;
      break;
    case orc::v1::PROPELLER_INSTALLATION_TRACTOR:
      p.installation = PropellerInstallation::kTractor;
      break;
    case orc::v1::PROPELLER_INSTALLATION_NONE: return p;
    default:
      throw InputError(
          "boat file: propeller.installation: not given — expected the installation "
          "(PROPELLER_INSTALLATION_NONE without a propeller)");
  }
  switch (b.type()) {
    case orc::v1::PROPELLER_TYPE_FOLDING: p.type = PropellerType::kFolding; break;
    case orc::v1::PROPELLER_TYPE_FEATHERING: p.type = PropellerType::kFeathering; break;
    case orc::v1::PROPELLER_TYPE_SOLID: p.type = PropellerType::kSolid; break;
    default:
      if (p.installation != PropellerInstallation::kTractor) {
        throw InputError(
            "boat file: propeller.type: not given — expected folding, feathering or solid");
      }
  }
  p.blades = b.has_blades() ? b.blades() : 2;
  p.twin = b.twin();
  p.prd_m = b.prd_m();
  p.phd_m = b.phd_m();
  p.phl_m = b.phl_m();
  p.psd_m = b.psd_m();
  p.esl_m = b.esl_m();
  p.psa_rad = units::Radians(b.psa_deg());
  p.st1_m = b.st1_m();
  p.st2_m = b.st2_m();
  p.st4_m = b.st4_m();
  p.st5_m = b.st5_m();
  p.apt_m = b.apt_m();
  p.aph_m = b.aph_m();
  p.apb_m = b.apb_m();
  return p;
}

HullMaterial Material(orc::v1::HullMaterial m) {
  switch (m) {
    case orc::v1::HULL_MATERIAL_CARBON: return HullMaterial::kCarbon;
    case orc::v1::HULL_MATERIAL_LIGHT: return HullMaterial::kLight;
    case orc::v1::HULL_MATERIAL_CORED: return HullMaterial::kCored;
    case orc::v1::HULL_MATERIAL_SOLID: return HullMaterial::kSolid;
    default:
      throw InputError(
          "boat file: construction.hull: not given — expected CARBON, LIGHT, CORED or "
          "SOLID (Table 6.4)");
  }
}

bool Adjustable(orc::v1::Adjustment a) {
  return a == orc::v1::ADJUSTMENT_ADJUSTABLE || a == orc::v1::ADJUSTMENT_ADJUSTABLE_NMP;
}

// The induced-drag configuration of the table of 6.5 for this run, and the
// canard of eq 6.38 (a forward rudder always, a centreline board when down).
void Configuration(const Boat& boat, const HydroRun& run, HydroParameters* p) {
  bool centreline_board = false, bilgeboards = false;
  for (const orc::v1::Board& b : boat.appendages().boards()) {
    const bool down = !b.retractable() || run.boards_down;
    const bool canard = b.kind() == orc::v1::BOARD_KIND_CANARD ||
                        (b.kind() == orc::v1::BOARD_KIND_DAGGERBOARD && down);
    if (canard && (p->canard.span_m == 0 || b.span_m() > p->canard.span_m)) {
      p->canard.span_m = b.span_m();
      p->canard.angle_rad = units::Radians(b.angle_deg());
    }
    centreline_board |= canard;
    bilgeboards |= b.kind() == orc::v1::BOARD_KIND_BILGEBOARD && down;
  }
  if (!boat.movable_ballast().has_canting_keel()) {
    p->configuration = InducedConfiguration::kConventional;
  } else if (bilgeboards) {
    p->configuration = InducedConfiguration::kCantingKeelTwinDaggerboards;
  } else if (centreline_board) {
    p->configuration = InducedConfiguration::kCantingKeelCanard;
  } else {
    p->configuration = InducedConfiguration::kCantingKeel;
  }
}

// Depth below a flotation's waterplane of a point (x, y, z) of the hull
// frame, by default on the centreline (lpp.proto Plane: -sin(heel) y +
// cos(heel) z = height + slope x).
double DepthBelow(const orc::v1::Plane& plane, double x_m, double z_m, double y_m = 0) {
  return plane.height_m() + plane.slope() * x_m - std::cos(plane.heel_rad()) * z_m +
         std::sin(plane.heel_rad()) * y_m;
}

// The share of a straight stretch below the water, from the depths of its
// two ends (negative above).
double WetShare(double depth_a_m, double depth_b_m) {
  if (depth_a_m >= 0 && depth_b_m >= 0) return 1;
  if (depth_a_m <= 0 && depth_b_m <= 0) return 0;
  return std::max(depth_a_m, depth_b_m) / std::fabs(depth_a_m - depth_b_m);
}

// How an appendage of lpp.pb enters the model.
struct Source {
  enum Kind { kStripped, kDimensioned } from = kStripped;
  int index = 0;
  AppendageKind kind = AppendageKind::kKeel;
};

// The model's kind of an lpp.pb appendage, or none when another formula
// takes it: a centreboard (eqs 6.10-6.12, from the boat file) and a skeg
// before a strut drive (the canoe body's friction, 6.2.2 note 4).
std::optional<AppendageKind> KindOf(orc::v1::AppendageKind kind, bool strut_drive) {
  switch (kind) {
    case orc::v1::APPENDAGE_KIND_CENTREBOARD: return std::nullopt;
    case orc::v1::APPENDAGE_KIND_SKEG:
      if (strut_drive) return std::nullopt;
      return AppendageKind::kBoard;
    case orc::v1::APPENDAGE_KIND_KEEL:
    case orc::v1::APPENDAGE_KIND_TWIN_KEEL:
    case orc::v1::APPENDAGE_KIND_BULB: return AppendageKind::kKeel;
    case orc::v1::APPENDAGE_KIND_RUDDER:
    case orc::v1::APPENDAGE_KIND_TWIN_RUDDER: return AppendageKind::kRudder;
    case orc::v1::APPENDAGE_KIND_FOIL:
    case orc::v1::APPENDAGE_KIND_DSS: return AppendageKind::kFoil;
    default: return AppendageKind::kBoard;
  }
}

std::vector<Source> Sources(const orc::v1::Lpp& lpp, bool strut_drive) {
  std::vector<Source> out;
  for (int i = 0; i < lpp.appendages_size(); ++i) {
    if (auto k = KindOf(lpp.appendages(i).kind(), strut_drive))
      out.push_back({Source::kStripped, i, *k});
  }
  for (int i = 0; i < lpp.dimensioned_appendages_size(); ++i) {
    if (auto k = KindOf(lpp.dimensioned_appendages(i).kind(), strut_drive)) {
      out.push_back({Source::kDimensioned, i, *k});
    }
  }
  return out;
}

// Share of a dimensioned appendage's immersed area in the water in this
// run: a raised board keeps 1 - retracted_fraction of its span (the boat
// file's retract_fraction is the part that retracts); of a pair of
// bilgeboards only the leeward one goes down (3.4.3).
double ShareDown(const orc::v1::DimensionedAppendage& d, bool boards_down) {
  const double up = 1 - std::clamp(d.retracted_fraction(), 0.0, 1.0);
  if (!d.retractable()) return 1;
  if (d.kind() == orc::v1::APPENDAGE_KIND_BILGEBOARD && d.count() == 2) {
    return boards_down ? 0.5 * (1 + up) : up;
  }
  return boards_down ? 1 : up;
}

using HeelRows = google::protobuf::RepeatedPtrField<orc::v1::Hydrostatics>;
using WettingRows = google::protobuf::RepeatedPtrField<orc::v1::AppendageWetting>;

struct Context {
  const orc::v1::Lpp& lpp;
  const HydroRun& run;
  // The heel table sailed: lpp's, or the heavier one of the water ballast
  // (3.4.4), and its appendage wetting.
  const HeelRows& heel_table;
  const WettingRows& wetting;
  // How far the appendages described at the sailing waterplane sit deeper
  // in this heel table (the heavier trim's sinkage), m.
  double sinkage_m = 0;
  double cant_rad = 0;     // the keel's cant in this run
  double tip_depth_m = 0;  // twin-keel tip depth, for bulbs entered by their dimensions
};

// The appendage at one row: the row's heel turns the appendage, whose depths
// scale with the cosine of its angle from the vertical (heel less the cant
// of a canted keel); a lighter flotation lifts it by the loss of canoe draft.
AppendageCondition AppendageAt(const Context& ctx, const Source& src,
                               const orc::v1::Hydrostatics& row, int heel_row, double lift_m) {
  AppendageCondition a;
  const double heel = row.plane().heel_rad();
  const bool canted = src.kind == AppendageKind::kKeel && ctx.run.keel_canted;
  const double scale = std::cos(heel - (canted ? ctx.cant_rad : 0.0));
  // 3.5.1: friction (and the strip's residuary volume, 6.3.3) on the wetted
  // portion only. Only foils lift the hull (lift_m > 0); with none every
  // appendage keeps lpp's areas exactly.
  const auto wet_share = [&](double depth_a_m, double depth_b_m) {
    return lift_m > 0 ? WetShare(depth_a_m - lift_m, depth_b_m - lift_m) /
                            std::max(WetShare(depth_a_m, depth_b_m), 1e-9)
                      : 1.0;
  };
  if (src.from == Source::kStripped) {
    const orc::v1::Appendage& s = ctx.lpp.appendages(src.index);
    const double x = 0.5 * (s.x_forward_m() + s.x_aft_m());
    const orc::v1::Plane& sailing = ctx.lpp.sailing_trim().plane();
    for (const orc::v1::AppendageStrip& ls : s.strips()) {
      AppendageStrip strip;
      const double share = std::min(wet_share(DepthBelow(sailing, x, ls.z_top_m()) * scale,
                                              DepthBelow(sailing, x, ls.z_bottom_m()) * scale),
                                    1.0);
      strip.area_m2 = ls.wetted_area_m2() * share;
      strip.chord_m = ls.mean_chord_m();
      strip.thickness_chord = ls.tc();
      strip.volume_m3 = ls.volume_m3() * share;
      strip.depth_m = std::max(ls.mean_depth_m() * scale - lift_m, 0.0);
      strip.bulb = ls.bulb();
      a.strips.push_back(strip);
    }
    // A canted keel lifts with its projection on the centreplane (table of 6.5).
    a.lift_area_m2 = s.lateral_area_m2() * (canted ? std::cos(ctx.cant_rad) : 1.0);
    return a;
  }
  const orc::v1::DimensionedAppendage& d = ctx.lpp.dimensioned_appendages(src.index);
  const auto& wetting = ctx.wetting;
  double immersed =
      heel_row < wetting.size() && src.index < wetting[heel_row].immersed_wetted_area_m2_size()
          ? wetting[heel_row].immersed_wetted_area_m2(src.index)
          : d.immersed_wetted_area_m2();
  // The span from root to tip (the leeward one of a pair, outboard at its
  // angle) at this row's flotation, lifted.
  const double tip_y = d.y_offset_m() + d.span_m() * std::sin(d.angle_rad());
  const double lifted =
      std::min(wet_share(DepthBelow(row.plane(), d.x_m(), d.root_z_m(), d.y_offset_m()),
                         DepthBelow(row.plane(), d.x_m(), d.tip_z_m(), tip_y)),
               1.0);
  const double share = ShareDown(d, ctx.run.boards_down);
  immersed *= share * lifted;
  AppendageStrip strip;
  strip.area_m2 = immersed;
  strip.chord_m = d.mean_chord_m();
  strip.thickness_chord = d.tc();
  strip.volume_m3 = d.volume_m3() * share * lifted;
  const bool bulb = d.kind() == orc::v1::APPENDAGE_KIND_BULB;
  strip.bulb = bulb;
  const double mid =
      bulb ? ctx.tip_depth_m : d.depth_tip_m() - 0.5 * d.span_m() * std::cos(d.angle_rad());
  strip.depth_m = std::max(mid * scale - lift_m, 0.0);
  a.strips.push_back(strip);
  // Lift (6.5): one side's immersed planform; a foil's lift is its own (3.5).
  if (src.kind != AppendageKind::kFoil && !bulb) a.lift_area_m2 = 0.5 * immersed;
  return a;
}

// MHSD of eq 4.20 at a heel (lpp's heel table: hull and the appendages of
// the offsets), with the upright corrections of eqs 4.26 and 4.27 (bulb or
// wing, centreboard) kept in proportion. A canted keel's fin stands at the
// heel less its cant, where the centreline keel's table is read.
double MhsdAtHeel(const orc::v1::Lpp& lpp, const HeelRows& table, double heel_rad) {
  std::vector<double> heels;
  for (const auto& row : table) heels.push_back(row.plane().heel_rad());
  // The C1 cubic of the hydro model's heel blend, so the canted keel's
  // draft has no kinks either.
  const CubicWeights w = CubicWeightsAt(heels, std::fabs(heel_rad));
  double mhsd = 0;
  for (int k = 0; k < w.count; ++k) {
    mhsd += w.weight[size_t(k)] * table.Get(int(w.first) + k).mhsd_m();
  }
  const double hull_keel = lpp.draft().mhsd_hull_keel_m();
  return hull_keel > 0 ? mhsd * lpp.draft().mhsd_m() / hull_keel : mhsd;
}

// The hull at a heel row, moved by the volume row's change from upright at
// full volume, its appendages raised by lift_m (the loss of canoe draft, or
// flying the canoe draft of the heel row: then Tmax loses it too).
HullCondition ConditionAt(const Context& ctx, const std::vector<Source>& sources,
                          const orc::v1::Hydrostatics& row, int heel_row,
                          const orc::v1::Hydrostatics* volume, const orc::v1::Hydrostatics& upright,
                          double fraction, double lift, bool flying) {
  auto mix = [&](auto get) { return volume ? get(row) + get(*volume) - get(upright) : get(row); };
  HullCondition c;
  c.heel_rad = row.plane().heel_rad();
  c.buoyancy_fraction = fraction;
  c.canoe_volume_m3 = mix([](const auto& h) { return h.canoe_volume_m3(); });
  c.volume_m3 = mix([](const auto& h) { return h.volume_m3(); });
  c.lsm1_m = mix([](const auto& h) { return h.lengths().lsm1_m(); });
  c.rrlsm4_m = mix([](const auto& h) { return h.lengths().lsm4_m(); });
  c.rrlsm6_m = mix([](const auto& h) { return h.lengths().lsm6_m(); });
  c.btr = mix([](const auto& h) { return h.btr(); });
  c.beam_m = mix([](const auto& h) { return h.b_m(); });
  c.wetted_area_m2 = mix([](const auto& h) { return h.wetted_area_canoe_m2(); });
  c.lsm1_ratio_xya = mix([](const auto& h) { return h.lengths().lsm1_ratio_xya(); });
  c.lsm4_ratio_xya = mix([](const auto& h) { return h.lengths().lsm4_ratio_xya(); });
  c.lsm1_ratio_xyb = mix([](const auto& h) { return h.lengths().lsm1_ratio_xyb(); });
  c.lsm4_ratio_xyb = mix([](const auto& h) { return h.lengths().lsm4_ratio_xyb(); });
  c.x_max_section = mix([](const auto& h) { return h.x_max_section_fraction(); });
  c.lcb_fraction = mix([](const auto& h) { return h.lcb_fraction(); });
  c.lcf_fraction = mix([](const auto& h) { return h.lcf_fraction(); });
  c.cwpa = mix([](const auto& h) { return h.cwp(); });
  c.cm = mix([](const auto& h) { return h.cm(); });
  // The canoe body's lift line (6.5): its centreplane projection and its own
  // effective draft (eqs 4.16-4.20 on the canoe body alone), from lpp.
  c.canoe_lateral_area_m2 =
      std::max(mix([](const auto& h) { return h.canoe_lateral_area_m2(); }), 0.0);
  c.canoe_effective_draft_m = std::max(mix([](const auto& h) { return h.canoe_mhsd_m(); }), 0.0);
  // lpp.pb's yaw is bow to starboard with starboard down: the hull's own
  // leeway is the opposite (bow to windward positive).
  c.hull_yaw_asymmetry_rad = -row.yaw_rad();
  c.max_draft_m =
      flying ? std::max(row.tmax_m() - lift, 1e-3) : mix([](const auto& h) { return h.tmax_m(); });
  const double keel_angle = c.heel_rad - (ctx.run.keel_canted ? ctx.cant_rad : 0.0);
  double mhsd = MhsdAtHeel(ctx.lpp, ctx.heel_table, keel_angle);
  // Boards down (3.4.2, 3.4.3): the deepest of the keel and each board at
  // this heel (eqs 4.21-4.26 on the heeled flotation, lpp's
  // heel_appendage_wetting).
  if (heel_row < ctx.wetting.size()) {
    const auto& boards = ctx.wetting.Get(heel_row).board_mhsd_m();
    for (int i = 0; i < boards.size() && i < ctx.lpp.dimensioned_appendages_size(); ++i) {
      const auto& d = ctx.lpp.dimensioned_appendages(i);
      if (!d.retractable() || ctx.run.boards_down) mhsd = std::max(mhsd, boards[i]);
    }
  }
  c.effective_draft_m = std::max(mhsd - lift, 1e-3);
  for (const Source& s : sources) {
    if (s.from == Source::kStripped && s.kind == AppendageKind::kKeel) {
      const orc::v1::Appendage& k = ctx.lpp.appendages(s.index);
      c.keel_root_depth_m =
          DepthBelow(row.plane(), 0.5 * (k.x_forward_m() + k.x_aft_m()), k.z_root_m()) - lift;
      if (flying) c.keel_root_depth_m = std::max(c.keel_root_depth_m, 0.0);
      break;
    }
  }
  for (const Source& s : sources) {
    if (s.from != Source::kDimensioned) continue;
    const orc::v1::DimensionedAppendage& d = ctx.lpp.dimensioned_appendages(s.index);
    if (d.kind() == orc::v1::APPENDAGE_KIND_CANARD ||
        d.kind() == orc::v1::APPENDAGE_KIND_DAGGERBOARD) {
      c.canard_root_depth_m = std::max(DepthBelow(row.plane(), d.x_m(), d.root_z_m()) - lift, 0.0);
    }
  }
  for (const Source& s : sources)
    c.appendages.push_back(AppendageAt(ctx, s, row, heel_row, lift - ctx.sinkage_m));
  return c;
}

}  // namespace

std::vector<VolumeRow> VolumeRowsOf(const orc::v1::Lpp& lpp) {
  std::vector<VolumeRow> rows;
  if (lpp.volume_table_size() < 2) return rows;
  const double v0 = lpp.volume_table(0).volume_m3();
  double last = 1;
  for (int k = 1; k < lpp.volume_table_size(); ++k) {
    const double f = lpp.volume_table(k).volume_m3() / v0;
    if (!(f > 0 && f < last)) continue;
    rows.push_back({k, f});
    last = f;
  }
  return rows;
}

HydroParameters HydroParametersFrom(const orc::v1::Lpp& lpp, const orc::v1::Boat& boat,
                                    const orc::v1::RigAnalysis& rig, const HydroRun& run) {
  HydroParameters p;
  ApplyBoat(boat, rig, run, &p);
  p.full_foiling = run.full_foiling;
  if (lpp.heel_table_size() == 0) {
    throw InputError("lpp.pb: heel_table: empty — expected the hull at the heel angles of the VPP");
  }
  const orc::v1::WaterBallastCondition& wb = lpp.stability().water_ballast();
  if (run.water_ballast &&
      (wb.heel_table_size() != lpp.heel_table_size() ||
       wb.heel_appendage_wetting_size() != lpp.heel_appendage_wetting_size())) {
    throw InputError(
        "lpp.pb: stability.water_ballast.heel_table: " + std::to_string(wb.heel_table_size()) +
        " rows — expected " + std::to_string(lpp.heel_table_size()) +
        ", the heel table at the heavier displacement with the tank full (3.4.4)");
  }
  const HeelRows& heel_table = run.water_ballast ? wb.heel_table() : lpp.heel_table();
  const orc::v1::Hydrostatics& sailing = run.water_ballast ? wb.sailing_trim() : lpp.sailing_trim();
  const orc::v1::Hydrostatics& upright = heel_table.Get(0);
  p.displacement_kg =
      run.water_ballast ? wb.displacement_kg() : lpp.sailing_trim().displacement_kg();
  const bool strut = p.propeller.installation == PropellerInstallation::kStrutDrive;
  const std::vector<Source> sources = Sources(lpp, strut);
  for (const Source& s : sources) {
    const std::string name = s.from == Source::kStripped
                                 ? lpp.appendages(s.index).name()
                                 : lpp.dimensioned_appendages(s.index).name();
    p.appendages.push_back({name, s.kind});
  }
  if (strut) {
    for (const orc::v1::Appendage& a : lpp.appendages()) {
      if (a.kind() == orc::v1::APPENDAGE_KIND_SKEG) p.propeller.skeg_area_m2 += a.wetted_area_m2();
    }
  }

  Context ctx{lpp, run, heel_table,
              run.water_ballast ? wb.heel_appendage_wetting() : lpp.heel_appendage_wetting()};
  // The sinkage of the heavier trim at the middle of the waterline (the
  // appendages' stations are near it).
  const auto sink_at = [&](double x) {
    const orc::v1::Plane& a = sailing.plane();
    const orc::v1::Plane& b = lpp.sailing_trim().plane();
    return (a.height_m() + a.slope() * x) - (b.height_m() + b.slope() * x);
  };
  if (run.water_ballast) {
    ctx.sinkage_m = sink_at(0.5 * (lpp.sailing_trim().x_waterline_forward_m() +
                                   lpp.sailing_trim().x_waterline_aft_m()));
  }
  if (run.keel_canted) ctx.cant_rad = lpp.stability().movable_ballast().cant_rad();
  for (const auto& d : lpp.dimensioned_appendages()) {
    if (d.kind() == orc::v1::APPENDAGE_KIND_TWIN_KEEL) ctx.tip_depth_m = d.depth_tip_m();
  }
  if (ctx.tip_depth_m == 0) ctx.tip_depth_m = lpp.draft().dhk0_m();

  // Foils: their geometry (3.5.1), lift inboard and up, and the volume rows.
  for (const Source& s : sources) {
    if (s.kind != AppendageKind::kFoil) continue;
    const orc::v1::DimensionedAppendage& d = lpp.dimensioned_appendages(s.index);
    FoilGeometry f;
    f.name = d.name();
    f.area_m2 = d.projected_area_m2();
    f.span_m = d.projected_span_m();
    f.normal_z = f.area_m2 > 0 ? std::clamp(d.horizontal_area_m2() / f.area_m2, 0.0, 1.0) : 1.0;
    f.normal_y = -std::sqrt(1 - f.normal_z * f.normal_z);
    f.centre_y_m = d.lateral_arm_m();
    f.centre_z_m = -0.5 * d.depth_tip_m();
    p.foils.push_back(f);
  }
  std::vector<const orc::v1::Hydrostatics*> volumes = {nullptr};
  if (!p.foils.empty() && !run.water_ballast) {
    for (const VolumeRow& v : VolumeRowsOf(lpp)) {
      p.buoyancy_fraction.push_back(v.fraction);
      volumes.push_back(&lpp.volume_table(v.row));
    }
  }
  for (size_t v = 0; v < volumes.size(); ++v) {
    for (int h = 0; h < heel_table.size(); ++h) {
      const orc::v1::Hydrostatics& row = heel_table.Get(h);
      if (v == 0) p.heel_rad.push_back(row.plane().heel_rad());
      const orc::v1::Hydrostatics* vol = volumes[v];
      const double lift = vol ? upright.tc_m() - vol->tc_m() : 0.0;
      p.conditions.push_back(ConditionAt(ctx, sources, row, h, vol,
                                         vol ? lpp.volume_table(0) : upright,
                                         p.buoyancy_fraction[v], lift, false));
    }
  }
  // Flying (3.5.3): the lowest volume's hull (its quantities are not used
  // with the hull out of the water), raised until the canoe body just clears
  // the water, the lowest flight that keeps it out: the appendages and
  // foils wet only below there (3.5.1). The text gives no ride height; a
  // higher one would only wet less.
  if (run.full_foiling && volumes.size() > 1) {
    for (int h = 0; h < heel_table.size(); ++h) {
      const orc::v1::Hydrostatics& row = heel_table.Get(h);
      p.flying.push_back(ConditionAt(ctx, sources, row, h, volumes.back(), lpp.volume_table(0),
                                     p.buoyancy_fraction.back(), row.tc_m(), true));
    }
  }

  const orc::v1::Transom& t = lpp.transom();
  if (t.present()) {
    TransomData& d = p.transom;
    d.present = true;
    // Heights above the sailing waterplane, of the heavier trim's with the
    // tank full (sunk there by sink).
    const double sink = run.water_ballast ? sink_at(t.x_m()) : 0.0;
    d.lower_edge_height_m = t.z_tran_m() - sink;
    d.profile_height_m = t.h_tprof_m() - sink;
    d.overhang_m = std::max(t.overhang_m(), 0.0);
    d.ams1_m2 = sailing.ams1_m2();
    for (double h : t.area_height_m()) d.area_height_m.push_back(h - sink);
    d.area_m2.assign(t.area_m2().begin(), t.area_m2().end());
    d.crew_mass_kg = lpp.sailing_trim_weights().crew_default_kg();
    // GML = BML - BG, BG being a small fraction of BML for a yacht.
    d.gml_m = upright.bml_m();
    d.lcf_to_transom_m = std::max(t.x_m() - sailing.lcf_m(), 0.0);
  }

  GyradiusInputs& g = p.gyradius;
  g.lcg_x_m = lpp.sailing_trim_weights().lcg_m();
  g.loa_m = lpp.hull().loa_m();
  if (lpp.hull().hbi_m() > 0) g.hbi_m = lpp.hull().hbi_m();
  return p;
}

void ApplyBoat(const Boat& boat, const orc::v1::RigAnalysis& rig, const HydroRun& run,
               HydroParameters* p) {
  p->propeller = Propeller(boat.propeller());
  p->material = Material(boat.construction().hull());
  p->keel_trim_tab = boat.appendages().keel_trim_tab();
  if (boat.appendages().has_centreboard()) {
    const auto& cb = boat.appendages().centreboard();
    p->centreboard = {cb.ecm_m(), cb.cbtc_m(), cb.cbmc_m(), cb.cbrc_m()};
  }
  Configuration(boat, run, p);

  GyradiusInputs& g = p->gyradius;
  const orc::v1::RigWeights& w = rig.weights();
  g.mast_measured = w.mast_measured();
  g.mast_rigging_kg = w.mast_rigging_weight_kg();
  g.mast_rigging_vcg_m = w.mast_rigging_vcg_m();
  g.default_mast_rigging_kg = w.default_mast_weight_kg() + w.default_rigging_weight_kg();
  g.default_mast_rigging_vcg_m = g.default_mast_rigging_kg > 0
                                     ? (w.default_mast_weight_kg() * w.default_mast_vcg_m() +
                                        w.default_rigging_weight_kg() * w.default_rigging_vcg_m()) /
                                           g.default_mast_rigging_kg
                                     : 0;
  g.hbi_m = rig.hbi_m();
  const auto& stays = boat.rig().stays();
  g.spreader_sets = boat.rig().spreader_sets();
  g.inner_forestays = Adjustable(stays.inner_forestay()) ? 1 : 0;
  g.running_backstay_pairs = stays.running_backstay_pairs();
  g.mizzen = boat.rig().has_mizzen();
  const auto& c = boat.construction();
  g.forward_accommodation = c.forward_accommodation();
  g.carbon_rudder = c.carbon_rudder();
  g.light_lifelines = c.light_lifelines();
  g.cruiser_racer_division = boat.identity().division() == orc::v1::DIVISION_CRUISER_RACER;
  g.cruiser_racer_appendix1 = boat.identity().cruiser_racer_appendix1();
  g.sail_area_m2 = rig.rated_areas().main_m2() + rig.rated_areas().jib_m2();
  g.anchor_chain_kg = c.anchor_chain_mass_kg();
  g.anchor_chain_x_m = c.anchor_chain_x_m();
}

}  // namespace orc::hydro
