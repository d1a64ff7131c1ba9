#include "lib/vpp/vpp_solve.h"

#include <cstdio>
#include <memory>

#include "lib/aero/aero_model.h"
#include "lib/aero/rig_adapter.h"
#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/hydro/adapter.h"
#include "lib/hydro/hydro_model.h"
#include "lib/vpp/righting_moment.h"
#include "lib/vpp/runs.h"
#include "lib/vpp/yacht_model.h"

namespace orc::vpp {
namespace {

using orc::v1::ConfigurationKind;

orc::v1::SailSetKind KindOf(ConfigurationKind k) {
  switch (k) {
    case orc::v1::CONFIGURATION_KIND_UPWIND: return orc::v1::SAIL_SET_KIND_UPWIND;
    case orc::v1::CONFIGURATION_KIND_WHISKER_POLE: return orc::v1::SAIL_SET_KIND_WHISKER_POLE;
    case orc::v1::CONFIGURATION_KIND_JIB_DOWNWIND: return orc::v1::SAIL_SET_KIND_JIB_DOWNWIND;
    case orc::v1::CONFIGURATION_KIND_SYMMETRIC_POLE: return orc::v1::SAIL_SET_KIND_SYMMETRIC_SPINNAKER;
    case orc::v1::CONFIGURATION_KIND_ASYMMETRIC_POLE: return orc::v1::SAIL_SET_KIND_ASYMMETRIC_ON_POLE;
    case orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE:
      return orc::v1::SAIL_SET_KIND_ASYMMETRIC_ON_CENTERLINE;
    case orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL: return orc::v1::SAIL_SET_KIND_HEADSAIL_SET_FLYING;
    case orc::v1::CONFIGURATION_KIND_SPINNAKER_AS_FLYING: return orc::v1::SAIL_SET_KIND_SPINNAKER_AS_FLYING;
    default: return orc::v1::SAIL_SET_KIND_UNSPECIFIED;
  }
}

bool Spinnaker(ConfigurationKind k) {
  return k == orc::v1::CONFIGURATION_KIND_SYMMETRIC_POLE || k == orc::v1::CONFIGURATION_KIND_ASYMMETRIC_POLE ||
         k == orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE;
}

// Everything the yacht models point at, owned for the solve.
struct Models {
  std::vector<std::unique_ptr<aero::AeroModel>> aero;          // by configuration
  std::vector<std::unique_ptr<hydro::HydroModel>> hydro;       // by run
  std::vector<std::unique_ptr<RightingMoment>> righting;       // by run
  std::vector<std::vector<std::unique_ptr<YachtModel>>> yacht; // [configuration][run]
};

YachtParts PartsOf(const Models& m, const orc::v1::RigAnalysis& rig, const orc::v1::Lpp& lpp,
                   const orc::v1::Rules& rules, size_t c, size_t r, double flat8) {
  YachtParts p;
  p.aero = m.aero[c].get();
  p.hydro = m.hydro[r].get();
  p.righting = m.righting[r].get();
  p.rm4_m = lpp.draft().rm4_m();  // eq 4.29
  const ConfigurationKind kind = rig.configurations(int(c)).kind();
  p.upwind = kind == orc::v1::CONFIGURATION_KIND_UPWIND;
  p.heel_limit = Spinnaker(kind);
  p.flat8 = flat8;
  p.foil_cl_max = rules.hydro().foils().cl_max();
  return p;
}

// Flat_8 of 5.1.3: the flat of the jib upwind at 8 kt and 52 degrees, in
// the first run, with the baseline Flat_MIN.
double Flat8(const Models& m, const orc::v1::RigAnalysis& rig, const orc::v1::Lpp& lpp,
             const orc::v1::Rules& rules, const solver::OptimizerOptions& options,
             std::vector<std::string>* warnings) {
  for (int c = 0; c < rig.configurations_size(); ++c) {
    if (rig.configurations(c).kind() != orc::v1::CONFIGURATION_KIND_UPWIND) continue;
    const YachtModel model(PartsOf(m, rig, lpp, rules, size_t(c), 0, 1.0), rules.vpp(), "Flat_8");
    const auto& d = rules.aero().depowering();
    const solver::Wind wind{units::KnotsToMs(d.flat8_tws_kt()), units::Radians(d.flat8_twa_deg())};
    const solver::Optimum o = solver::MaximizeSpeed(model, wind, nullptr, options);
    if (o.ok()) return o.controls[YachtModel::kFlat];
    warnings->push_back("Flat_8 (5.1.3): the jib upwind found no equilibrium at 8 kt, 52 deg; Flat_MIN "
                        "takes Flat_8 = 1");
    return 1;
  }
  return 1;  // no jib configuration: Flat_MIN of the jib scheme is never used
}

}  // namespace

bool VppSolveOptions::IsValid(std::string* why) const {
  std::string problem;
  if (!polar.IsValid(&problem)) problem = "polar: " + problem;
  if (why) *why = problem;
  return problem.empty();
}

std::string VppSolveOptions::Canonical() const {
  std::string out = "tws_kt=";
  char buf[32];
  for (size_t i = 0; i < polar.tws_ms.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%s%.6g", i ? "," : "", units::MsToKnots(polar.tws_ms[i]));
    out += buf;
  }
  std::snprintf(buf, sizeof(buf), ";step_deg=%.6g", units::Degrees(polar.twa_step_rad));
  return out + buf;
}

VppSolveResult RunVppSolve(const VppSolveOptions& options, const VppSolveInputs& in,
                           const orc::v1::Rules& rules) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("vpp-solve options: " + why);
  Check(in.lpp && in.rig && in.boat, "RunVppSolve: an input is missing");
  const orc::v1::Lpp& lpp = *in.lpp;
  const orc::v1::RigAnalysis& rig = *in.rig;
  if (rig.configurations_size() == 0) {
    throw InputError(in.rig_path + ": configurations: empty — expected the sail configurations of riganal");
  }
  VppSolveResult result;
  Models m;
  const aero::HeeledSideArea side = aero::HeeledSideAreaFromLpp(lpp, in.lpp_path);
  for (int c = 0; c < rig.configurations_size(); ++c) {
    m.aero.push_back(std::make_unique<aero::AeroModel>(aero::ConfigurationFromRig(rig, c, side, in.rig_path),
                                                       rules, in.rig_path + ": configurations[" +
                                                                  std::to_string(c) + "]"));
  }
  const std::vector<VppRun> runs = RunsOf(*in.boat, lpp, in.lpp_path);
  for (const VppRun& run : runs) {
    m.hydro.push_back(
        std::make_unique<hydro::HydroModel>(hydro::HydroParametersFrom(lpp, *in.boat, rig, run.hydro), rules));
    m.righting.push_back(std::make_unique<RightingMoment>(lpp, run.curve, in.lpp_path));
  }
  result.flat8 = Flat8(m, rig, lpp, rules, options.polar.optimizer, &result.warnings);

  std::vector<solver::Configuration> configurations;
  m.yacht.resize(size_t(rig.configurations_size()));
  for (int c = 0; c < rig.configurations_size(); ++c) {
    const orc::v1::SailSet& set = rig.configurations(c);
    solver::Configuration cfg;
    cfg.name = set.name();
    cfg.kind = KindOf(set.kind());
    cfg.twa_min_rad = set.limits().min_twa_rad();
    cfg.twa_max_rad = set.limits().max_twa_rad();
    cfg.non_spinnaker = set.non_spinnaker();
    for (size_t r = 0; r < runs.size(); ++r) {
      m.yacht[size_t(c)].push_back(std::make_unique<YachtModel>(
          PartsOf(m, rig, lpp, rules, size_t(c), r, result.flat8), rules.vpp(),
          set.name() + (runs[r].name.empty() ? "" : ", " + runs[r].name)));
      cfg.runs.push_back({runs[r].name, m.yacht[size_t(c)].back().get(), {}});
    }
    configurations.push_back(std::move(cfg));
  }
  result.polar = solver::SolvePolar(configurations, options.polar, &result.summary);
  for (int c = 0; c < rig.configurations_size(); ++c) {
    result.polar.mutable_configurations(c)->set_non_spinnaker(rig.configurations(c).non_spinnaker());
  }
  result.warnings.insert(result.warnings.end(), result.summary.warnings.begin(), result.summary.warnings.end());
  return result;
}

}  // namespace orc::vpp
