#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lib/aero/aero_model.h"
#include "lib/hydro/hydro_model.h"
#include "lib/solver/optimizer.h"
#include "lib/solver/polar_solver.h"
#include "lib/vpp/righting_moment.h"
#include "lib/vpp/runs.h"
#include "lib/vpp/yacht_model.h"
#include "proto/boat.pb.h"
#include "proto/lpp.pb.h"
#include "proto/rig.pb.h"
#include "proto/rules.pb.h"

namespace orc::vpp {

// The stage files vpp-solve reads, with the names messages give them.
struct VppSolveInputs {
  const orc::v1::Lpp* lpp = nullptr;
  const orc::v1::RigAnalysis* rig = nullptr;
  const orc::v1::Boat* boat = nullptr;
  std::string lpp_path = "lpp.pb", rig_path = "rig.pb";
};

// Every boat model of a yacht: the aero model of each sail configuration of
// rig.pb, the hydro model and righting moment of each VPP run of 3.4
// (RunsOf), and a YachtModel for each configuration and run, with Flat_8
// of 5.1.3 solved from the jib upwind at the rules' wind (8 kt, 52 deg) in
// the first run. InputError naming the file and field when the inputs
// cannot give a model. The inputs and rules must outlive it.
class VppModels {
 public:
  VppModels(const VppSolveInputs& inputs, const orc::v1::Rules& rules,
            const solver::OptimizerOptions& options);

  size_t configurations() const { return yacht_.size(); }
  const std::vector<VppRun>& runs() const { return runs_; }
  const YachtModel& model(size_t configuration, size_t run) const {
    return *yacht_[configuration][run];
  }
  double flat8() const { return flat8_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  // The configurations as the polar solver sails them.
  std::vector<solver::Configuration> SolverConfigurations() const;

  // The controls of a point of polar.pb (flat, the reef parameter, crew
  // position, foil lift) as the model takes them: RED = 2 reef with the jib
  // scheme (5.1.3).
  std::vector<double> ControlsOf(size_t configuration, const orc::v1::PolarPoint& point) const;

 private:
  YachtParts PartsOf(size_t configuration, size_t run, double flat8) const;

  const orc::v1::Lpp& lpp_;
  const orc::v1::RigAnalysis& rig_;
  const orc::v1::Rules& rules_;
  std::vector<VppRun> runs_;
  std::vector<std::unique_ptr<aero::AeroModel>> aero_;           // by configuration
  std::vector<std::unique_ptr<hydro::HydroModel>> hydro_;        // by run
  std::vector<std::unique_ptr<RightingMoment>> righting_;        // by run
  std::vector<std::vector<std::unique_ptr<YachtModel>>> yacht_;  // [configuration][run]
  double flat8_ = 1;
  std::vector<std::string> warnings_;
};

}  // namespace orc::vpp
