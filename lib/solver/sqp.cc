#include "lib/solver/sqp.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lib/solver/qp.h"

namespace orc::solver {
namespace {

struct Point {
  Eigen::VectorXd x, c, g;
  double f = 0;
  bool ok = false;
};

// The damping of Powell keeps the quasi-Newton Hessian positive definite
// where the Lagrangian's curvature along the step is negative or small.
void DampedBfgs(const Eigen::VectorXd& s, const Eigen::VectorXd& y, Eigen::MatrixXd* B) {
  const Eigen::VectorXd Bs = *B * s;
  const double sBs = s.dot(Bs);
  if (!(sBs > 1e-300)) return;
  const double sy = s.dot(y);
  const double theta = sy >= 0.2 * sBs ? 1.0 : 0.8 * sBs / (sBs - sy);
  const Eigen::VectorXd r = theta * y + (1 - theta) * Bs;
  const double sr = s.dot(r);
  if (!(sr > 1e-300)) return;
  *B += r * r.transpose() / sr - Bs * Bs.transpose() / sBs;
}

// The Lagrangian's gradient at the QP's solution d, on the variables that
// do not end on a bound: the QP's optimality (B d + g = J' y + z, z zero off
// the bounds) makes it -(B d) there.
double FreeStationarity(const Eigen::MatrixXd& B, const Eigen::VectorXd& d,
                        const Eigen::VectorXd& x, const Eigen::VectorXd& lo,
                        const Eigen::VectorXd& hi) {
  const Eigen::VectorXd bd = B * d;
  double worst = 0;
  for (long i = 0; i < d.size(); ++i) {
    const double to = x(i) + d(i);
    const double margin = 1e-12 * (1 + std::fabs(to));
    if (to > lo(i) + margin && to < hi(i) - margin) worst = std::max(worst, std::fabs(bd(i)));
  }
  return worst;
}

Eigen::VectorXd Clamp(const Eigen::VectorXd& x, const Eigen::VectorXd& lo,
                      const Eigen::VectorXd& hi) {
  return x.cwiseMax(lo).cwiseMin(hi);
}

}  // namespace

bool SqpOptions::IsValid(std::string* why) const {
  std::string problem;
  if (max_iterations < 1)
    problem = "max_iterations must be >= 1";
  else if (!(constraint_tolerance > 0))
    problem = "constraint_tolerance must be > 0";
  else if (!(step_tolerance > 0))
    problem = "step_tolerance must be > 0";
  else if (!(objective_tolerance > 0))
    problem = "objective_tolerance must be > 0";
  else if (!(stationarity_tolerance > 0))
    problem = "stationarity_tolerance must be > 0";
  else if (!(difference_step > 0 && difference_step < 1e-2))
    problem = "difference_step must be in (0, 0.01)";
  else if (!(armijo > 0 && armijo < 0.5))
    problem = "armijo must be in (0, 0.5)";
  else if (max_backtracks < 1)
    problem = "max_backtracks must be >= 1";
  if (why) *why = problem;
  return problem.empty();
}

const char* SqpStatusName(SqpStatus status) {
  switch (status) {
    case SqpStatus::kConverged: return "converged";
    case SqpStatus::kInfeasible: return "infeasible";
    case SqpStatus::kMaxIterations: return "iteration limit";
    case SqpStatus::kStalled: return "stalled";
    case SqpStatus::kFailed: return "model failed";
  }
  return "?";
}

SqpResult SolveSqp(const SqpProblem& problem, const SqpStart& start, const SqpOptions& options) {
  const long n = problem.lower.size();
  const int m = problem.constraints;
  SqpResult out;
  auto evaluate = [&](const Eigen::VectorXd& x, Point* p) {
    p->x = x;
    p->c.resize(m);
    ++out.evaluations;
    p->ok = problem.evaluate(x, &p->c) && p->c.allFinite();
    p->f = problem.objective(x, &p->g);
    return p->ok;
  };
  // Forward differences, stepping inward at an upper bound.
  auto jacobian = [&](const Point& p, Eigen::MatrixXd* J) {
    J->resize(m, n);
    Eigen::VectorXd c(m);
    for (long i = 0; i < n; ++i) {
      if (problem.column && problem.column(p.x, i, &c) && c.allFinite()) {
        J->col(i) = c;
        continue;
      }
      for (double h : {options.difference_step, -options.difference_step}) {
        if (p.x(i) + h > problem.upper(i) || p.x(i) + h < problem.lower(i)) continue;
        Eigen::VectorXd x = p.x;
        x(i) += h;
        ++out.evaluations;
        if (problem.evaluate(x, &c) && c.allFinite()) {
          J->col(i) = (c - p.c) / h;
          break;
        }
        if (h < 0) return false;
      }
    }
    return true;
  };

  Point cur;
  Eigen::MatrixXd J;
  if (!evaluate(Clamp(start.x, problem.lower, problem.upper), &cur) || !jacobian(cur, &J)) {
    out.x = cur.x;
    out.c = cur.c;
    return out;
  }
  Eigen::MatrixXd B = start.hessian.rows() == n ? start.hessian : Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd lambda =
      start.multipliers.size() == m ? start.multipliers : Eigen::VectorXd::Zero(m);
  double mu = 0;
  double last_violation = HUGE_VAL;
  int slow_restorations = 0;
  out.status = SqpStatus::kMaxIterations;

  for (out.iterations = 0; out.iterations < options.max_iterations; ++out.iterations) {
    QpProblem qp{B, cur.g, J, -cur.c, problem.lower - cur.x, problem.upper - cur.x};
    QpSolution step = SolveQp(qp);
    const bool restoration = !step.feasible;
    if (restoration) {
      // Least violation of the linearised constraints within the bounds,
      // lightly regularised by the Hessian.
      QpProblem r{J.transpose() * J + 1e-8 * B,
                  J.transpose() * cur.c,
                  Eigen::MatrixXd(0, n),
                  Eigen::VectorXd(0),
                  qp.lower,
                  qp.upper};
      step = SolveQp(r);
      if (!step.feasible) {
        out.status = SqpStatus::kInfeasible;
        break;
      }
    }
    const Eigen::VectorXd& d = step.d;
    const double violation = cur.c.lpNorm<Eigen::Infinity>();
    const double step_size = d.lpNorm<Eigen::Infinity>();
    if (options.trace) {
      std::ostringstream line;
      line << "sqp " << out.iterations << (restoration ? " restoration" : "") << ": f " << cur.f
           << " c [" << cur.c.transpose() << "] |c| " << violation << " |d| " << step_size << " x ["
           << cur.x.transpose() << "] d [" << d.transpose() << "] evaluations " << out.evaluations;
      options.trace(line.str());
    }
    if (!restoration && violation <= options.constraint_tolerance &&
        (step_size <= options.step_tolerance ||
         std::fabs(cur.g.dot(d)) <= options.objective_tolerance) &&
        FreeStationarity(B, d, cur.x, problem.lower, problem.upper) <=
            options.stationarity_tolerance) {
      lambda = step.y;
      out.status = SqpStatus::kConverged;
      break;
    }
    if (restoration && step_size <= options.step_tolerance) {
      out.status = SqpStatus::kInfeasible;
      break;
    }
    // Restoration that no longer reduces the violation (by 1 % an
    // iteration, twice running) is at the least violation the bounds allow:
    // the problem is infeasible there (a sail that cannot drive at this
    // angle), and crawling on costs evaluations for nothing.
    if (restoration) {
      slow_restorations = violation > 0.99 * last_violation ? slow_restorations + 1 : 0;
      if (slow_restorations >= 2) {
        out.status = SqpStatus::kInfeasible;
        break;
      }
    }
    last_violation = violation;
    if (!restoration) mu = std::max(mu, 1.1 * step.y.lpNorm<Eigen::Infinity>() + 1e-8);
    auto merit = [&](const Point& p) {
      return restoration ? 0.5 * p.c.squaredNorm() : p.f + mu * p.c.lpNorm<1>();
    };
    const double slope = restoration ? cur.c.dot(J * d) : cur.g.dot(d) - mu * cur.c.lpNorm<1>();
    const double merit0 = merit(cur);
    Point trial;
    bool accepted = false;
    double alpha = 1;
    for (int k = 0; k < options.max_backtracks && !accepted; ++k, alpha *= 0.5) {
      if (evaluate(Clamp(cur.x + alpha * d, problem.lower, problem.upper), &trial) &&
          merit(trial) <= merit0 + options.armijo * alpha * std::min(slope, 0.0)) {
        accepted = true;
        break;
      }
      if (k == 0 && !restoration && trial.ok && m > 0) {
        // Second-order correction: the least-norm step back onto the
        // constraints' curvature at the trial point.
        const Eigen::MatrixXd JJt = J * J.transpose();
        const Eigen::VectorXd correction = -J.transpose() * JJt.ldlt().solve(trial.c);
        Point soc;
        if (evaluate(Clamp(cur.x + d + correction, problem.lower, problem.upper), &soc) &&
            merit(soc) <= merit0 + options.armijo * std::min(slope, 0.0)) {
          trial = soc;
          accepted = true;
        }
      }
    }
    if (options.trace) {
      std::ostringstream line;
      line << "  line search: merit " << merit0 << " slope " << slope << " mu " << mu
           << (accepted ? " accepted alpha " : " rejected, last alpha ") << alpha << " trial merit "
           << (trial.ok ? merit(trial) : std::nan("")) << " |c| "
           << trial.c.lpNorm<Eigen::Infinity>();
      options.trace(line.str());
    }
    if (!accepted) {
      // At the noise of the model's own tolerances: met and with nothing
      // left to gain, the point is a solution.
      const bool met = !restoration && violation <= options.constraint_tolerance &&
                       std::fabs(cur.g.dot(d)) <= 100 * options.objective_tolerance;
      out.status = met ? SqpStatus::kConverged : SqpStatus::kStalled;
      if (met) lambda = step.y;
      break;
    }
    Eigen::MatrixXd Jn;
    if (!jacobian(trial, &Jn)) {
      out.status = SqpStatus::kStalled;
      break;
    }
    if (!restoration) {
      // y of the BFGS pair: the change of the Lagrangian's gradient with the
      // new multipliers (G d + g = J' y + z: grad L = g - J' y).
      const Eigen::VectorXd s = trial.x - cur.x;
      const Eigen::VectorXd y =
          (trial.g - Jn.transpose() * step.y) - (cur.g - J.transpose() * step.y);
      DampedBfgs(s, y, &B);
      lambda = step.y;
    }
    cur = std::move(trial);
    J = std::move(Jn);
  }
  out.x = cur.x;
  out.c = cur.c;
  out.f = cur.f;
  out.jacobian = J;
  out.hessian = B;
  out.multipliers = lambda;
  return out;
}

}  // namespace orc::solver
