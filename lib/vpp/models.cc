#include "lib/vpp/models.h"

#include "lib/aero/rig_adapter.h"
#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/hydro/adapter.h"

namespace orc::vpp {
namespace {

using orc::v1::ConfigurationKind;

orc::v1::SailSetKind KindOf(ConfigurationKind k) {
  switch (k) {
    case orc::v1::CONFIGURATION_KIND_UPWIND: return orc::v1::SAIL_SET_KIND_UPWIND;
    case orc::v1::CONFIGURATION_KIND_WHISKER_POLE: return orc::v1::SAIL_SET_KIND_WHISKER_POLE;
    case orc::v1::CONFIGURATION_KIND_JIB_DOWNWIND: return orc::v1::SAIL_SET_KIND_JIB_DOWNWIND;
    case orc::v1::CONFIGURATION_KIND_SYMMETRIC_POLE:
      return orc::v1::SAIL_SET_KIND_SYMMETRIC_SPINNAKER;
    case orc::v1::CONFIGURATION_KIND_ASYMMETRIC_POLE:
      return orc::v1::SAIL_SET_KIND_ASYMMETRIC_ON_POLE;
    case orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE:
      return orc::v1::SAIL_SET_KIND_ASYMMETRIC_ON_CENTERLINE;
    case orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL:
      return orc::v1::SAIL_SET_KIND_HEADSAIL_SET_FLYING;
    case orc::v1::CONFIGURATION_KIND_SPINNAKER_AS_FLYING:
      return orc::v1::SAIL_SET_KIND_SPINNAKER_AS_FLYING;
    default: return orc::v1::SAIL_SET_KIND_UNSPECIFIED;
  }
}

// The sets 5.2.3's soft heel limit holds for: "under spinnaker" is the
// sail, so a spinnaker's run with the flying headsail's coefficients (5.2.5,
// SHW/SFL below 0.85) has it too; a headsail set flying does not. On the
// feed's boats (docs/fidelity.md) the reaches at 110-120 deg in 20-24 kt,
// 5-10 % faster than ORC's, came 0.5-3.5 points nearer on both samples.
bool HeelLimited(ConfigurationKind k) {
  return k == orc::v1::CONFIGURATION_KIND_SYMMETRIC_POLE ||
         k == orc::v1::CONFIGURATION_KIND_ASYMMETRIC_POLE ||
         k == orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE ||
         k == orc::v1::CONFIGURATION_KIND_SPINNAKER_AS_FLYING;
}

}  // namespace

VppModels::VppModels(const VppSolveInputs& in, const orc::v1::Rules& rules,
                     const solver::OptimizerOptions& options)
    : lpp_(*in.lpp), rig_(*in.rig), rules_(rules) {
  Check(in.lpp && in.rig && in.boat, "VppModels: an input is missing");
  if (rig_.configurations_size() == 0) {
    throw InputError(in.rig_path +
                     ": configurations: empty — expected the sail configurations of riganal");
  }
  const aero::HeeledSideArea side = aero::HeeledSideAreaFromLpp(lpp_, in.lpp_path);
  for (int c = 0; c < rig_.configurations_size(); ++c) {
    aero_.push_back(std::make_unique<aero::AeroModel>(
        aero::ConfigurationFromRig(rig_, c, side, in.rig_path), rules,
        in.rig_path + ": configurations[" + std::to_string(c) + "]"));
  }
  runs_ = RunsOf(*in.boat, lpp_, in.lpp_path);
  for (const VppRun& run : runs_) {
    hydro_.push_back(std::make_unique<hydro::HydroModel>(
        hydro::HydroParametersFrom(lpp_, *in.boat, rig_, run.hydro), rules));
    // Semi-foiling (3.5.2) the hull's RM follows the volume it floats at.
    const bool hull_volumes = hydro_.back()->parameters().buoyancy_fraction.size() > 1;
    righting_.push_back(std::make_unique<RightingMoment>(lpp_, run.curve, in.lpp_path,
                                                         run.hydro.water_ballast, hull_volumes,
                                                         &rules.lpp().stability()));
  }

  // Flat_8 (5.1.3): the flat of the jib upwind at 8 kt and 52 degrees, in
  // the first run, with the baseline Flat_MIN.
  for (int c = 0; c < rig_.configurations_size(); ++c) {
    if (rig_.configurations(c).kind() != orc::v1::CONFIGURATION_KIND_UPWIND) continue;
    const YachtModel model(PartsOf(size_t(c), 0, 1.0), rules.vpp(), "Flat_8");
    const auto& d = rules.aero().depowering();
    const solver::Wind wind{units::KnotsToMs(d.flat8_tws_kt()), units::Radians(d.flat8_twa_deg())};
    const solver::Optimum o = solver::MaximizeSpeed(model, wind, nullptr, options);
    if (o.ok()) {
      flat8_ = o.controls[YachtModel::kFlat];
    } else {
      warnings_.push_back(
          "Flat_8 (5.1.3): the jib upwind found no equilibrium at 8 kt, 52 deg; Flat_MIN "
          "takes Flat_8 = 1");
    }
    break;
  }

  yacht_.resize(size_t(rig_.configurations_size()));
  for (int c = 0; c < rig_.configurations_size(); ++c) {
    const orc::v1::SailSet& set = rig_.configurations(c);
    for (size_t r = 0; r < runs_.size(); ++r) {
      yacht_[size_t(c)].push_back(std::make_unique<YachtModel>(
          PartsOf(size_t(c), r, flat8_), rules.vpp(),
          set.name() + (runs_[r].name.empty() ? "" : ", " + runs_[r].name)));
    }
  }
}

YachtParts VppModels::PartsOf(size_t c, size_t r, double flat8) const {
  YachtParts p;
  p.aero = aero_[c].get();
  p.hydro = hydro_[r].get();
  p.righting = righting_[r].get();
  p.rm4_m = lpp_.draft().rm4_m();  // eq 4.29
  const ConfigurationKind kind = rig_.configurations(int(c)).kind();
  p.upwind = kind == orc::v1::CONFIGURATION_KIND_UPWIND;
  p.heel_limit = HeelLimited(kind);
  p.flat8 = flat8;
  p.foil_cl_max = rules_.hydro().foils().cl_max();
  return p;
}

std::vector<solver::Configuration> VppModels::SolverConfigurations() const {
  std::vector<solver::Configuration> out;
  for (int c = 0; c < rig_.configurations_size(); ++c) {
    const orc::v1::SailSet& set = rig_.configurations(c);
    solver::Configuration cfg;
    cfg.name = set.name();
    cfg.kind = KindOf(set.kind());
    cfg.twa_min_rad = set.limits().min_twa_rad();
    cfg.twa_max_rad = set.limits().max_twa_rad();
    cfg.non_spinnaker = set.non_spinnaker();
    for (size_t r = 0; r < runs_.size(); ++r) {
      // The full-foiling run flies at a wind speed only where the
      // semi-foiling runs reach the take-off speed (3.5.3, eq 3.18).
      const double takeoff = runs_[r].hydro.full_foiling ? hydro_[r]->takeoff_speed_ms() : 0.0;
      cfg.runs.push_back({runs_[r].name, yacht_[size_t(c)][r].get(), {}, takeoff});
    }
    out.push_back(std::move(cfg));
  }
  return out;
}

std::vector<double> VppModels::ControlsOf(size_t c, const orc::v1::PolarPoint& point) const {
  const bool jib = aero_[c]->configuration().depowering == aero::Depowering::kJibRed;
  std::vector<double> u = {point.flat(), jib ? 2 * point.reef() : point.reef(),
                           point.crew_position()};
  if (yacht_[c].front()->Controls().size() > YachtModel::kFoilCl) u.push_back(point.foil_cl());
  return u;
}

}  // namespace orc::vpp
