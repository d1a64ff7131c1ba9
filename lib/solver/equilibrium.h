#pragma once

#include <cstring>
#include <span>
#include <string>

#include "lib/solver/boat_model.h"

namespace orc::solver {

// The same argument, bit for bit (0 and -0 differ): the models are
// functions of their arguments, so a state evaluated before is looked up
// by this instead of evaluated again.
inline bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct EquilibriumOptions {
  // Residuals below these fractions of the model's force and moment scales
  // count as balanced.
  double force_tolerance = 1e-7;
  double moment_tolerance = 1e-7;
  int max_newton_iterations = 25;
  // Smallest speed searched, m/s: below it a boat is taken as stopped.
  double min_speed_ms = 0.02;

  // The constraint broken, or "" (Ceres-style validity check).
  bool IsValid(std::string* why) const;
};

// How an equilibrium ended. Upright is a solution too: at zero heel the
// righting moment exceeds the heeling moment (the crew would move in), and
// only the force balance holds.
enum class EquilibriumStatus {
  kBalanced,     // both equations hold
  kUpright,      // drive balanced at zero heel, righting moment to spare
  kOverpowered,  // the heeling moment exceeds the righting moment at MaxHeel
  kNoDrive,      // thrust below drag at every speed
  kFailed,       // no state met the equations within tolerance
};

const char* StatusName(EquilibriumStatus status);

struct Equilibrium {
  Motion motion;
  Residuals residuals;  // evaluated at motion
  EquilibriumStatus status = EquilibriumStatus::kFailed;
  int evaluations = 0;  // calls of BoatModel::Evaluate
  bool ok() const {
    return status == EquilibriumStatus::kBalanced || status == EquilibriumStatus::kUpright;
  }
};

// The status a state earns by its residuals, evaluated there: balanced or
// upright only within the tolerances, whatever method found it.
EquilibriumStatus Classify(const BoatModel& model, const Wind& wind, const Motion& motion,
                           const Residuals& r, const EquilibriumOptions& options);

// The speed at which the drive vanishes upright at these controls, by
// bracketing outward from speed and Brent's method (the upright root of
// ExtendedResiduals, boat_model.h); adds the evaluations it made.
double UprightSpeed(const BoatModel& model, const Wind& wind, std::span<const double> controls,
                    double speed, const EquilibriumOptions& options, int* evaluations);

// Solves the two equations of equilibrium (3.1: drive = drag, heeling =
// righting moment) for speed and heel at fixed controls. Newton's method
// from guess is tried first; it is accepted only on the stable branch
// (drive falling with speed, where a disturbed boat returns to its speed).
// Otherwise the speed is bracketed from above: for each trial speed the
// balancing heel by Brent's method, and the largest speed at which the
// drive vanishes, which is the boat's sailing speed (at very low speeds the
// induced drag of the side force makes a second, false root). The returned
// residuals are evaluated at the returned state, and the status follows
// from them (Classify).
Equilibrium SolveEquilibrium(const BoatModel& model, const Wind& wind,
                             std::span<const double> controls, const Motion& guess,
                             const EquilibriumOptions& options = {});

}  // namespace orc::solver
