#include "lib/hydro/hydro_model.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/hydro/foils.h"
#include "lib/hydro/friction.h"
#include "lib/hydro/propeller.h"
#include "lib/hydro/rules_tables.h"

namespace orc::hydro {
namespace {

// The scalar fields of a HullCondition, blended between conditions.
constexpr double HullCondition::*kScalarFields[] = {&HullCondition::heel_rad,
                                                    &HullCondition::buoyancy_fraction,
                                                    &HullCondition::canoe_volume_m3,
                                                    &HullCondition::volume_m3,
                                                    &HullCondition::lsm1_m,
                                                    &HullCondition::rrlsm4_m,
                                                    &HullCondition::rrlsm6_m,
                                                    &HullCondition::btr,
                                                    &HullCondition::beam_m,
                                                    &HullCondition::wetted_area_m2,
                                                    &HullCondition::lsm1_ratio_xya,
                                                    &HullCondition::lsm4_ratio_xya,
                                                    &HullCondition::lsm1_ratio_xyb,
                                                    &HullCondition::lsm4_ratio_xyb,
                                                    &HullCondition::x_max_section,
                                                    &HullCondition::lcb_fraction,
                                                    &HullCondition::lcf_fraction,
                                                    &HullCondition::cwpa,
                                                    &HullCondition::cm,
                                                    &HullCondition::canoe_lateral_area_m2,
                                                    &HullCondition::canoe_effective_draft_m,
                                                    &HullCondition::hull_yaw_asymmetry_rad,
                                                    &HullCondition::effective_draft_m,
                                                    &HullCondition::keel_root_depth_m,
                                                    &HullCondition::canard_root_depth_m,
                                                    &HullCondition::max_draft_m};
static_assert(sizeof(HullCondition) ==
                  sizeof(kScalarFields) / sizeof(kScalarFields[0]) * sizeof(double) +
                      sizeof(std::vector<AppendageCondition>),
              "every scalar of HullCondition is blended: list a new field in kScalarFields");

double MaterialFactor(HullMaterial m, const orc::v1::HydroMaterialLengthFactors& f) {
  switch (m) {
    case HullMaterial::kCarbon: return f.carbon();
    case HullMaterial::kLight: return f.light();
    case HullMaterial::kCored: return f.cored();
    case HullMaterial::kSolid: return f.solid();
  }
  return 1;
}

// The canoe and canard lift: zero for canard or trim-tab yachts (6.5).
bool HullLift(const HydroParameters& p) {
  return !(p.keel_trim_tab || p.canard.span_m > 0 ||
           p.configuration == InducedConfiguration::kCantingKeelCanard ||
           p.configuration == InducedConfiguration::kCantingKeelTwinDaggerboards);
}

HydroParameters Checked(const HydroParameters& p) {
  const std::string problem = ParametersProblem(p);
  if (!problem.empty()) throw InputError("hydro parameters: " + problem);
  return p;
}

}  // namespace

std::string HydroState::Problem() const {
  for (auto [name, v] : {std::pair{"speed_ms", speed_ms},
                         {"heel_rad", heel_rad},
                         {"side_force_n", side_force_n},
                         {"drive_force_n", drive_force_n},
                         {"tws_ms", tws_ms},
                         {"twa_rad", twa_rad},
                         {"foil_cl", foil_cl}}) {
    if (!std::isfinite(v)) return std::string(name) + ": not a finite number";
  }
  if (speed_ms < 0) return "speed_ms: " + FormatNumber(speed_ms) + " — expected zero or more";
  if (tws_ms < 0) return "tws_ms: " + FormatNumber(tws_ms) + " — expected zero or more";
  return "";
}

HydroModel::HydroModel(const HydroParameters& parameters, const orc::v1::Rules& rules)
    : p_(Checked(parameters)),
      rules_(rules.hydro()),
      imsl_coefficient_(rules.lpp().lengths().imsl_coefficient()),
      rho_(rules.hydro().viscous().water_density_kgm3()),
      nu_(rules.hydro().viscous().kinematic_viscosity_m2s()),
      length_factor_(MaterialFactor(parameters.material, rules.hydro().material_length())),
      surfaces_(rules.hydro().rr_surfaces()),
      composite_(rules.hydro().composite_length()),
      network_(rules.hydro().rr_network()),
      appendage_rr_(rules.hydro().appendage_residuary()),
      induced_(rules.hydro().induced(), rules.hydro().viscous().water_density_kgm3(),
               parameters.configuration, HullLift(parameters), parameters.canard),
      waves_(rules.hydro().waves(), rules.hydro().viscous().water_density_kgm3()) {
  RulesCheck(rho_ > 0, "viscous.water_density_kgm3", "expected > 0");
  RulesCheck(nu_ > 0, "viscous.kinematic_viscosity_m2s", "expected > 0");
  RulesCheck(length_factor_ > 0, "material_length", "expected positive factors");
  if (!(imsl_coefficient_ > 0)) {
    throw InputError("rules data: lpp.lengths.imsl_coefficient: expected > 0 (eq 6.67)");
  }

  strip_offset_.push_back(0);
  for (const AppendageCondition& a : p_.conditions.front().appendages) {
    strip_offset_.push_back(strip_offset_.back() + a.strips.size());
  }
  if (strip_offset_.back() > kMaxStrips) {
    throw InputError("hydro parameters: appendages: " + std::to_string(strip_offset_.back()) +
                     " strips — expected at most " + std::to_string(kMaxStrips));
  }
  // Nodes: the conditions, then the flying ones (3.5.3).
  std::vector<const HullCondition*> nodes;
  for (const HullCondition& c : p_.conditions) nodes.push_back(&c);
  for (const HullCondition& c : p_.flying) nodes.push_back(&c);
  for (const HullCondition* node : nodes) {
    const HullCondition& c = *node;
    std::vector<AppendageStrip> strips;
    double volume = c.canoe_volume_m3;
    for (size_t a = 0; a < c.appendages.size(); ++a) {
      const auto& s = c.appendages[a].strips;
      strips.insert(strips.end(), s.begin(), s.end());
      // 6.3.3: a keel longer than 0.5 LSM1 joins the canoe body's volume.
      if (p_.appendages[a].kind == AppendageKind::kKeel && appendage_rr_.IsLongKeel(s, c.lsm1_m)) {
        for (const AppendageStrip& strip : s) volume += strip.volume_m3;
      }
    }
    node_strips_.push_back(std::move(strips));
    node_rr_volume_m3_.push_back(volume);
    curves_upwind_.emplace_back(surfaces_, composite_, c.lsm1_m, c.rrlsm4_m, c.rrlsm6_m, volume,
                                c.btr, length_factor_);
    curves_other_.emplace_back(surfaces_, composite_, c.lsm1_m, c.rrlsm4_m, c.rrlsm6_m, volume,
                               c.btr, 1.0);
  }
  if (!p_.foils.empty()) {
    for (const HullCondition& c : p_.conditions) {
      if (!(c.max_draft_m > 0)) {
        throw InputError(
            "hydro parameters: max_draft_m: 0 on a yacht with foils — expected "
            "Tmax of eq 3.14 in every condition");
      }
    }
  }

  const HullCondition& upright = p_.conditions.front();
  const double imsl = imsl_coefficient_ * (2 * upright.lsm1_m + upright.rrlsm4_m);
  gyradius_ = Gyradius(p_.gyradius, upright.lsm1_m, upright.rrlsm4_m, p_.displacement_kg,
                       imsl_coefficient_, rho_, rules_.gyradius());
  pipa_m2_ = Pipa(p_.propeller, imsl, rules_.propeller());
  if (p_.centreboard.ecm_m > 0) {
    centreboard_area_m2_ = CentreboardArea(p_.centreboard, rules_.appendage_viscous());
  }
  if (p_.transom.present) {
    transom_ = TransomModel({p_.transom, upright.lsm1_m, upright.canoe_volume_m3},
                            p_.displacement_kg, rules_.transom());
  }
  takeoff_speed_ms_ =
      TakeoffSpeed(p_.foils, p_.displacement_kg * units::kGravity, rho_, rules_.foils());
}

double HydroModel::FlyingCl(double speed_ms, double heel_rad) const {
  const double v = std::max(speed_ms, kMinSpeed);
  return hydro::FlyingCl(p_.foils, p_.displacement_kg * units::kGravity, 0.5 * rho_ * v * v,
                         heel_rad);
}

const HullCondition& HydroModel::Node(size_t i) const {
  return i < p_.conditions.size() ? p_.conditions[i] : p_.flying[i - p_.conditions.size()];
}

HydroModel::Blend HydroModel::BlendAt(double heel_rad, double fraction, bool flying) const {
  const auto& heels = p_.heel_rad;
  const auto& fractions = p_.buoyancy_fraction;
  const size_t nh = heels.size();
  // Heel: the C1 cubic through the LPP's rows (the text does not say how the
  // VPP interpolates them; a linear blend would kink the drag at every row,
  // where the optimiser's best heel would then sit).
  const CubicWeights h = CubicWeightsAt(heels, std::fabs(heel_rad));
  // Flying, the flying conditions (after the grid's fractions x heels).
  size_t v = flying && !p_.flying.empty() ? fractions.size() : 0;
  double tv = 0;
  if (v == 0 && fractions.size() > 1) {
    const double f = std::clamp(fraction, fractions.back(), fractions.front());
    while (v + 2 < fractions.size() && f < fractions[v + 1]) ++v;
    tv = (fractions[v] - f) / (fractions[v] - fractions[v + 1]);
  }
  Blend b;
  auto add = [&](size_t vi, double wv) {
    if (wv == 0) return;
    for (int k = 0; k < h.count; ++k) {
      const double w = wv * h.weight[size_t(k)];
      if (w == 0) continue;
      b.node[size_t(b.count)] = vi * nh + h.first + size_t(k);
      b.weight[size_t(b.count)] = w;
      ++b.count;
    }
  };
  add(v, 1 - tv);
  if (tv > 0) add(v + 1, tv);
  return b;
}

HullCondition HydroModel::Scalars(const Blend& b) const {
  HullCondition c;
  for (auto field : kScalarFields) {
    double sum = 0;
    for (int i = 0; i < b.count; ++i) sum += b.weight[size_t(i)] * (Node(b.node[size_t(i)]).*field);
    c.*field = sum;
  }
  return c;
}

void HydroModel::Strips(const Blend& b, StripBuffer& out) const {
  const size_t n = strip_offset_.back();
  for (size_t s = 0; s < n; ++s) {
    AppendageStrip mixed;
    mixed.bulb = node_strips_[b.node[0]][s].bulb;
    for (int i = 0; i < b.count; ++i) {
      const AppendageStrip& x = node_strips_[b.node[size_t(i)]][s];
      const double w = b.weight[size_t(i)];
      mixed.area_m2 += w * x.area_m2;
      mixed.chord_m += w * x.chord_m;
      mixed.thickness_chord += w * x.thickness_chord;
      mixed.volume_m3 += w * x.volume_m3;
      mixed.depth_m += w * x.depth_m;
    }
    out[s] = mixed;
  }
}

HydroModel::Residuary HydroModel::ResiduaryAt(const Blend& b, const HullCondition& c,
                                              const StripBuffer& strips, double speed_ms,
                                              bool upwind) const {
  Residuary r;
  const double rho_g = rho_ * units::kGravity;
  double volume = 0, surfaces = 0;
  const auto& curves = upwind ? curves_upwind_ : curves_other_;
  for (int i = 0; i < b.count; ++i) {
    const size_t node = b.node[size_t(i)];
    volume += b.weight[size_t(i)] * node_rr_volume_m3_[node];
    surfaces += b.weight[size_t(i)] * curves[node].RrPerWeight(speed_ms);
  }
  const double weight_n = rho_g * volume;
  r.surfaces_n = weight_n * surfaces;

  // Network inputs (Table 6.2) with the material factor where it applies.
  const double f = upwind && rules_.material_length().apply_to_network() ? length_factor_ : 1.0;
  const double cube_root = std::cbrt(volume);
  NetworkInputs x;
  x[kInFn] = speed_ms / std::sqrt(units::kGravity * f * c.lsm1_m);
  x[kInLvr] = f * c.lsm1_m / cube_root;
  x[kInLvr4] = f * c.rrlsm4_m / cube_root;
  x[kInLvr6] = f * c.rrlsm6_m / cube_root;
  x[kInBtr] = c.btr;
  x[kInLsm1RatioXya] = c.lsm1_ratio_xya;
  x[kInLsm4RatioXya] = c.lsm4_ratio_xya;
  x[kInLsm1RatioXyb] = c.lsm1_ratio_xyb;
  x[kInLsm4RatioXyb] = c.lsm4_ratio_xyb;
  x[kInXMaxSection] = c.x_max_section;
  x[kInLcb] = c.lcb_fraction;
  x[kInLcf] = c.lcf_fraction;
  x[kInCwpa] = c.cwpa;
  x[kInCm] = c.cm;
  r.share = network_.Share(x[kInFn], x[kInLvr]);
  // The networks are the dearest part of the model: evaluated only where
  // they have a share (none with the rules' share of 0).
  if (r.share > 0) r.network_n = weight_n * network_.RrPerWeight(x);
  r.canoe_n = r.share * r.network_n + (1 - r.share) * r.surfaces_n;  // eq 6.35, 6.3 50:50

  const double fn = speed_ms / std::sqrt(units::kGravity * c.lsm1_m);
  for (size_t a = 0; a < p_.appendages.size(); ++a) {
    if (p_.appendages[a].kind != AppendageKind::kKeel) continue;
    const std::span<const AppendageStrip> keel(strips.data() + strip_offset_[a],
                                               strip_offset_[a + 1] - strip_offset_[a]);
    r.appendages_n += appendage_rr_.KeelRr(keel, fn, c.lsm1_m, rho_g);
  }
  return r;
}

double HydroModel::AppendageViscous(const StripBuffer& strips, double q_pa, double speed_ms,
                                    double canoe_cf, double lsm1_m, const InducedResult& induced,
                                    double side_force_n) const {
  const auto& r = rules_.appendage_viscous();
  // Side-force sharing (6.1.2): the appendages' share of the side force
  // spread over their lift area, rudders with their heel factor.
  const double cl = induced.appendage_lift_area_m2 > 0
                        ? induced.appendage_force_n / (q_pa * induced.appendage_lift_area_m2)
                        : 0;
  double drag = 0;
  for (size_t a = 0; a < p_.appendages.size(); ++a) {
    const AppendageKind kind = p_.appendages[a].kind;
    const size_t first = strip_offset_[a], end = strip_offset_[a + 1];
    if (first == end) continue;
    double lift_drag = 0;
    if (kind == AppendageKind::kRudder) {
      lift_drag = LiftDragIncrement(induced.rudder_area_factor * cl, r);
    } else if (kind != AppendageKind::kFoil) {
      lift_drag = LiftDragIncrement(cl, r);
    }
    double tab = 0;
    bool long_keel = false;
    if (kind == AppendageKind::kKeel) {
      long_keel = strips[end - 1].chord_m > r.long_keel_lsm1() * lsm1_m;  // 2023 rule, top strip
      if (p_.keel_trim_tab) {
        double lateral = 0;
        for (size_t s = first; s < end; ++s) lateral += 0.5 * strips[s].area_m2;
        tab = TrimTabReduction(side_force_n, q_pa, lateral, r);
      }
    }
    for (size_t s = first; s < end; ++s) {
      const AppendageStrip& strip = strips[s];
      if (strip.area_m2 <= 0) continue;
      const double cf =
          long_keel ? canoe_cf : AppendageFrictionCoefficient(speed_ms * strip.chord_m / nu_, r);
      const double k = strip.bulb ? BulbFormFactor(strip.thickness_chord, r)
                                  : FinFormFactor(strip.thickness_chord, r);
      const double cd = std::max(cf * (1 + k) + lift_drag - tab, 0.0);  // eqs 6.5, 6.7, 6.15
      drag += q_pa * strip.area_m2 * cd;                                // eq 6.8
    }
  }
  return drag;
}

InducedInputs HydroModel::RootInputs(const HullCondition& c, double speed_ms, double tws_kt) const {
  InducedInputs in;
  in.fn = speed_ms / std::sqrt(units::kGravity * c.lsm1_m);
  in.lvr = c.lsm1_m / std::cbrt(c.canoe_volume_m3);
  in.tws_kt = tws_kt;
  in.lsm1_m = c.lsm1_m;
  in.keel_root_depth_m = c.keel_root_depth_m;
  return in;
}

std::vector<double> HydroModel::RootKinkHeels(double speed_ms, double tws_ms, double fraction,
                                              double lo, double hi) const {
  const double v = std::max(speed_ms, kMinSpeed);
  const double tws_kt = units::MsToKnots(tws_ms);
  auto distances = [&](double heel) {
    return induced_.RootDistances(RootInputs(Scalars(BlendAt(heel, fraction, false)), v, tws_kt));
  };
  std::vector<double> out;
  if (!(hi > lo)) return out;
  const auto at_lo = distances(lo), at_hi = distances(hi);
  if (!at_lo || !at_hi) return out;  // no keel-root loss, no kink
  for (size_t k = 0; k < at_lo->size(); ++k) {
    if (((*at_lo)[k] > 0) == ((*at_hi)[k] > 0)) continue;
    // Bisection to 1e-9 rad: the root depth falls with heel as the keel
    // swings up, once across the window the optimiser asks about (a few
    // degrees).
    double a = lo, b = hi;
    const bool positive_at_lo = (*at_lo)[k] > 0;
    for (int i = 0; i < 40 && b - a > 1e-9; ++i) {
      const double m = 0.5 * (a + b);
      (((*distances(m))[k] > 0) == positive_at_lo ? a : b) = m;
    }
    out.push_back(0.5 * (a + b));
  }
  std::sort(out.begin(), out.end());
  return out;
}

HydroForces HydroModel::Evaluate(const HydroState& state) const {
  HydroForces f;
  const double v = std::max(state.speed_ms, kMinSpeed);
  const double q = 0.5 * rho_ * v * v;
  const double tws_kt = units::MsToKnots(state.tws_ms);

  // Foils first: their lift sets the hull's buoyancy (eq 3.17).
  double side_force = state.side_force_n;
  if (!p_.foils.empty()) {
    const double weight = p_.displacement_kg * units::kGravity;
    const double cl_max = rules_.foils().cl_max();
    double cl = std::min(state.foil_cl, cl_max);
    if (p_.full_foiling) {
      // Eq 3.19: the CL that carries the weight at this speed and heel;
      // beyond CL max (below the take-off speed of eq 3.18 at this heel)
      // the foils cannot, and the boat sails semi-foiling at CL max.
      const double flying_cl = hydro::FlyingCl(p_.foils, weight, q, state.heel_rad);
      f.flying = flying_cl <= cl_max;
      cl = std::min(flying_cl, cl_max);
    }
    FoilForces foil = FoilLoads(p_.foils, cl, q, state.heel_rad, rules_.foils());
    // Semi-foiling (3.5.2) the hull stays in the water: the lift is held to
    // what leaves it the smallest volume of lpp's volume table, so that eq
    // 3.17 always has its hull draft (the lift is linear in CL).
    const double max_lift = (1 - p_.buoyancy_fraction.back()) * weight;
    if (!f.flying && foil.vertical_force_n > max_lift) {
      cl *= max_lift / foil.vertical_force_n;
      foil = FoilLoads(p_.foils, cl, q, state.heel_rad, rules_.foils());
    }
    if (f.flying) foil.vertical_force_n = weight;  // eq 3.19 exactly, not to rounding
    f.foil_cl = cl;
    f.foil_side_force_n = foil.side_force_n;
    f.foil_vertical_force_n = foil.vertical_force_n;
    f.foil_roll_moment_nm = foil.roll_moment_nm;
    f.induced_foils_n = foil.induced_drag_n;
    // Eq 3.17: F_z_hydrostatic = W - F_z_foil, the hull at the volume that
    // gives it.
    f.buoyancy_fraction =
        std::clamp(1 - foil.vertical_force_n / weight, p_.buoyancy_fraction.back(), 1.0);
    side_force -= foil.side_force_n;  // eq 3.15
  }
  const bool hull_in_water = !f.flying;

  const Blend blend = BlendAt(state.heel_rad, f.buoyancy_fraction, f.flying);
  HullCondition c = Scalars(blend);
  f.hydrostatic_lift_n = f.flying ? 0.0 : rho_ * units::kGravity * c.volume_m3;
  // The cubic blend may dip a hair below zero where a quantity grows from
  // zero with heel.
  c.canoe_lateral_area_m2 = std::max(c.canoe_lateral_area_m2, 0.0);
  c.canoe_effective_draft_m = std::max(c.canoe_effective_draft_m, 0.0);
  StripBuffer strips;
  Strips(blend, strips);

  // Canoe body friction (eq 6.2) at the heeled wetted area (6.4).
  const auto& vr = rules_.viscous();
  const double canoe_cf =
      CanoeFrictionCoefficient(vr.reynolds_length_lsm1() * v * c.lsm1_m / nu_, vr);
  const double rf_hull = q * c.wetted_area_m2 * canoe_cf * vr.form_factor();
  if (hull_in_water) f.viscous_canoe_n = rf_hull;

  // Induced drag and the side-force shares (6.5).
  InducedInputs in = RootInputs(c, v, tws_kt);
  in.q_pa = q;
  in.side_force_n = side_force;
  in.heel_rad = state.heel_rad;
  in.drive_side_ratio = state.side_force_n > 0 ? state.drive_force_n / state.side_force_n : 1e9;
  in.btr = c.btr;
  in.canoe_volume_m3 = c.canoe_volume_m3;
  in.canoe_lateral_area_m2 = hull_in_water ? c.canoe_lateral_area_m2 : 0;
  in.canoe_effective_draft_m = c.canoe_effective_draft_m;
  in.hull_yaw_asymmetry_rad = c.hull_yaw_asymmetry_rad;
  in.effective_draft_m = c.effective_draft_m;
  in.canard_root_depth_m = c.canard_root_depth_m;
  in.max_draft_m = c.max_draft_m;
  in.foils = !p_.foils.empty();
  for (size_t a = 0; a < p_.appendages.size(); ++a) {
    double area = 0;
    for (int i = 0; i < blend.count; ++i) {
      area += blend.weight[size_t(i)] * Node(blend.node[size_t(i)]).appendages[a].lift_area_m2;
    }
    switch (p_.appendages[a].kind) {
      case AppendageKind::kRudder: in.rudder_lift_area_m2 += area; break;
      case AppendageKind::kFoil: break;  // lifts by its own model (3.5)
      default: in.fixed_lift_area_m2 += area; break;
    }
  }
  f.induced = induced_.Compute(in);
  f.induced_n = f.induced.drag_n;

  f.viscous_appendages_n =
      AppendageViscous(strips, q, v, canoe_cf, c.lsm1_m, f.induced, side_force);
  f.centreboard_n = rules_.appendage_viscous().centreboard_cd() * q * centreboard_area_m2_;
  f.propeller_n = q * rules_.propeller().drag_factor() * pipa_m2_ +
                  q * p_.propeller.skeg_area_m2 * canoe_cf;  // eq 6.16, note 4 of 6.2.2

  const Residuary rr = ResiduaryAt(blend, c, strips, v, state.upwind);
  if (hull_in_water) {
    f.residuary_canoe_n = rr.canoe_n;
    f.residuary_surfaces_n = rr.surfaces_n;
    f.residuary_network_n = rr.network_n;
    f.network_share = rr.share;
  }
  f.residuary_appendages_n = rr.appendages_n;

  if (hull_in_water) {
    const HullCondition& up = p_.conditions.front();
    f.transom_n = transom_.Drag(q, v / std::sqrt(units::kGravity * up.lsm1_m), rf_hull);
  }

  // Rail-under drag (6.7) on the upright residuary resistance.
  const double onset = rules_.rail_under().onset_heel_rad();
  if (std::fabs(state.heel_rad) > onset) {
    const Blend upright = BlendAt(0, f.buoyancy_fraction, f.flying);
    const HullCondition cu = Scalars(upright);
    StripBuffer upright_strips;
    Strips(upright, upright_strips);
    const Residuary ru = ResiduaryAt(upright, cu, upright_strips, v, state.upwind);
    const double excess_deg = units::Degrees(std::fabs(state.heel_rad) - onset);
    const double base = (hull_in_water ? ru.canoe_n : 0) + ru.appendages_n;
    f.rail_under_n = rules_.rail_under().factor_per_deg2() * base * excess_deg * excess_deg;
  }

  if (hull_in_water) {
    WavesInputs w;
    w.speed_ms = v;
    w.tws_kt = tws_kt;
    w.twa_rad = state.twa_rad;
    w.length_m = imsl_coefficient_ * (2 * c.lsm1_m + c.rrlsm4_m);  // eq 6.67
    w.beam_m = c.beam_m;
    w.btr = c.btr;
    w.gyradius = gyradius_.gyr;
    f.added_waves_n = waves_.AddedResistance(w);
  }

  f.total_n = f.viscous_canoe_n + f.viscous_appendages_n + f.centreboard_n + f.propeller_n +
              f.transom_n + f.residuary_canoe_n + f.residuary_appendages_n + f.induced_n +
              f.induced_foils_n + f.rail_under_n + f.added_waves_n;  // eq 3.2
  return f;
}

}  // namespace orc::hydro
