#include "lib/lpp/lpp.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/lpp/bulb_wing.h"
#include "lib/lpp/dimensioned_appendages.h"
#include "lib/lpp/draft.h"
#include "lib/lpp/flotation.h"
#include "lib/lpp/freeboards.h"
#include "lib/lpp/hydrostatics.h"
#include "lib/lpp/lengths.h"
#include "lib/lpp/lpp_steps.h"
#include "lib/lpp/movable_ballast.h"
#include "lib/lpp/sailing_trim.h"
#include "lib/lpp/stability.h"
#include "lib/lpp/strips.h"
#include "lib/lpp/transom.h"

namespace orc::lpp {
namespace {

using hull::Point3;
using hull::Waterplane;

constexpr int kTrimIterations = 8;
constexpr double kRm25Tolerance = 1e-7;  // relative

std::string Metres(double v) { return FormatNumber(std::round(v * 1e4) / 1e4) + " m"; }

// The measurement plane must float the hull without putting the sheer of
// the canoe body under water.
void CheckFloats(const HullModel& model, const Waterplane& plane, const LppInputs& inputs,
                 const std::string& hull_file) {
  const std::string what = inputs.freeboard_forward_m
                               ? "the freeboards " + Metres(*inputs.freeboard_forward_m) +
                                     " forward and " + Metres(*inputs.freeboard_aft_m) + " aft (" +
                                     inputs.source + ")"
                               : "the offsets' Z = 0 plane";
  const hull::Immersion canoe = hull::ImmerseBody(model.geometry(), 0, plane, {}, model.sums());
  if (!(canoe.volume > 0)) {
    throw InputError(hull_file, 0,
                     what +
                         " put the waterline below the hull (no immersed volume) — "
                         "expected freeboards less than the sheer's height above the keel");
  }
  for (const hull::SectionStation& st : model.geometry().stations) {
    if (st.clipped_whole) continue;
    bool canoe_here = false;
    for (const hull::Piece& p : st.pieces) canoe_here = canoe_here || p.body == 0;
    if (!canoe_here) continue;
    const double sheer = std::min(st.sheer_starboard.z, st.sheer_port.z);
    const double water = plane.Offset(st.x);
    if (water > sheer) {
      throw InputError(
          hull_file, st.source_line,
          what + " put the sheer of station " + std::to_string(st.number) + " (x " + Metres(st.x) +
              ") " + Metres(water - sheer) +
              " under water — expected freeboards that leave the sheer above the water");
    }
  }
}

// The light ship's LCG in measurement trim: on the normal to the trimmed
// waterplane through the centre of buoyancy.
double LightShipLcg(const orc::v1::Hydrostatics& h, const Waterplane& plane, double vcg) {
  return h.lcb_m() + plane.slope * (h.vcb_m() - vcg);
}

double DeepestDraft(const Flotation& f) {
  double d = f.canoe.max_depth;
  for (const hull::Immersion& a : f.appendages) d = std::max(d, a.max_depth);
  return d;
}

std::vector<double> Heels(double from, double to, double step) {
  std::vector<double> out;
  const int n = int(std::lround((to - from) / step));
  for (int i = 0; i <= n; ++i) out.push_back(from + (to - from) * i / n);
  return out;
}

int KeelBody(const hull::HullGeometry& g) {
  for (size_t b = 0; b < g.bodies.size(); ++b) {
    if (g.bodies[b].kind == hull::BodyKind::kKeel) return int(b);
  }
  return -1;
}

// The heel table's rows for a loading: at each heel of the grid the free
// trim flotation described, with the wetting and board MHSD of every
// dimensioned appendage of lpp (already described).
void AddHeelRows(const HullModel& model, const DescribeContext& cs, const Waterplane& upright,
                 const Loading& loading, const std::vector<PlacedAppendage>& placed,
                 const LppOptions& options, const orc::v1::LppRules& rules, const orc::v1::Lpp& lpp,
                 google::protobuf::RepeatedPtrField<orc::v1::Hydrostatics>* rows,
                 google::protobuf::RepeatedPtrField<orc::v1::AppendageWetting>* wetting) {
  const double mhsd_factor = rules.beam_depth().mhsd_factor();
  Waterplane p = upright;  // each heel's solve starts from the last's plane
  for (double heel : options.heel_table_rad) {
    RightingArmAt(model, p, loading, heel, &p);
    *rows->Add() = Describe(cs, p, &loading.g);
    const double btr = rows->Get(rows->size() - 1).btr();
    const Flotation fh = Float(model, p);
    orc::v1::AppendageWetting* wet = wetting->Add();
    for (size_t k = 0; k < placed.size(); ++k) {
      const PlacedAppendage& a = placed[k];
      wet->add_immersed_wetted_area_m2(
          ImmersedWettedArea(lpp.dimensioned_appendages(int(k)), a, p));
      wet->add_root_depth_m(a.ribbons.empty() ? 0.0
                                              : p.Depth(a.ribbons.front().leading_edge.front()));
      wet->add_board_mhsd_m(
          IsBoard(a.input.kind)
              ? mhsd_factor * ReducedDraft(CanoeSectionAt(fh, a.input.x_m), BoardDraft(a, p), btr)
              : 0.0);
    }
  }
}

// What the movable ballast's curves are computed on (after the stability
// of the sailing trim, whose crew arm places the water).
BallastContext BallastContextOf(const HullModel& model, const MeasurementTrim& measurement,
                                const SailingTrim& sailing, const LppOptions& options,
                                const orc::v1::Lpp& out) {
  return {&model,
          &sailing.loading,
          sailing.plane,
          measurement.loa_m,
          out.inputs().freeboard_aft_m(),
          out.stability().crew().carm_m(),
          options.rm_curve_step_rad,
          options.mesh_samples};
}

}  // namespace

HullModel StrippedHull(const orc::v1::Hull& hull, const std::string& hull_file,
                       const LppOptions& options, const orc::v1::LppRules& rules,
                       std::vector<std::string>* warnings) {
  HullModel model(hull::BuildGeometry(hull, rules.stripping(), hull_file, warnings),
                  options.mesh_samples);
  if (model.geometry().StationsOf(0).size() < 2) {
    throw InputError(hull_file, 0,
                     "appendage stripping leaves no canoe body (fewer than 2 stations) — "
                     "expected a hull; check the point codes 14 and 16");
  }
  return model;
}

MeasurementTrim FloatMeasurementTrim(const HullModel& model, const orc::v1::Hull& hull,
                                     const std::string& hull_file, const LppInputs& inputs,
                                     const orc::v1::LppRules& rules, orc::v1::Lpp* out,
                                     std::vector<std::string>* warnings) {
  const hull::HullGeometry& geometry = model.geometry();
  MeasurementTrim m;
  m.loa_m = hull.header().loa_m();
  if (!(m.loa_m > 0)) m.loa_m = geometry.stations.back().x - geometry.stations.front().x;

  m.freeboards = FindFreeboardStations(hull, geometry);
  const FreeboardStations& fbs = m.freeboards;
  m.plane = Waterplane::Level(0);
  orc::v1::MeasurementInputs* echo = out->mutable_inputs();
  if (inputs.freeboard_forward_m) {
    if (!fbs.found) {
      throw InputError(hull_file, 4,
                       "the freeboards need freeboard stations — no station is coded 1 "
                       "and 2 (SCD) and header lines 2-3 give no positions");
    }
    m.plane = MeasurementPlane(fbs, *inputs.freeboard_forward_m, *inputs.freeboard_aft_m);
    echo->set_freeboard_source(orc::v1::VALUE_SOURCE_MEASURED);
  } else {
    echo->set_freeboard_source(orc::v1::VALUE_SOURCE_OFFSETS);
    if (!inputs.defaults) {
      warnings->push_back(inputs.source + ": no freeboards: the hull floats at the offsets' Z = 0");
    }
  }
  CheckFloats(model, m.plane, inputs, hull_file);
  if (fbs.found) {
    echo->set_freeboard_forward_m(fbs.sheer_forward_z - m.plane.Offset(fbs.x_forward));
    echo->set_freeboard_aft_m(fbs.sheer_aft_z - m.plane.Offset(fbs.x_aft));
  }
  const double rho_m = inputs.measurement_water_density_kgm3;
  echo->set_measurement_water_density_kgm3(rho_m);
  echo->set_sportboat(inputs.sportboat);
  if (inputs.declared_crew_kg) echo->set_declared_crew_kg(*inputs.declared_crew_kg);

  m.lsm0_m = Lsm0(model, m.plane, rules.lengths());
  out->set_lsm0_m(m.lsm0_m);
  m.context = DescribeContext{&model, &rules, m.lsm0_m, rho_m, m.loa_m, true};
  *out->mutable_measurement_trim() = Describe(m.context, m.plane);
  const orc::v1::Hydrostatics& mt = out->measurement_trim();
  if (geometry.Count(hull::BodyKind::kKeel) == 0 &&
      mt.tc_m() > rules.stripping().unstripped_draft_bwl() * mt.bwl_m()) {
    warnings->push_back(
        hull_file + ": no keel was stripped, yet the canoe body draws Tc " + Metres(mt.tc_m()) +
        " on a BWL of " + Metres(mt.bwl_m()) +
        " — a keel faired into the hull? Point code 16 forces a clip, 12 prevents one");
  }
  return m;
}

LightShipCg FindLightShipCg(const HullModel& model, const MeasurementTrim& measurement,
                            const LppInputs& inputs, orc::v1::Lpp* out) {
  const orc::v1::Hydrostatics& mt = out->measurement_trim();
  const Waterplane& plane_m = measurement.plane;
  const double mass_m = mt.displacement_kg();
  orc::v1::MeasurementInputs* echo = out->mutable_inputs();
  LightShipCg light;
  light.inclined = !inputs.inclining.empty() || inputs.measured_rm1_nm.has_value();
  light.km_m = MetacentreZ(model, plane_m, mt.volume_m3());
  light.g = Point3{mt.lcb_m(), 0, plane_m.Offset(mt.lcb_m())};
  if (light.inclined) {
    const double gm =
        !inputs.inclining.empty()
            ? InclinedGm(inputs.inclining, mass_m)
            : *inputs.measured_rm1_nm / (mass_m * units::kGravity * std::sin(units::Radians(1)));
    if (!(gm > 0)) {
      throw InputError(inputs.source, 0,
                       "the inclining test gives GM " + Metres(gm) +
                           " — expected a positive GM (heel to the side the weight moved)");
    }
    light.g.z = light.km_m - gm;
    echo->set_vcg_source(orc::v1::VALUE_SOURCE_MEASURED);
    echo->set_inclining_gm_m(gm);
    echo->set_inclining_readings(int(inputs.inclining.size()));
  } else {
    echo->set_vcg_source(orc::v1::VALUE_SOURCE_DEFAULT);
  }
  light.g.x = LightShipLcg(mt, plane_m, light.g.z);
  return light;
}

SailingTrim FloatSailingTrim(const HullModel& model, const orc::v1::Hull& hull,
                             const MeasurementTrim& measurement, const LppInputs& inputs,
                             const orc::v1::LppRules& rules, LightShipCg* light,
                             orc::v1::Lpp* out) {
  const hull::HullGeometry& geometry = model.geometry();
  const orc::v1::Hydrostatics& mt = out->measurement_trim();
  const Waterplane& plane_m = measurement.plane;
  const double lsm0 = measurement.lsm0_m;
  const double mass_m = mt.displacement_kg();
  const double rho_s = rules.trim().sea_water_density_kgm3();
  const auto& tr = rules.trim();
  SailingTrim s;
  s.context = measurement.context;
  s.context.density_kgm3 = rho_s;
  s.x_mast_m = inputs.mast_x_m ? *inputs.mast_x_m : hull.header().sfbi_m();
  s.sail_area_m2 =
      inputs.sails.upwind_area_m2 > 0
          ? inputs.sails.upwind_area_m2
          : inputs.sails.mainsail_area_m2 + inputs.sails.jib_area_m2 + inputs.sails.mizzen_area_m2;
  const double x_sails = tr.mswl_lsm0() * lsm0 + mt.lcb_m();
  s.x_hbi_m = s.x_mast_m > 0 ? s.x_mast_m : x_sails;
  const double hbi_measurement = SheerZ(geometry, s.x_hbi_m) - plane_m.Offset(s.x_hbi_m);
  double rm25 = 0, dhk = mt.tmax_m();
  s.plane = plane_m;
  double top_volume = 0;
  {
    double low, high;
    model.HeightRange(0, 0, &low, &high);
    top_volume = Float(model, Waterplane::Level(high)).volume;
  }
  Waterplane heeled;
  for (int it = 0; it < kTrimIterations; ++it) {
    const LightShip light_ship{mass_m, light->g, lsm0, mt.lcb_m(), plane_m};
    s.weights = SailingTrimWeights(light_ship, inputs.sails, rm25, hbi_measurement, dhk, tr);
    s.loading = {
        s.weights.displacement_kg() / rho_s, {s.weights.lcg_m(), 0, s.weights.vcg_m()}, rho_s};
    if (s.loading.volume_m3 >= top_volume) {
      throw InputError(inputs.source, 0,
                       "the sailing displacement " +
                           FormatNumber(std::round(s.weights.displacement_kg())) +
                           " kg needs more than the hull's whole volume — expected a "
                           "lighter boat or a bigger hull");
    }
    const Equilibrium eq = SolveFreeTrim(model, Waterplane{0, s.plane.slope, s.plane.height_m},
                                         s.loading.volume_m3, s.loading.g);
    s.plane = eq.flotation.plane;
    dhk = DeepestDraft(eq.flotation);
    if (!light->inclined) {
      // eq 4.33, and back from the sailing VCG to the light ship's.
      const double hbi_s = SheerZ(geometry, s.x_hbi_m) - s.plane.Offset(s.x_hbi_m);
      s.default_rm =
          DefaultRmTrim(model, s.plane, s.loading, Describe(s.context, s.plane), s.sail_area_m2,
                        s.sail_area_m2 > 0 ? inputs.sails.ce_height_m : 0.0, hbi_s, dhk,
                        inputs.sportboat, rules.stability());
      double others = 0;
      for (int w = 1; w < s.weights.weights_size(); ++w) {
        others += s.weights.weights(w).mass_kg() * s.weights.weights(w).z_m();
      }
      light->g.z = (s.weights.displacement_kg() * s.default_rm.vcg_m() - others) / mass_m;
      light->g.x = LightShipLcg(mt, plane_m, light->g.z);
    }
    // From the last iteration's plane at 25 deg, once there is one.
    const double next =
        RightingArmAt(model, it > 0 ? heeled : s.plane, s.loading, units::Radians(25), &heeled) *
        s.loading.volume_m3 * rho_s * units::kGravity;
    const bool settled = std::fabs(next - rm25) <= kRm25Tolerance * std::fabs(next);
    rm25 = next;
    if (settled && it > 0) break;
  }
  *out->mutable_sailing_trim_weights() = s.weights;
  *out->mutable_sailing_trim() = Describe(s.context, s.plane, &s.loading.g);
  return s;
}

std::vector<PlacedAppendage> DescribeDraft(const HullModel& model, const orc::v1::Hull& hull,
                                           const SailingTrim& sailing, const LppInputs& inputs,
                                           const orc::v1::LppRules& rules, orc::v1::Lpp* out) {
  const hull::HullGeometry& geometry = model.geometry();
  const orc::v1::Hydrostatics& hs = out->sailing_trim();
  const Waterplane& plane_s = sailing.plane;
  const Flotation fs = Float(model, plane_s);
  orc::v1::EffectiveDraft* draft = out->mutable_draft();
  const HullKeelDraft hk = MhsdOfHullAndKeel(fs, hs.btr(), rules.beam_depth());
  draft->set_mhsd_hull_keel_m(hk.mhsd_m);
  draft->set_trmax_m(hk.trmax_m);
  draft->set_mhsd_station_x_m(hk.x_m);
  std::vector<DimensionedAppendageInput> dxt = inputs.appendages;
  if (hull.has_double_rudder_line() && hull.double_rudder().y_offset_m() != 0) {
    dxt.push_back(FromDoubleRudder(hull.double_rudder()));
  }
  std::vector<PlacedAppendage> placed = PlaceAppendages(model, dxt);
  double mhsd_cb = 0;
  for (const PlacedAppendage& a : placed) {
    if (!IsBoard(a.input.kind)) continue;
    // eq 4.21-4.25: S at the board, DEF its tip's depth with the board down.
    const double xy1 =
        ReducedDraft(CanoeSectionAt(fs, a.input.x_m), BoardDraft(a, plane_s), hs.btr());
    mhsd_cb = std::max(mhsd_cb, rules.beam_depth().mhsd_factor() * xy1);
  }
  draft->set_mhsd_centreboard_m(mhsd_cb);
  ApplyBulbWing(geometry, KeelBody(geometry), plane_s, rules.bulb_wing(), draft);
  draft->set_dhka_m(hs.tmax_m());
  draft->set_rm4_m(rules.stability().rm4_factor() * hs.tmax_m());  // eq 4.29
  return placed;
}

std::vector<orc::v1::Appendage> DescribeAppendagesAndTransom(
    const HullModel& model, const MeasurementTrim& measurement, const SailingTrim& sailing,
    const std::vector<PlacedAppendage>& placed, const orc::v1::LppRules& rules, orc::v1::Lpp* out) {
  const double lsm0 = measurement.lsm0_m, lsm1 = out->sailing_trim().lengths().lsm1_m();
  *out->mutable_transom() = DescribeTransom(model, sailing.plane, lsm0, lsm1, rules);
  std::vector<orc::v1::Appendage> apps =
      DescribeAppendages(model, sailing.plane, lsm1, rules.strips());
  for (const orc::v1::Appendage& a : apps) {
    *out->add_appendages() = a;
    *out->mutable_measurement_trim()->add_appendage_states() =
        AppendageAt(model, a, measurement.plane);
    *out->mutable_sailing_trim()->add_appendage_states() = AppendageAt(model, a, sailing.plane);
  }
  for (const PlacedAppendage& a : placed) {
    *out->add_dimensioned_appendages() = DescribeDimensioned(a, sailing.plane, rules.beam_depth());
  }
  return apps;
}

void DescribeStability(const HullModel& model, const MeasurementTrim& measurement,
                       const LightShipCg& light, const SailingTrim& sailing,
                       const LppInputs& inputs, const LppOptions& options,
                       const orc::v1::LppRules& rules, orc::v1::Lpp* out,
                       std::vector<std::string>* warnings) {
  const hull::HullGeometry& geometry = model.geometry();
  const orc::v1::Hydrostatics& mt = out->measurement_trim();
  const orc::v1::Hydrostatics& hs = out->sailing_trim();
  const orc::v1::SailingTrim& trim = sailing.weights;
  const Waterplane& plane_s = sailing.plane;
  const Loading& loading = sailing.loading;
  const double lsm0 = measurement.lsm0_m, lsm1 = hs.lengths().lsm1_m();
  orc::v1::Stability* stab = out->mutable_stability();
  const double weight_s = trim.displacement_kg() * units::kGravity;
  stab->set_km_m(light.km_m);
  stab->set_vcg_measurement_m(light.g.z);
  stab->set_lcg_measurement_m(light.g.x);
  stab->set_gm_measurement_m(light.km_m - light.g.z);
  stab->set_gm_sailing_m(MetacentreZ(model, plane_s, loading.volume_m3) - loading.g.z);
  if (!(stab->gm_sailing_m() > 0)) {
    warnings->push_back("sailing trim GM " + Metres(stab->gm_sailing_m()) +
                        " is not positive: the boat is "
                        "unstable upright");
  }
  const std::vector<double> heels = Heels(0, units::kPi, options.rm_curve_step_rad);
  std::vector<Waterplane> planes;
  const std::vector<orc::v1::RightingArm> curve =
      RightingArmCurve(model, plane_s, loading, heels, warnings, &planes);
  for (const auto& r : curve) *stab->add_curve() = r;
  stab->set_lps_rad(LimitOfPositiveStability(model, plane_s, loading, curve, &planes));
  auto rm_at = [&](double deg) {  // from the curve's planes around deg
    const double heel = units::Radians(deg);
    return RightingArmAt(model, CurveStart(curve, planes, plane_s, heel), loading, heel) * weight_s;
  };
  stab->set_rm1_nm(rm_at(1));
  stab->set_rm25_nm(rm_at(25));
  for (const auto& r : curve) {
    if (r.gz_m() > stab->gz_max_m()) {
      stab->set_gz_max_m(r.gz_m());
      stab->set_heel_gz_max_rad(r.heel_rad());
    }
  }
  const double crew_kg =
      inputs.declared_crew_kg ? *inputs.declared_crew_kg : trim.crew_default_kg();
  const double crewl = rules.trim().crewl_lsm0() * lsm0 + mt.lcb_m();
  *stab->mutable_crew() = CrewRighting(geometry, crew_kg, lsm0, crewl, inputs, rules.stability());
  *stab->mutable_rmv() =
      RmvTerms(trim.displacement_kg(), lsm1, hs.b_m(), hs.ams1_m2(), rules.stability());
  if (!light.inclined || sailing.sail_area_m2 > 0) {
    orc::v1::DefaultRm default_rm = sailing.default_rm;
    if (light.inclined) {
      // The default RM for comparison, at the measured VCG.
      const double hbi_s = SheerZ(geometry, sailing.x_hbi_m) - plane_s.Offset(sailing.x_hbi_m);
      const double ha = HeelingArm(inputs.sails.ce_height_m, hbi_s, hs.tmax_m(), rules.stability());
      default_rm.set_rm1_nm(DefaultRm1(hs.btr(), hs.volume_m3(), hs.lengths().imsl_m(),
                                       sailing.sail_area_m2, ha, hs.b_m(), trim.displacement_kg(),
                                       rules.stability()));
      default_rm.set_heeling_arm_m(ha);
      default_rm.set_sail_area_m2(sailing.sail_area_m2);
    }
    *stab->mutable_default_rm() = default_rm;
  }
}

void DescribeMovableBallast(const HullModel& model, const MeasurementTrim& measurement,
                            const SailingTrim& sailing, const LppInputs& inputs,
                            const LppOptions& options, const orc::v1::LppRules& rules,
                            orc::v1::Lpp* out, std::vector<std::string>* warnings) {
  if (inputs.water_ballast.empty() && !inputs.canting_keel) return;
  const orc::v1::Appendage* keel = nullptr;
  for (const auto& a : out->appendages()) {
    if (a.kind() == orc::v1::APPENDAGE_KIND_KEEL) keel = &a;
  }
  if (inputs.canting_keel && keel == nullptr &&
      (!inputs.canting_keel->pivot_z_m || !inputs.canting_keel->bulb_cg_z_m)) {
    throw InputError(inputs.source, 0,
                     "the canting keel's pivot and bulb centre default to the keel of the "
                     "offsets, but no keel was stripped — expected pivot_z_m and "
                     "bulb_cg_depth_m in the boat file");
  }
  orc::v1::Stability* stab = out->mutable_stability();
  const BallastContext bc = BallastContextOf(model, measurement, sailing, options, *out);
  *stab->mutable_movable_ballast() =
      BallastedStabilityOf(bc, inputs, keel, rules.stability(), warnings);
}

void BuildVppTables(const HullModel& model, const SailingTrim& sailing,
                    const std::vector<orc::v1::Appendage>& appendages,
                    const std::vector<PlacedAppendage>& placed, const LppOptions& options,
                    const orc::v1::LppRules& rules, orc::v1::Lpp* out) {
  DescribeContext cs = sailing.context;
  cs.appendages = &appendages;
  const Loading& sailing_loading = sailing.loading;
  AddHeelRows(model, cs, sailing.plane, sailing_loading, placed, options, rules, *out,
              out->mutable_heel_table(), out->mutable_heel_appendage_wetting());
  // Foiling yachts get the heel table at every volume too (3.5.2).
  bool foils = false;
  for (const PlacedAppendage& a : placed) {
    foils = foils || a.input.kind == orc::v1::APPENDAGE_KIND_FOIL ||
            a.input.kind == orc::v1::APPENDAGE_KIND_DSS;
  }
  const double v_top = sailing_loading.volume_m3, v_low = 0.5 * out->measurement_trim().volume_m3();
  Waterplane start = sailing.plane;
  for (int k = 0; k < options.volume_rows; ++k) {
    Loading light = sailing_loading;
    light.volume_m3 = v_top + (v_low - v_top) * k / (options.volume_rows - 1);
    const Equilibrium eq = SolveFreeTrim(model, start, light.volume_m3, sailing_loading.g);
    start = eq.flotation.plane;
    *out->add_volume_table() = Describe(cs, start);
    if (!foils) continue;
    for (double heel : options.heel_table_rad) {
      Waterplane p;
      RightingArmAt(model, start, light, heel, &p);
      *out->add_heel_volume_table() = Describe(cs, p, &sailing_loading.g);
    }
  }
}

void DescribeWaterBallast(const HullModel& model, const MeasurementTrim& measurement,
                          const SailingTrim& sailing,
                          const std::vector<orc::v1::Appendage>& appendages,
                          const std::vector<PlacedAppendage>& placed, const LppInputs& inputs,
                          const LppOptions& options, const orc::v1::LppRules& rules,
                          orc::v1::Lpp* out, std::vector<std::string>* warnings) {
  if (inputs.water_ballast.empty()) return;
  orc::v1::Stability* stab = out->mutable_stability();
  const BallastContext bc = BallastContextOf(model, measurement, sailing, options, *out);
  const BallastedLoading full = LoadBallast(bc, inputs, nullptr, rules.stability(), {true, true});
  orc::v1::WaterBallastCondition* wb = stab->mutable_water_ballast();
  const double rho = sailing.loading.density_kgm3;
  wb->set_water_kg(full.water_kg);
  wb->set_x_m(full.water.x);
  wb->set_z_m(full.water.z);
  wb->set_arm_m(-full.water.y);
  wb->set_displacement_kg(full.loading.volume_m3 * rho);
  const Equilibrium upright =
      SolveFreeTrim(model, sailing.plane, full.loading.volume_m3, full.loading.g);
  DescribeContext cs = sailing.context;
  cs.appendages = &appendages;
  *wb->mutable_sailing_trim() = Describe(cs, upright.flotation.plane, &full.loading.g);
  AddHeelRows(model, cs, upright.flotation.plane, full.loading, placed, options, rules, *out,
              wb->mutable_heel_table(), wb->mutable_heel_appendage_wetting());
  const std::vector<double> heels = Heels(0, units::kPi, options.rm_curve_step_rad);
  for (const auto& r :
       RightingArmCurve(model, upright.flotation.plane, full.loading, heels, warnings)) {
    *wb->add_curve() = r;
  }
  bool fresh = false;
  for (const WaterBallastInput& w : inputs.water_ballast) fresh = fresh || w.fresh_water;
  if (fresh) {
    const BallastedLoading centred =
        LoadBallast(bc, inputs, nullptr, rules.stability(), {true, false});
    for (const auto& r :
         RightingArmCurve(model, upright.flotation.plane, centred.loading, heels, warnings)) {
      *wb->add_centreline_curve() = r;
    }
  }
  const orc::v1::Hydrostatics& h = wb->sailing_trim();
  *wb->mutable_rmv() = RmvTerms(wb->displacement_kg(), h.lengths().lsm1_m(), h.b_m(), h.ams1_m2(),
                                rules.stability());
}

void DescribeDimensions(const HullModel& model, const MeasurementTrim& measurement,
                        const SailingTrim& sailing, orc::v1::Lpp* out) {
  const hull::HullGeometry& geometry = model.geometry();
  const FreeboardStations& fbs = measurement.freeboards;
  const Waterplane& plane_s = sailing.plane;
  orc::v1::HullDimensions* dims = out->mutable_hull();
  dims->set_loa_m(measurement.loa_m);
  dims->set_bmax_m(geometry.bmax_m);
  dims->set_stations(int(geometry.stations.size()));
  dims->set_x_forward_freeboard_m(fbs.x_forward);
  dims->set_x_aft_freeboard_m(fbs.x_aft);
  dims->set_sheer_forward_z_m(fbs.sheer_forward_z);
  dims->set_sheer_aft_z_m(fbs.sheer_aft_z);
  for (const auto& p : SheerTable(geometry, measurement.plane, plane_s)) *dims->add_sheer() = p;
  if (sailing.x_mast_m > 0) {
    dims->set_x_mast_m(sailing.x_mast_m);
    dims->set_hbi_m(SheerZ(geometry, sailing.x_mast_m) - plane_s.Offset(sailing.x_mast_m));
  }
  const double x_bow = geometry.stations.front().x, x_stern = geometry.stations.back().x;
  dims->set_freeboard_bow_m(SheerZ(geometry, x_bow) - plane_s.Offset(x_bow));
  dims->set_freeboard_stern_m(SheerZ(geometry, x_stern) - plane_s.Offset(x_stern));
}

LppResult RunLpp(const orc::v1::Hull& hull, const std::string& hull_file, const LppInputs& inputs,
                 const LppOptions& options, const orc::v1::LppRules& rules) {
  std::string why;
  if (!inputs.IsValid(&why)) throw InputError(inputs.source, 0, why);
  if (!options.IsValid(&why)) throw InputError("lpp options: " + why);
  LppResult result;
  orc::v1::Lpp* out = &result.lpp;
  std::vector<std::string>* warnings = &result.warnings;
  if (inputs.defaults) {
    warnings->push_back(
        "no boat file: the hull floats at the offsets' Z = 0 with the default inputs "
        "(no inclining test, so the VCG is the default RM's of 4.4.5; no sails; default crew)");
  }
  const HullModel model = StrippedHull(hull, hull_file, options, rules, warnings);
  const MeasurementTrim measurement =
      FloatMeasurementTrim(model, hull, hull_file, inputs, rules, out, warnings);
  LightShipCg light = FindLightShipCg(model, measurement, inputs, out);
  const SailingTrim sailing =
      FloatSailingTrim(model, hull, measurement, inputs, rules, &light, out);
  const std::vector<PlacedAppendage> placed =
      DescribeDraft(model, hull, sailing, inputs, rules, out);
  const std::vector<orc::v1::Appendage> appendages =
      DescribeAppendagesAndTransom(model, measurement, sailing, placed, rules, out);
  DescribeStability(model, measurement, light, sailing, inputs, options, rules, out, warnings);
  DescribeMovableBallast(model, measurement, sailing, inputs, options, rules, out, warnings);
  BuildVppTables(model, sailing, appendages, placed, options, rules, out);
  DescribeWaterBallast(model, measurement, sailing, appendages, placed, inputs, options, rules, out,
                       warnings);
  DescribeDimensions(model, measurement, sailing, out);
  return result;
}

}  // namespace orc::lpp
