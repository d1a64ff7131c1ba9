#pragma once

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "lib/solver/boat_model.h"
#include "lib/solver/equilibrium.h"
#include "lib/solver/sqp.h"

namespace orc::solver {

struct OptimizerOptions {
  SqpOptions sqp;
  EquilibriumOptions equilibrium;
  // Solve the other side of each breakpoint of a control too (from the
  // optimum, the control moved onto the breakpoint) and take the better:
  // the forces kink there, and each side may hold a local optimum of its
  // own (full jib or a reefed main in a breeze), which a search from one
  // start never compares. One SQP solve more per breakpoint; the polar
  // solver sets it on its survey, whose points are where the fine grid
  // starts.
  bool every_side = false;

  bool IsValid(std::string* why) const;
};

// What is maximised (3.1, 7.2): the speed at a fixed true wind angle, or the
// velocity made good to windward or to leeward, the angle then being a
// variable within [twa_min_rad, twa_max_rad].
enum class Objective { kSpeed, kBeatVmg, kRunVmg };

struct Request {
  Wind wind;  // for the VMG objectives, the angle the search starts at
  Objective objective = Objective::kSpeed;
  double twa_min_rad = 0, twa_max_rad = 0;  // VMG objectives only
  // The heels the heeled problem may take, within [0, BoatModel::MaxHeel]:
  // one side of a kink of the forces in heel (BoatModel::HeelKinks).
  double heel_min_rad = 0;
  double heel_max_rad = std::numeric_limits<double>::infinity();
};

// The best equilibrium at one wind (3.1: the optimiser adjusts flat, RED,
// the crew position and the foil lift for the highest speed).
struct Optimum {
  Equilibrium equilibrium;
  std::vector<double> controls;
  double twa_rad = 0;      // the angle sailed
  bool optimal = false;    // the optimiser ended at a KKT point of the problem
  std::string unsailable;  // BoatModel::Unsailable of a state rejected for it
  bool upright = false;    // solved upright, the righting moment to spare taken up by a slack
  int evaluations = 0;     // boat-model evaluations, in all
  int sqp_runs = 0;        // SQP solves it took (cold starts, breakpoint branches)
  SqpStart warm;           // the solution as a start for a neighbouring problem
  // The control bounds it was solved on where they were narrowed to one
  // side of a breakpoint (ControlSpec::breakpoints); empty: the request's.
  // A neighbour starting from it solves that side first.
  std::vector<ControlSpec> side;
  // OptimizerOptions::every_side: how much slower the other side of a
  // breakpoint was (a fraction of the objective; 0 not solved or faster),
  // which tells a neighbour starting from it whether to solve it again.
  double other_side_deficit = 0;
  bool ok() const { return equilibrium.ok(); }
};

// Maximises the objective over speed, heel and the controls within bounds
// (the model's, or narrower ones such as Flat_MIN = 0.53 Flat_8 of 5.1.3),
// subject to the two equations of equilibrium, by SQP (sqp.h) on the
// scaled variables. From a neighbour's optimum (start, of the same
// controls) it continues with that optimum's Hessian and multipliers;
// without one, or when the continuation fails or ends on the false
// low-speed branch, it starts from the equilibrium at the controls' starts
// (SolveEquilibrium, bracketed from above). The reported equilibrium is
// re-evaluated at the reported state and classified by its residuals.
Optimum Optimize(const BoatModel& model, const Request& request,
                 std::span<const ControlSpec> bounds, const Optimum* start = nullptr,
                 const OptimizerOptions& options = {});

// The fastest equilibrium at one wind, over the model's own control bounds
// or narrower ones.
Optimum MaximizeSpeed(const BoatModel& model, const Wind& wind, const Optimum* start = nullptr,
                      const OptimizerOptions& options = {});
Optimum MaximizeSpeed(const BoatModel& model, const Wind& wind, std::span<const ControlSpec> bounds,
                      const Optimum* start = nullptr, const OptimizerOptions& options = {});

}  // namespace orc::solver
