#pragma once

#include <string>
#include <vector>

#include "lib/solver/boat_model.h"
#include "lib/solver/optimizer.h"
#include "proto/polar.pb.h"

namespace orc::solver {

// One way of sailing a sail configuration: a boat model for one VPP run of
// 3.4-3.5 (keel on the centreline or canted, boards up or down, tanks empty
// or full, ...), with bounds on its controls when they differ from the
// model's (such as Flat_MIN of 5.1.3).
struct Run {
  std::string name;  // "" for a boat with one run
  const BoatModel* model = nullptr;
  std::vector<ControlSpec> bounds;  // empty: the model's own
  // Full foiling (3.5.3): when positive, the run is sailed at a wind speed
  // only if a run without a take-off speed (semi-foiling) reaches this
  // speed at one angle at least, of any configuration (eq 3.18); and only
  // where its model is in its regime (BoatModel::InRegime).
  double takeoff_speed_ms = 0;
};

// One sail configuration (7.2): the runs it is sailed in (best of runs at
// every point, 3.4) and the true wind angles it may be sailed at.
struct Configuration {
  std::string name;
  orc::v1::SailSetKind kind = orc::v1::SAIL_SET_KIND_UNSPECIFIED;
  double twa_min_rad = 0;
  double twa_max_rad = 0;
  // Part of the non-spinnaker set (upwind, whisker pole, jib downwind): it
  // is solved wherever it is close to the best of that set, even where a
  // spinnaker is much faster.
  bool non_spinnaker = false;
  std::vector<Run> runs;
};

struct PolarOptions {
  // True wind speeds, m/s, increasing. Default 2, 4, ..., 24 kt.
  std::vector<double> tws_ms;
  // Grid of the fine polar, rad (7.2.1: two-degree intervals), and the
  // certificate's angles (8.1.1), which are solved too.
  double twa_step_rad = 0;
  std::vector<double> fixed_twa_rad;
  // Where the beat and run VMG optima are searched, rad.
  double beat_min_rad = 0, beat_max_rad = 0;
  double run_min_rad = 0, run_max_rad = 0;
  // The survey that decides where each configuration is solved finely: a
  // coarse grid, and the margin (fraction of the best speed) within which
  // a configuration counts as competitive there.
  double coarse_step_rad = 0;
  double competitive_margin = 0;
  // Of a configuration with several runs (3.4), a run is solved finely only
  // between survey angles where it is within this margin of the
  // configuration's fastest run at one of the two (the runs' speeds differ
  // smoothly with the angle). Default 1 %: of the sample fleet's runs (ck15,
  // wb12, fw11, foil9), none more than 0.75 % behind at both ends of a
  // 10-degree step was fastest at an angle inside it; at 0.5 % one was, by
  // 5e-5 of the speed.
  double run_margin = 0;
  OptimizerOptions optimizer;

  PolarOptions();  // the defaults above, in SI
  bool IsValid(std::string* why) const;
};

// What the solver did, beside the polar (Ceres-style summary).
struct PolarSummary {
  long points = 0;         // optima solved
  long not_converged = 0;  // of them, kept and marked
  long not_optimal = 0;    // of the points kept, balanced but short of the optimiser's tolerance
  long evaluations = 0;    // boat-model evaluations
  long sqp_runs = 0;       // SQP solves (more than the points: cold starts, breakpoint branches)
  std::vector<std::string> warnings;  // one per point not converged
};

// Solves every configuration at every wind speed: a survey on the coarse
// grid, marching each run outward from the middle of its range with the
// neighbour's optimum as the start, until it no longer drives (each survey
// point solved on both sides of a control's breakpoint, the better kept:
// OptimizerOptions::every_side); then the fine
// grid and the certificate angles wherever a configuration is within the
// competitive margin of the fastest one (of its set) on the survey; then the
// beat and run VMG optima with the angle as a variable, from the best
// neighbouring grid point; and the best-of-configurations polar on the fine
// grid from the beat to the run optimum (7.2, 8.1.1). Each point is the best
// of the configuration's runs. Points that did not converge are kept,
// marked, and named in the summary's warnings; they never enter the best
// polar. One failing point never aborts the polar. The Provenance is left
// to the caller.
orc::v1::Polar SolvePolar(const std::vector<Configuration>& configurations,
                          const PolarOptions& options, PolarSummary* summary);

}  // namespace orc::solver
