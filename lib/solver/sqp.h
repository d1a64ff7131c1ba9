#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>

namespace orc::solver {

// A small smooth nonlinear programme in scaled variables (each of order one
// over its range):
//
//   minimise f(x)   subject to   c(x) = 0,   lower <= x <= upper
//
// f is cheap with an analytic gradient (the VPP's objectives are the speed
// or the speed made good); c is the expensive boat model, differentiated
// here by forward differences.
struct SqpProblem {
  Eigen::VectorXd lower, upper;
  std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* gradient)> objective;
  int constraints = 0;
  // Fills c(x); false where the model cannot be evaluated (a state outside
  // its range, a non-finite result), which the line search steps back from.
  std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd* c)> evaluate;
  // Optional: fills dc/dx_i in closed form and returns true, or returns
  // false and the column is differenced.
  std::function<bool(const Eigen::VectorXd& x, long i, Eigen::VectorXd* dc)> column;
};

struct SqpOptions {
  int max_iterations = 40;
  double constraint_tolerance = 1e-9;  // max |c_i|
  // The iteration ends, the constraints met, when the step is this small in
  // every variable, or when the objective it predicts to gain is this small
  // (a control that hardly matters wanders far for nothing).
  double step_tolerance = 1e-7;
  double objective_tolerance = 1e-9;
  // And, either way, the Lagrangian's gradient on the variables the bounds
  // leave free is this small: a step made small by a quasi-Newton Hessian
  // far stiffer than the problem (a neighbour's, on a flat ridge of the
  // objective) is no solution.
  double stationarity_tolerance = 1e-6;
  double difference_step = 1e-7;  // forward-difference step in x
  // Merit-function line search (L1 penalty): sufficient decrease and the
  // number of halvings tried.
  double armijo = 1e-4;
  int max_backtracks = 12;
  // Called with a line per iteration when set (Ceres' IterationCallback):
  // for studying a point that does not converge.
  std::function<void(const std::string&)> trace;

  bool IsValid(std::string* why) const;
};

// Where an SQP run starts, and what it hands to the next one (continuation
// along the wind angles keeps the Hessian and multipliers of the neighbour).
struct SqpStart {
  Eigen::VectorXd x;
  Eigen::MatrixXd hessian;  // empty: the identity
  Eigen::VectorXd multipliers;
};

enum class SqpStatus {
  kConverged,      // constraints met, step below tolerance (a KKT point)
  kInfeasible,     // no point met the constraints within the bounds; x is the least violation
  kMaxIterations,  // x is the last iterate
  kStalled,        // the line search found no better point along the step; x is the last iterate
  kFailed,         // the model could not be evaluated at the start
};

const char* SqpStatusName(SqpStatus status);

struct SqpResult {
  SqpStatus status = SqpStatus::kFailed;
  Eigen::VectorXd x, c;
  Eigen::MatrixXd jacobian;  // of c at x
  Eigen::MatrixXd hessian;   // quasi-Newton Hessian of the Lagrangian
  Eigen::VectorXd multipliers;
  double f = 0;
  int iterations = 0;
  int evaluations = 0;  // calls of evaluate
};

// Sequential quadratic programming: each iteration solves the QP of the
// quadratic model of the Lagrangian (damped BFGS) with the linearised
// constraints and the bounds (qp.h), steps along it with a backtracking
// line search on the L1 merit function (with a second-order correction
// against the Maratos effect), and re-linearises. A linearisation that the
// bounds make unsatisfiable is answered by a restoration step that reduces
// the constraint violation instead.
SqpResult SolveSqp(const SqpProblem& problem, const SqpStart& start, const SqpOptions& options);

}  // namespace orc::solver
