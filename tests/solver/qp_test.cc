#include "lib/solver/qp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "lib/core/error.h"
#include "lib/solver/sqp.h"

namespace orc::solver {
namespace {

// The reference: every combination of bounds held at lower, upper or free,
// each an equality-constrained QP solved directly; the feasible one of least
// objective is the optimum of the strictly convex QP.
double BruteForce(const QpProblem& qp, Eigen::VectorXd* best_d) {
  const int n = int(qp.g.size()), me = int(qp.A.rows());
  double best = std::numeric_limits<double>::infinity();
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  for (int code = 0; code < combos; ++code) {
    std::vector<int> state(static_cast<size_t>(n), 0);
    int rest = code, fixed = 0;
    for (int i = 0; i < n; ++i) {
      state[size_t(i)] = rest % 3;
      rest /= 3;
      fixed += state[size_t(i)] != 0;
    }
    const int k = me + fixed;
    if (k > n) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + k);
    K.topLeftCorner(n, n) = qp.G;
    rhs.head(n) = -qp.g;
    int row = n;
    for (int i = 0; i < me; ++i, ++row) {
      K.block(row, 0, 1, n) = qp.A.row(i);
      K.block(0, row, n, 1) = qp.A.row(i).transpose();
      rhs(row) = qp.b(i);
    }
    for (int i = 0; i < n; ++i) {
      if (state[size_t(i)] == 0) continue;
      K(row, i) = K(i, row) = 1;
      rhs(row) = state[size_t(i)] == 1 ? qp.lower(i) : qp.upper(i);
      ++row;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (lu.rank() < n + k) continue;
    const Eigen::VectorXd sol = lu.solve(rhs);
    const Eigen::VectorXd d = sol.head(n);
    bool feasible = (qp.A * d - qp.b).lpNorm<Eigen::Infinity>() < 1e-9;
    for (int i = 0; i < n; ++i)
      feasible = feasible && d(i) >= qp.lower(i) - 1e-9 && d(i) <= qp.upper(i) + 1e-9;
    if (!feasible) continue;
    const double f = 0.5 * d.dot(qp.G * d) + qp.g.dot(d);
    if (f < best) {
      best = f;
      *best_d = d;
    }
  }
  return best;
}

TEST(Qp, MatchesTheBruteForceOptimumOnRandomProblems) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int solved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 7, me = trial % 3;  // up to the 8 variables it is built for
    QpProblem qp;
    Eigen::MatrixXd M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = u(rng);
    qp.G = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    qp.g = Eigen::VectorXd::NullaryExpr(n, [&] { return 3 * u(rng); });
    qp.A = Eigen::MatrixXd::NullaryExpr(me, n, [&] { return u(rng); });
    qp.b = Eigen::VectorXd::NullaryExpr(me, [&] { return 0.3 * u(rng); });
    qp.lower = Eigen::VectorXd::NullaryExpr(n, [&] { return -0.2 - std::fabs(u(rng)); });
    qp.upper = Eigen::VectorXd::NullaryExpr(n, [&] { return 0.2 + std::fabs(u(rng)); });
    Eigen::VectorXd reference;
    const double best = BruteForce(qp, &reference);
    const QpSolution s = SolveQp(qp);
    if (!std::isfinite(best)) {
      EXPECT_FALSE(s.feasible) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(s.feasible) << "trial " << trial;
    ++solved;
    // Unique optimum of a strictly convex QP: the same point to rounding.
    EXPECT_LT((s.d - reference).lpNorm<Eigen::Infinity>(), 1e-8) << "trial " << trial;
    // Stationarity with the reported multipliers, and their signs.
    const Eigen::VectorXd residual = qp.G * s.d + qp.g - qp.A.transpose() * s.y - s.z;
    EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), 1e-8) << "trial " << trial;
    for (int i = 0; i < n; ++i) {
      if (s.z(i) > 1e-12) {
        EXPECT_NEAR(s.d(i), qp.lower(i), 1e-9);
      }
      if (s.z(i) < -1e-12) {
        EXPECT_NEAR(s.d(i), qp.upper(i), 1e-9);
      }
    }
  }
  EXPECT_GT(solved, 200);
}

TEST(Qp, InconsistentConstraintsAreInfeasible) {
  QpProblem qp;
  qp.G = Eigen::MatrixXd::Identity(2, 2);
  qp.g = Eigen::VectorXd::Zero(2);
  qp.A = Eigen::MatrixXd(1, 2);
  qp.A << 1, 1;
  qp.b = Eigen::VectorXd::Constant(1, 5);  // d1 + d2 = 5 with |d| <= 1
  qp.lower = Eigen::VectorXd::Constant(2, -1);
  qp.upper = Eigen::VectorXd::Constant(2, 1);
  EXPECT_FALSE(SolveQp(qp).feasible);
}

TEST(Qp, AProblemLargerThanItIsBuiltForIsRefused) {
  QpProblem qp;
  qp.G = Eigen::MatrixXd::Identity(9, 9);
  qp.g = qp.lower = qp.upper = Eigen::VectorXd::Zero(9);
  qp.A = Eigen::MatrixXd(0, 9);
  EXPECT_THROW(SolveQp(qp), InternalError);
}

// Rosenbrock's valley on a circle, a classic of constrained optimisation:
// minimise (1 - x)^2 + 100 (y - x^2)^2 on x^2 + y^2 = 1.5 with y <= 0.8. On
// the circle alone the optimum is near y = 0.82, so the bound holds it.
TEST(Sqp, ConvergesOnACurvedConstraint) {
  SqpProblem p;
  p.lower = Eigen::Vector2d(-2, -2);
  p.upper = Eigen::Vector2d(2, 0.8);
  p.constraints = 1;
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    *g = Eigen::Vector2d(-2 * (1 - x(0)) - 400 * x(0) * (x(1) - x(0) * x(0)),
                         200 * (x(1) - x(0) * x(0)));
    return std::pow(1 - x(0), 2) + 100 * std::pow(x(1) - x(0) * x(0), 2);
  };
  p.evaluate = [](const Eigen::VectorXd& x, Eigen::VectorXd* c) {
    (*c)(0) = x.squaredNorm() - 1.5;
    return true;
  };
  const SqpResult r = SolveSqp(p, {Eigen::Vector2d(0.3, 0.3), {}, {}}, {});
  ASSERT_EQ(r.status, SqpStatus::kConverged) << SqpStatusName(r.status);
  EXPECT_NEAR(r.x(1), 0.8, 1e-8);
  EXPECT_NEAR(r.x(0), std::sqrt(1.5 - 0.64), 1e-8);
  EXPECT_LT(r.iterations, 40);
}

// A flat ridge and a warm start's Hessian far too stiff along it (as a
// neighbour's can be where two controls nearly trade one for the other:
// foil9's crew and foil lift at zero heel): maximise x on x = 1 - 0.001 (y
// - 0.5)^2, from y = 0.4 with the curvature 1e4 in y where the problem's is
// 0.002. The first step is 2e-8, below the step tolerance, though the
// Lagrangian's gradient there is 2e-4: the SQP goes on (the damped BFGS
// softens the Hessian along each step) to the top in 12 iterations, x
// within 1e-9 of 1. With the stationarity test off it stops where it
// starts, 1e-5 short.
TEST(Sqp, ASmallStepIsNoSolutionWhileTheGradientIsNot) {
  SqpProblem p;
  p.lower = Eigen::Vector2d(0, 0);
  p.upper = Eigen::Vector2d(2, 1);
  p.constraints = 1;
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    *g = Eigen::Vector2d(-1, 0);
    return -x(0);
  };
  p.evaluate = [](const Eigen::VectorXd& x, Eigen::VectorXd* c) {
    (*c)(0) = x(0) - (1 - 0.001 * std::pow(x(1) - 0.5, 2));
    return true;
  };
  Eigen::Matrix2d stiff;
  stiff << 1, 0, 0, 1e4;
  const SqpStart start{Eigen::Vector2d(1 - 1e-5, 0.4), stiff, Eigen::VectorXd::Constant(1, -1)};
  const SqpResult r = SolveSqp(p, start, {});
  ASSERT_EQ(r.status, SqpStatus::kConverged) << SqpStatusName(r.status);
  EXPECT_NEAR(r.x(0), 1, 1e-9);
  EXPECT_LT(r.iterations, 20);  // 12
  SqpOptions off;
  off.stationarity_tolerance = 1e9;
  const SqpResult early = SolveSqp(p, start, off);
  EXPECT_LT(early.x(0), 1 - 5e-6) << "the test can fail";
}

// A sail that cannot drive: the constraint x^2 + y^2 + 1 = 0 has no root,
// and its least violation within the bounds is at the origin. The SQP says
// infeasible and stops there, in a few iterations rather than its limit.
TEST(Sqp, AnInfeasibleProblemEndsAtItsLeastViolation) {
  SqpProblem p;
  p.lower = Eigen::Vector2d(-1, -1);
  p.upper = Eigen::Vector2d(1, 1);
  p.constraints = 1;
  p.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    *g = Eigen::Vector2d(-1, 0);
    return -x(0);
  };
  p.evaluate = [](const Eigen::VectorXd& x, Eigen::VectorXd* c) {
    (*c)(0) = x.squaredNorm() + 1;
    return true;
  };
  SqpOptions options;
  const SqpResult r = SolveSqp(p, {Eigen::Vector2d(0.7, -0.4), {}, {}}, options);
  EXPECT_EQ(r.status, SqpStatus::kInfeasible) << SqpStatusName(r.status);
  // Near the least violation (1, at the origin): it stops once an
  // iteration gains less than 1 %.
  EXPECT_NEAR(r.c(0), 1.0, 1e-2);
  EXPECT_LT(r.iterations, options.max_iterations / 2);
}

}  // namespace
}  // namespace orc::solver
