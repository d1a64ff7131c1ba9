#include "lib/rig/configurations.h"

#include <algorithm>
#include <string>

#include "lib/core/units.h"
#include "lib/rig/coefficients.h"
#include "lib/rig/sail_plan.h"
#include "lib/rig/spinnaker.h"

namespace orc::rig {
namespace {

using orc::v1::Sail;
using orc::v1::SailSet;

// What every configuration of the boat shares.
struct Context {
  const orc::v1::Boat& boat;
  const HullInputs& hull;
  const orc::v1::RigRules& rules;
  const orc::v1::RigAnalysis& rig;
};

// Adds a sail to a configuration.
Sail* AddSail(const std::string& name, orc::v1::SailRole role, double area_m2, double zce_m,
              const orc::v1::SailCoefficients& coefficients, orc::v1::Blanketing blanketing,
              SailSet* config) {
  Sail* s = config->add_sails();
  s->set_name(name);
  s->set_role(role);
  s->set_area_m2(area_m2);
  s->set_zce_m(zce_m);
  *s->mutable_coefficients() = coefficients;
  s->set_blanketing(blanketing);
  return s;
}

void AddMainsail(const Context& c, bool with_staysail, SailSet* config) {
  const auto& m = c.rig.mainsail();
  Sail* s = AddSail(m.name(), orc::v1::SAIL_ROLE_MAINSAIL, m.area_m2(), m.zce_m(), m.coefficients(),
                    orc::v1::BLANKETING_MAINSAIL, config);
  // 5.6.1: f_m = 1.16 A_miz_staysail / A_main, 0 without a mizzen staysail.
  if (with_staysail) {
    s->set_blanketing_factor(c.rules.blanketing_main_factor() * c.rig.mizzen().staysail_area_m2() /
                             m.area_m2());
  }
}

void AddMizzen(const Context& c, bool downwind, SailSet* config) {
  if (!c.rig.has_mizzen()) return;
  const auto& y = c.rig.mizzen();
  AddSail(y.name(), orc::v1::SAIL_ROLE_MIZZEN, y.area_m2(), y.zce_m(),
          CoefficientsFromTable(c.rules.mizzen().mizzen(), "rig.mizzen.mizzen (stand-in)"),
          orc::v1::BLANKETING_NONE, config);  // 5.6.3
  if (!downwind || y.staysail_name().empty()) return;
  Sail* staysail =
      AddSail(y.staysail_name(), orc::v1::SAIL_ROLE_MIZZEN_STAYSAIL, y.staysail_area_m2(),
              y.staysail_zce_m(),
              CoefficientsFromTable(c.rules.mizzen().staysail(), "rig.mizzen.staysail (stand-in)"),
              orc::v1::BLANKETING_MIZZEN_STAYSAIL, config);
  // 5.6.4: f_ys = A_mizzen / (1.16 A_miz_staysail).
  staysail->set_blanketing_factor(y.area_m2() /
                                  (c.rules.blanketing_main_factor() * y.staysail_area_m2()));
}

// A configuration with the mainsail (and mizzen), its limits and effective
// height inputs; the caller adds its headsail or spinnaker.
SailSet Start(const Context& c, const std::string& name, orc::v1::ConfigurationKind kind,
              bool downwind) {
  SailSet config;
  config.set_name(name);
  config.set_kind(kind);
  const bool staysail = downwind && c.rig.has_mizzen() && !c.rig.mizzen().staysail_name().empty();
  AddMainsail(c, staysail, &config);
  auto* limits = config.mutable_limits();
  limits->set_min_twa_rad(0);
  limits->set_max_twa_rad(units::kPi);
  limits->set_depowering(orc::v1::DEPOWERING_JIB_RED);
  limits->set_flat_min(c.rules.flat_min());
  auto* heff = config.mutable_effective_height();
  heff->set_roach(c.rig.mainsail().roach());
  heff->set_fractionality(c.rig.fractionality());
  heff->set_overlap(c.rig.has_jib() ? c.rig.jib().overlap() : 0);
  // eq 5.45: b is the mainsail head, or the mean with the jib head above it.
  const double head = c.rig.p_m() + c.rig.bas_m();
  heff->set_b_m(c.rig.ig_m() > head ? 0.5 * (head + c.rig.ig_m()) : head);
  // eq 5.44, above the waterline.
  double spi = c.rig.p_m() * c.rig.mainsail().tf() + c.rig.bas_m() + c.hull.hbi_m;
  if (c.rig.has_mizzen()) {
    spi = std::max(spi, c.boat.rig().mizzen().py_m() * c.rig.mizzen().tfy() + c.hull.hbiy_m);
  }
  heff->set_heff_height_max_spi_m(spi);
  config.set_non_spinnaker(kind == orc::v1::CONFIGURATION_KIND_UPWIND ||
                           kind == orc::v1::CONFIGURATION_KIND_WHISKER_POLE ||
                           kind == orc::v1::CONFIGURATION_KIND_JIB_DOWNWIND);
  AddMizzen(c, downwind, &config);
  return config;
}

void Finish(SailSet config, orc::v1::RigAnalysis* rig) {
  double area = 0;
  for (const Sail& s : config.sails()) area += s.area_m2();
  config.set_reference_area_m2(area);  // eq 5.46: the total sail area
  *rig->add_configurations() = std::move(config);
}

void SetReef(double min_reef, SailSet* config) {
  config->mutable_limits()->set_depowering(orc::v1::DEPOWERING_REEF);
  config->mutable_limits()->set_min_reef(min_reef);
}

void SetReachingAngles(const Context& c, SailSet* config) {
  config->mutable_limits()->set_min_twa_rad(
      units::Radians(c.rules.jib().jib_downwind_min_twa_deg()));
  config->mutable_limits()->set_max_twa_rad(
      units::Radians(c.rules.jib().jib_downwind_max_twa_deg()));
}

void AddJibConfigurations(const Context& c, orc::v1::RigAnalysis* rig) {
  if (!c.rig.has_jib()) {
    Finish(Start(c, "main", orc::v1::CONFIGURATION_KIND_UPWIND, false), rig);
    return;
  }
  const auto& jib = c.rig.jib();
  const auto& boat_rig = c.boat.rig();
  {
    SailSet config = Start(c, "main + " + jib.name(), orc::v1::CONFIGURATION_KIND_UPWIND, false);
    Sail* s = AddSail(jib.name(), orc::v1::SAIL_ROLE_JIB, jib.area_m2(), jib.zce_m(),
                      jib.coefficients(), orc::v1::BLANKETING_JIB, &config);
    // 5.6.2: f_j = (A_jib - min(A_jib, A_fore)) / A_jib.
    s->set_blanketing_factor(
        (jib.area_m2() - std::min(jib.area_m2(), c.rig.foretriangle_area_m2())) / jib.area_m2());
    *s->mutable_roller_furling() =
        RollerFurlingDrag(c.rules.jib(), jib.roller_furling(), jib.low_tech(), jib.overlap());
    Finish(std::move(config), rig);
  }
  const double whisker_limit = c.rules.jib().whisker_pole_leeward_j_fraction() * boat_rig.j_m();
  if (boat_rig.has_wpl_m() && boat_rig.wpl_m() < whisker_limit) {
    // 5.2.2 (2022): reaching with the jib on a leeward whisker pole, with the
    // coefficients of a headsail set flying the size of the largest jib.
    // "Reaching" read as the true wind angles of the jib downwind (60-180).
    SailSet config = Start(c, "main + " + jib.name() + " on whisker pole",
                           orc::v1::CONFIGURATION_KIND_WHISKER_POLE, false);
    const double ratio = jib.hhw_m() / jib.hlp_m();
    AddSail(jib.name(), orc::v1::SAIL_ROLE_FLYING_HEADSAIL, jib.area_m2(), jib.zce_m(),
            FlyingHeadsailCoefficients(c.rules.flying_headsail(), ratio, false),
            orc::v1::BLANKETING_NONE, &config);
    config.mutable_effective_height()->set_spinnaker_weight(
        SpinnakerWeight(ratio, c.rules.flying_headsail()));
    SetReachingAngles(c, &config);
    Finish(std::move(config), rig);
  }
  // The jib downwind is a sail set of the "No Spinnaker" configuration
  // (5.2.2); 7.2 lists for a boat with spinnakers the upwind sails and the
  // largest of each off-wind type, not the jib downwind. So it is run only
  // for a boat that has no spinnaker.
  if (c.rig.spinnakers_size() == 0) {
    // 1.064 times the jib area from 60 to 180 degrees TWA,
    // asymmetric-on-pole coefficients with a pole aboard (SPL, or a whisker
    // pole of at least 0.9 J), else asymmetric on centreline.
    const bool pole =
        boat_rig.spl_m() > 0 || (boat_rig.has_wpl_m() && boat_rig.wpl_m() >= whisker_limit);
    // A reading (docs/fidelity.md, item 8): a sail run with a spinnaker's
    // coefficients is rated at least as the default spinnaker (5.2.3: "if
    // the measured area is less than the default area the default spinnaker
    // area is used"), here the asymmetric of eqs 5.16-5.18, and then it has
    // that sail's centre of effort (eq 5.22). The text gives the jib
    // downwind 1.064 times the jib's area and no floor; ORC's certificates
    // of the feed's 21 boats without spinnakers (one of them international)
    // are 12-22 % faster downwind in 4-8 kt than such a sail, and within 2 %
    // of the default's.
    const double jib_area = c.rules.jib().jib_downwind_area_factor() * jib.area_m2();
    const SpinnakerDimensions d =
        DefaultSpinnaker(orc::v1::SPINNAKER_KIND_ASYMMETRIC, boat_rig, c.rules.spinnaker());
    const double default_area = SpinnakerArea(d.sl, d.sfl, d.shw);
    double area = jib_area, zce = jib.zce_m();
    if (default_area > jib_area) {
      area = default_area;
      zce = SpinnakerCeHeight(SpinnakerFunctionsFor(pole, area, default_area, boat_rig,
                                                    c.hull.lsm1_m, c.rules.spinnaker()),
                              c.hull.lsm1_m, c.rules.spinnaker());
    }
    SailSet config =
        Start(c, "main + jib downwind", orc::v1::CONFIGURATION_KIND_JIB_DOWNWIND, true);
    AddSail(jib.name() + " downwind", orc::v1::SAIL_ROLE_JIB_DOWNWIND, area, zce,
            pole ? CoefficientsFromTable(c.rules.spinnaker().asymmetric_pole(),
                                         "Table 5.10 (jib downwind)")
                 : CoefficientsFromTable(c.rules.spinnaker().asymmetric_centreline(),
                                         "Table 5.9 (jib downwind)"),
            orc::v1::BLANKETING_NONE, &config);  // 5.6.3
    config.mutable_effective_height()->set_spinnaker_weight(1);
    SetReachingAngles(c, &config);
    Finish(std::move(config), rig);
  }
}

// The spinnaker configurations of 5.2.3, in a fixed order.
struct SpinnakerKind {
  orc::v1::ConfigurationKind kind;
  orc::v1::SpinnakerKind sail_kind;
  orc::v1::SpinnakerTack tack;
  const char* label;
  const orc::v1::CoefficientTable& (orc::v1::SpinnakerRules::*table)() const;
  const char* table_name;
};

void AddSpinnakerConfigurations(const Context& c, orc::v1::RigAnalysis* rig) {
  const SpinnakerKind kinds[] = {
      {orc::v1::CONFIGURATION_KIND_SYMMETRIC_POLE, orc::v1::SPINNAKER_KIND_SYMMETRIC,
       orc::v1::SPINNAKER_TACK_POLE, "symmetric, pole", &orc::v1::SpinnakerRules::symmetric,
       "Table 5.8"},
      {orc::v1::CONFIGURATION_KIND_ASYMMETRIC_POLE, orc::v1::SPINNAKER_KIND_ASYMMETRIC,
       orc::v1::SPINNAKER_TACK_POLE, "asymmetric, pole", &orc::v1::SpinnakerRules::asymmetric_pole,
       "Table 5.10"},
      {orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE, orc::v1::SPINNAKER_KIND_ASYMMETRIC,
       orc::v1::SPINNAKER_TACK_CENTRELINE, "asymmetric, centreline",
       &orc::v1::SpinnakerRules::asymmetric_centreline, "Table 5.9"}};
  for (const SpinnakerKind& k : kinds) {
    const orc::v1::SpinnakerAnalysis* largest = nullptr;
    for (const auto& s : c.rig.spinnakers()) {
      if (s.kind() != k.sail_kind || s.tack() != k.tack) continue;
      if (largest == nullptr || s.area_m2() > largest->area_m2()) largest = &s;
    }
    if (largest == nullptr) continue;
    SailSet config = Start(c, "main + " + largest->name() + " (" + k.label + ")", k.kind, true);
    Sail* s =
        AddSail(largest->name(), orc::v1::SAIL_ROLE_SPINNAKER, largest->area_m2(), largest->zce_m(),
                CoefficientsFromTable((c.rules.spinnaker().*k.table)(), k.table_name),
                orc::v1::BLANKETING_NONE, &config);  // 5.6.3
    *s->mutable_spinnaker_functions() = largest->functions();
    config.mutable_effective_height()->set_spinnaker_weight(1);
    SetReef(largest->min_reef(), &config);
    Finish(std::move(config), rig);
  }
}

void AddFlyingConfigurations(const Context& c, orc::v1::RigAnalysis* rig) {
  const auto& fr = c.rules.flying_headsail();
  for (const auto& h : c.rig.flying_headsails()) {
    if (h.inside_forestay()) continue;  // 5.2.5: not run by the VPP
    SailSet config = Start(c, "main + " + h.name() + " (flying)",
                           orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL, true);
    Sail* s = AddSail(h.name(), orc::v1::SAIL_ROLE_FLYING_HEADSAIL, h.area_m2(), h.zce_m(),
                      h.coefficients(), orc::v1::BLANKETING_NONE, &config);
    *s->mutable_spinnaker_functions() = h.functions();
    config.mutable_effective_height()->set_spinnaker_weight(h.spinnaker_weight());
    config.mutable_effective_height()->set_overlap(h.hlp_m() / c.rig.j_m());
    SetReef(fr.min_reef(), &config);
    Finish(std::move(config), rig);
  }
  for (const auto& sp : c.rig.spinnakers()) {
    if (!sp.run_as_flying()) continue;
    // 5.2.3 and 5.2.5: the spinnaker's own area, with the coefficients of a
    // headsail set flying at HHW/HLP = SHW/SFL.
    SailSet config = Start(c, "main + " + sp.name() + " as flying headsail",
                           orc::v1::CONFIGURATION_KIND_SPINNAKER_AS_FLYING, true);
    Sail* s = AddSail(sp.name(), orc::v1::SAIL_ROLE_FLYING_HEADSAIL, sp.measured_area_m2(),
                      sp.zce_m(), FlyingHeadsailCoefficients(fr, sp.shw_sfl(), false),
                      orc::v1::BLANKETING_NONE, &config);
    *s->mutable_spinnaker_functions() = sp.functions();
    s->mutable_spinnaker_functions()->set_area_m2(sp.measured_area_m2());
    config.mutable_effective_height()->set_spinnaker_weight(SpinnakerWeight(sp.shw_sfl(), fr));
    SetReef(fr.min_reef(), &config);
    Finish(std::move(config), rig);
  }
}

}  // namespace

void BuildConfigurations(const orc::v1::Boat& boat, const HullInputs& hull,
                         const orc::v1::RigRules& rules, orc::v1::RigAnalysis* rig) {
  const Context c{boat, hull, rules, *rig};
  orc::v1::RigAnalysis out;  // configurations are built against a stable copy
  AddJibConfigurations(c, &out);
  AddSpinnakerConfigurations(c, &out);
  AddFlyingConfigurations(c, &out);
  for (auto& config : *out.mutable_configurations()) *rig->add_configurations() = std::move(config);
}

}  // namespace orc::rig
