#include "lib/hull/quadrature.h"

#include "lib/core/error.h"

namespace orc::hull {
namespace {

constexpr double kMaxSpacingRatio = 4.0;

bool Balanced(double h1, double h2) {
  return h1 > 0 && h2 > 0 && h1 <= kMaxSpacingRatio * h2 && h2 <= kMaxSpacingRatio * h1;
}

void Trapezoid(std::span<const double> x, size_t i, std::vector<double>* w) {
  const double h = x[i + 1] - x[i];
  (*w)[i] += 0.5 * h;
  (*w)[i + 1] += 0.5 * h;
}

// Nodes [first, last] of one run.
void Run(std::span<const double> x, size_t first, size_t last, std::vector<double>* w) {
  const size_t n = last - first + 1;
  if (n < 2) return;
  if (n == 2) {
    Trapezoid(x, first, w);
    return;
  }
  size_t i = first;
  for (; i + 2 <= last; i += 2) {
    const double h1 = x[i + 1] - x[i], h2 = x[i + 2] - x[i + 1];
    if (!Balanced(h1, h2)) {
      Trapezoid(x, i, w);
      Trapezoid(x, i + 1, w);
      continue;
    }
    const double h = h1 + h2;
    (*w)[i] += h / 6.0 * (2.0 - h2 / h1);
    (*w)[i + 1] += h * h * h / (6.0 * h1 * h2);
    (*w)[i + 2] += h / 6.0 * (2.0 - h1 / h2);
  }
  if (i < last) {
    // One interval left, [i, last]: the quadratic through i-1, i, last.
    const double h1 = x[i] - x[i - 1], h2 = x[last] - x[i];
    if (!Balanced(h1, h2)) {
      Trapezoid(x, i, w);
      return;
    }
    (*w)[i - 1] += -h2 * h2 * h2 / (6.0 * h1 * (h1 + h2));
    (*w)[i] += h2 * (h2 + 3.0 * h1) / (6.0 * h1);
    (*w)[last] += h2 * (2.0 * h2 + 3.0 * h1) / (6.0 * (h1 + h2));
  }
}

}  // namespace

std::vector<double> QuadratureWeights(std::span<const double> x, std::span<const char> run_start) {
  Check(run_start.empty() || run_start.size() == x.size(),
        "QuadratureWeights: run_start does not match the nodes");
  std::vector<double> w(x.size(), 0.0);
  size_t first = 0;
  for (size_t i = 1; i <= x.size(); ++i) {
    const bool breaks = i == x.size() || x[i] <= x[i - 1] || (!run_start.empty() && run_start[i]);
    if (breaks) {
      Run(x, first, i - 1, &w);
      first = i;
    }
  }
  return w;
}

}  // namespace orc::hull
