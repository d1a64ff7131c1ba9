#include "lib/core/interpolation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lib/core/error.h"

namespace orc {

void CheckTable(std::span<const double> xs, size_t ny, const char* what) {
  Check(!xs.empty(), std::string(what) + ": empty table");
  Check(xs.size() == ny, std::string(what) + ": " + std::to_string(xs.size()) + " abscissae but " +
                             std::to_string(ny) + " values");
  for (size_t i = 1; i < xs.size(); ++i) {
    Check(xs[i] > xs[i - 1],
          std::string(what) + ": abscissae not strictly increasing at " + std::to_string(i));
  }
}

size_t FindSegment(std::span<const double> xs, double x) {
  auto it = std::upper_bound(xs.begin(), xs.end(), x);
  size_t i = it == xs.begin() ? 0 : size_t(it - xs.begin()) - 1;
  return std::min(i, xs.size() - 2);
}

double InterpolateLinear(std::span<const double> xs, std::span<const double> ys, double x,
                         Extrapolation outside) {
  Check(!xs.empty() && xs.size() == ys.size(), "InterpolateLinear: bad table");
  if (xs.size() == 1) return ys[0];
  if (outside == Extrapolation::kClamp) {
    if (x <= xs.front()) return ys.front();
    if (x >= xs.back()) return ys.back();
  }
  size_t i = FindSegment(xs, x);
  double t = (x - xs[i]) / (xs[i + 1] - xs[i]);
  return ys[i] + t * (ys[i + 1] - ys[i]);
}

namespace {

// Fritsch-Carlson slopes: zero at a local extremum of the data, the
// weighted harmonic mean of the neighbouring chords elsewhere, which keeps
// each segment monotone.
std::vector<double> MonotoneSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  std::vector<double> h(n - 1), d(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) return {d[0], d[0]};
  for (size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0) continue;
    const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
    m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
  }
  // Ends: the three-point formula, limited to keep monotone.
  auto end = [](double h0, double h1, double d0, double d1) {
    double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (s * d0 <= 0) return 0.0;
    if (d0 * d1 <= 0 && std::fabs(s) > std::fabs(3 * d0)) return 3 * d0;
    return s;
  };
  m[0] = end(h[0], h[1], d[0], d[1]);
  m[n - 1] = end(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
  return m;
}

}  // namespace

Table1D::Table1D(std::vector<double> xs, std::vector<double> ys, Extrapolation outside,
                 Interpolation between)
    : xs_(std::move(xs)), ys_(std::move(ys)), outside_(outside) {
  CheckTable(xs_, ys_.size(), "Table1D");
  if (between == Interpolation::kMonotoneCubic && xs_.size() > 2)
    slopes_ = MonotoneSlopes(xs_, ys_);
}

double Table1D::operator()(double x) const {
  // Checked when built: no per-call checks (tables sit in the solver's
  // inner loop).
  const size_t n = xs_.size();
  Check(n > 0, "Table1D: evaluated without points");
  if (n == 1) return ys_[0];
  if (outside_ == Extrapolation::kClamp) {
    if (x <= xs_.front()) return ys_.front();
    if (x >= xs_.back()) return ys_.back();
  }
  const size_t i = FindSegment(xs_, x);
  const double h = xs_[i + 1] - xs_[i];
  const double t = (x - xs_[i]) / h;
  if (slopes_.empty() || t < 0 || t > 1) return ys_[i] + t * (ys_[i + 1] - ys_[i]);
  const HermiteBasis b(t);
  return b.h00 * ys_[i] + b.h10 * h * slopes_[i] + b.h01 * ys_[i + 1] + b.h11 * h * slopes_[i + 1];
}

double Table1D::Slope(double x) const {
  const size_t n = xs_.size();
  Check(n > 0, "Table1D: evaluated without points");
  if (n == 1) return 0;
  if (outside_ == Extrapolation::kClamp && (x < xs_.front() || x > xs_.back())) return 0;
  const size_t i = FindSegment(xs_, x);
  const double h = xs_[i + 1] - xs_[i];
  const double t = (x - xs_[i]) / h;
  if (slopes_.empty() || t < 0 || t > 1) return (ys_[i + 1] - ys_[i]) / h;
  // The derivatives of the basis functions, by t, over h.
  return (6 * t * t - 6 * t) / h * ys_[i] + (3 * t * t - 4 * t + 1) * slopes_[i] +
         (6 * t - 6 * t * t) / h * ys_[i + 1] + (3 * t * t - 2 * t) * slopes_[i + 1];
}

CubicWeights CubicWeightsAt(std::span<const double> xs, double x) {
  Check(!xs.empty(), "CubicWeightsAt: empty table");
  CubicWeights w;
  const size_t n = xs.size();
  if (n == 1 || x <= xs.front()) {
    w.count = 1;
    w.weight[0] = 1;
    return w;
  }
  if (x >= xs.back()) {
    w.first = n - 1;
    w.count = 1;
    w.weight[0] = 1;
    return w;
  }
  const size_t i = FindSegment(xs, x);
  const double h = xs[i + 1] - xs[i];
  const HermiteBasis b((x - xs[i]) / h);
  // Weights over the points i-1 .. i+2 (some absent at the ends).
  std::array<double, 4> on{};  // on[k]: point i - 1 + k
  on[1] += b.h00;
  on[2] += b.h01;
  // Slope at point j, as weights: the chord of its neighbours (one-sided at
  // an end), each contribution scaled by h times its basis function.
  auto slope = [&](size_t j, double scale) {
    const size_t lo = j == 0 ? 0 : j - 1, hi = j + 1 < n ? j + 1 : j;
    const double span = xs[hi] - xs[lo];
    on[hi + 1 - i] += scale / span;
    on[lo + 1 - i] -= scale / span;
  };
  slope(i, b.h10 * h);
  slope(i + 1, b.h11 * h);
  const size_t first = i == 0 ? 1 : 0;
  const size_t last = i + 2 < n ? 3 : 2;
  w.first = i - 1 + first;
  for (size_t k = first; k <= last; ++k) w.weight[size_t(w.count++)] = on[k];
  return w;
}

Table2D::Table2D(std::vector<double> xs, std::vector<double> ys, std::vector<double> values)
    : xs_(std::move(xs)), ys_(std::move(ys)), values_(std::move(values)) {
  CheckTable(xs_, xs_.size(), "Table2D rows");
  CheckTable(ys_, ys_.size(), "Table2D columns");
  Check(values_.size() == xs_.size() * ys_.size(), "Table2D: value count does not match grid");
}

double Table2D::operator()(double x, double y) const {
  const size_t ny = ys_.size();
  auto along_y = [&](size_t row) {
    return InterpolateLinear(ys_, std::span<const double>(values_).subspan(row * ny, ny), y);
  };
  if (xs_.size() == 1) return along_y(0);
  double xc = std::clamp(x, xs_.front(), xs_.back());
  size_t i = FindSegment(xs_, xc);
  double t = (xc - xs_[i]) / (xs_[i + 1] - xs_[i]);
  return (1 - t) * along_y(i) + t * along_y(i + 1);
}

CubicSpline::CubicSpline(std::vector<double> xs, std::vector<double> ys)
    : xs_(std::move(xs)), ys_(std::move(ys)) {
  CheckTable(xs_, ys_.size(), "CubicSpline");
  Check(xs_.size() >= 2, "CubicSpline: needs at least two points");
  const size_t n = xs_.size();
  second_.assign(n, 0.0);
  // Tridiagonal system of the natural spline (y'' = 0 at both ends), solved
  // by the Thomas algorithm.
  std::vector<double> diag(n, 1.0), rhs(n, 0.0), upper(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    double h0 = xs_[i] - xs_[i - 1], h1 = xs_[i + 1] - xs_[i];
    double lower = h0 / 6.0;
    double d = (h0 + h1) / 3.0;
    double u = h1 / 6.0;
    double r = (ys_[i + 1] - ys_[i]) / h1 - (ys_[i] - ys_[i - 1]) / h0;
    double m = lower / diag[i - 1];
    diag[i] = d - m * upper[i - 1];
    rhs[i] = r - m * rhs[i - 1];
    upper[i] = u;
  }
  for (size_t i = n - 2; i >= 1; --i) {
    second_[i] = (rhs[i] - upper[i] * second_[i + 1]) / diag[i];
  }
}

size_t CubicSpline::Segment(double x) const { return FindSegment(xs_, x); }

double CubicSpline::operator()(double x) const {
  if (x < xs_.front()) return ys_.front() + (x - xs_.front()) * Derivative(xs_.front());
  if (x > xs_.back()) return ys_.back() + (x - xs_.back()) * Derivative(xs_.back());
  size_t i = Segment(x);
  double h = xs_[i + 1] - xs_[i];
  double a = (xs_[i + 1] - x) / h, b = (x - xs_[i]) / h;
  return a * ys_[i] + b * ys_[i + 1] +
         ((a * a * a - a) * second_[i] + (b * b * b - b) * second_[i + 1]) * h * h / 6.0;
}

double CubicSpline::Derivative(double x) const {
  double xc = std::clamp(x, xs_.front(), xs_.back());
  size_t i = Segment(xc);
  double h = xs_[i + 1] - xs_[i];
  double a = (xs_[i + 1] - xc) / h, b = (xc - xs_[i]) / h;
  return (ys_[i + 1] - ys_[i]) / h +
         (-(3 * a * a - 1) * second_[i] + (3 * b * b - 1) * second_[i + 1]) * h / 6.0;
}

}  // namespace orc
