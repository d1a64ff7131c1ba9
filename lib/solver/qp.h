#pragma once

#include <Eigen/Dense>

namespace orc::solver {

// A small dense strictly convex quadratic programme, the subproblem of the
// SQP method (sqp.h):
//
//   minimise 1/2 d' G d + g' d   subject to   A d = b,   lower <= d <= upper
//
// with G symmetric positive definite, A of full row rank (a few rows) and
// lower <= 0 <= upper. The VPP's problems have at most eight variables, so
// every step re-solves its small systems from scratch instead of updating
// factorisations.
struct QpProblem {
  Eigen::MatrixXd G;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;  // rows: equality constraints (may be empty)
  Eigen::VectorXd b;
  Eigen::VectorXd lower, upper;
};

struct QpSolution {
  bool feasible = false;
  Eigen::VectorXd d;
  // Multipliers: y for A d = b (G d + g = A' y + z), z for the bounds
  // (positive at a lower bound, negative at an upper one, 0 when free).
  Eigen::VectorXd y, z;
  int iterations = 0;
};

// The dual active-set method of Goldfarb and Idnani: starts from the
// unconstrained minimum, adds the equalities, then the most violated bound
// until none is violated, dropping a bound whose multiplier would change
// sign. It needs no feasible start; feasible = false when the constraints
// admit no point (the linearised equilibrium cannot be met within the
// bounds).
QpSolution SolveQp(const QpProblem& problem);

}  // namespace orc::solver
