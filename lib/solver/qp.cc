#include "lib/solver/qp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lib/core/error.h"

namespace orc::solver {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Violations and directions below this count as zero: the problems are
// scaled to variables of order one.
constexpr double kTiny = 1e-12;

// The working matrices live on the stack (the QP is solved ~50,000 times a
// polar; heap storage was most of its cost): at most kMaxN variables and
// kMaxRows equalities, as the VPP's problems have.
constexpr int kMaxN = 8, kMaxRows = 4, kMaxC = kMaxRows + 2 * kMaxN;
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxC, 1>;
using MatNC = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxN, kMaxC>;
using MatNN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxN, kMaxN>;
using MatCC = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxC, kMaxC>;

}  // namespace

QpSolution SolveQp(const QpProblem& qp) {
  const int n = int(qp.g.size());
  const int me = int(qp.A.rows());
  const int nc = me + 2 * n;
  if (n > kMaxN || me > kMaxRows) {
    throw InternalError("SolveQp: " + std::to_string(n) + " variables and " + std::to_string(me) +
                        " equalities, more than the " + std::to_string(kMaxN) + " and " +
                        std::to_string(kMaxRows) + " it is built for");
  }
  // Every constraint as s_i(d) = c_i' d - e_i, equalities first (s = 0),
  // then the lower bounds (d_j - lower_j >= 0) and the upper ones
  // (upper_j - d_j >= 0).
  MatNC C = MatNC::Zero(n, nc);
  Vec e(nc);
  for (int i = 0; i < me; ++i) {
    C.col(i) = qp.A.row(i).transpose();
    e(i) = qp.b(i);
  }
  for (int j = 0; j < n; ++j) {
    C(j, me + j) = 1;
    e(me + j) = qp.lower(j);
    C(j, me + n + j) = -1;
    e(me + n + j) = -qp.upper(j);
  }
  std::vector<bool> flipped(size_t(me), false);

  const Eigen::LLT<MatNN> llt(MatNN(qp.G));
  QpSolution out;
  if (llt.info() != Eigen::Success) return out;
  const MatNN Ginv = llt.solve(MatNN::Identity(n, n));

  Vec d = -Ginv * qp.g;
  std::vector<int> active;
  std::vector<double> u;  // multipliers of the active constraints
  active.reserve(size_t(nc));
  u.reserve(size_t(nc));
  auto slack = [&](int i) { return C.col(i).dot(d) - e(i); };
  auto drop = [&](size_t l) {
    active.erase(active.begin() + long(l));
    u.erase(u.begin() + long(l));
  };

  int next_equality = 0;
  const int max_iterations = 10 * (nc + 1);
  for (;;) {
    // The constraint to add: the next equality, else the most violated bound.
    int p = -1;
    if (next_equality < me) {
      p = next_equality;
      if (slack(p) > 0) {  // approach it from below, as an inequality
        C.col(p) = -C.col(p);
        e(p) = -e(p);
        flipped[size_t(p)] = !flipped[size_t(p)];
      }
    } else {
      double worst = -kTiny;
      for (int i = me; i < nc; ++i) {
        if (std::find(active.begin(), active.end(), i) != active.end()) continue;
        const double s = slack(i);
        if (s < worst) {
          worst = s;
          p = i;
        }
      }
      if (p < 0) break;  // every constraint holds: optimal
    }
    double up = 0;
    for (;;) {
      if (++out.iterations > max_iterations) return out;
      const Vec np = C.col(p);
      Vec z, r;
      const int k = int(active.size());
      if (k == 0) {
        z = Ginv * np;
      } else {
        MatNC N(n, k);
        for (int j = 0; j < k; ++j) N.col(j) = C.col(active[size_t(j)]);
        const MatNC GN = Ginv * N;
        const Eigen::LDLT<MatCC> m(MatCC(N.transpose() * GN));
        r = m.solve(GN.transpose() * np);
        z = Ginv * np - GN * r;
      }
      // Partial step: the largest that keeps the active bounds' multipliers
      // non-negative (equalities' multipliers are free).
      double t1 = kInf;
      int l = -1;
      for (int j = 0; j < k; ++j) {
        if (active[size_t(j)] < me || r(j) <= kTiny) continue;
        const double t = u[size_t(j)] / r(j);
        if (t < t1) {
          t1 = t;
          l = j;
        }
      }
      const double zn = z.dot(np);
      const bool dependent = zn <= kTiny * std::max(1.0, np.squaredNorm());
      const double t2 = dependent ? kInf : -slack(p) / zn;
      if (dependent && p < me && std::fabs(slack(p)) <= 1e-10) {
        ++next_equality;  // redundant with the active set
        break;
      }
      const double t = std::min(t1, t2);
      if (t == kInf) return out;  // no point satisfies the constraints
      if (!dependent) d += t * z;
      for (int j = 0; j < k; ++j) u[size_t(j)] -= t * r(j);
      up += t;
      if (t == t2) {
        active.push_back(p);
        u.push_back(up);
        if (p < me) ++next_equality;
        break;
      }
      drop(size_t(l));
    }
  }

  out.feasible = true;
  out.d = d;
  out.y = Eigen::VectorXd::Zero(me);
  out.z = Eigen::VectorXd::Zero(n);
  for (size_t j = 0; j < active.size(); ++j) {
    const int i = active[j];
    if (i < me) {
      out.y(i) = flipped[size_t(i)] ? -u[j] : u[j];
    } else if (i < me + n) {
      out.z(i - me) += u[j];
    } else {
      out.z(i - me - n) -= u[j];
    }
  }
  return out;
}

}  // namespace orc::solver
