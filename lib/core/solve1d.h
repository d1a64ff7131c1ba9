#pragma once

#include <functional>

namespace orc {

// One-dimensional root finding and optimisation, shared by every stage.

struct Root1D {
  double x = 0;
  double f = 0;  // f(x)
  int evaluations = 0;
  bool converged = false;  // |interval| <= tolerance, or f(x) == 0
};

// Brent's method (inverse quadratic interpolation safeguarded by bisection)
// for f(x) = 0 in [a, b], where f(a) and f(b) differ in sign. Returns
// converged = false, x at the end nearer zero, when they do not; and after
// max_evaluations.
Root1D FindRoot(const std::function<double(double)>& f, double a, double b, double tolerance,
                int max_evaluations = 100);
// The same with f(a) and f(b) already known (saves two evaluations).
Root1D FindRoot(const std::function<double(double)>& f, double a, double fa, double b, double fb,
                double tolerance, int max_evaluations = 100);

struct Max1D {
  double x = 0;
  double f = 0;  // f(x), the largest value found
  int evaluations = 0;
};

// Golden-section search for the maximum of a unimodal f on [a, b], to
// tolerance in x; the ends are evaluated too, so a maximum on the boundary is
// found.
Max1D MaximizeGolden(const std::function<double(double)>& f, double a, double b, double tolerance,
                     int max_evaluations = 100);

}  // namespace orc
