#pragma once

#include <array>
#include <span>
#include <vector>

namespace orc {

// Tables are data; every stage interpolates them through these routines.

// What a table does outside its first and last abscissa.
enum class Extrapolation {
  kClamp,   // hold the end value
  kLinear,  // continue the end segment
};

// Piecewise-linear interpolation in a table with strictly increasing xs.
// Throws InternalError on mismatched sizes or fewer than one point.
double InterpolateLinear(std::span<const double> xs, std::span<const double> ys, double x,
                         Extrapolation outside = Extrapolation::kClamp);

// How a table runs between its points.
enum class Interpolation {
  kLinear,
  // Monotone piecewise cubic (Fritsch and Carlson): through the same points,
  // continuous in slope, and never overshooting them, so that a quantity a
  // solver varies (heel, flat, AWA) has no kink for an optimum to sit on.
  kMonotoneCubic,
};

// The cubic Hermite basis on [0, 1]: a segment of width h from (y0, slope
// m0) to (y1, m1) is h00 y0 + h10 h m0 + h01 y1 + h11 h m1 at t.
struct HermiteBasis {
  double h00, h10, h01, h11;
  explicit HermiteBasis(double t)
      : h00((2 * t - 3) * t * t + 1),
        h10(((t - 2) * t + 1) * t),
        h01((3 - 2 * t) * t * t),
        h11((t - 1) * t * t) {}
};

// A 1-D table owning its points, for repeated evaluation.
class Table1D {
 public:
  Table1D() = default;
  Table1D(std::vector<double> xs, std::vector<double> ys,
          Extrapolation outside = Extrapolation::kClamp,
          Interpolation between = Interpolation::kLinear);
  double operator()(double x) const;
  // The table's slope at x (0 where it is held outside its points).
  double Slope(double x) const;
  const std::vector<double>& xs() const { return xs_; }
  const std::vector<double>& ys() const { return ys_; }

 private:
  std::vector<double> xs_, ys_;
  std::vector<double> slopes_;  // at the points, for kMonotoneCubic
  Extrapolation outside_ = Extrapolation::kClamp;
};

// The weights of a C1 cubic through values at xs (cubic Hermite with the
// slope at each point that of the chord between its neighbours, one-sided
// at the ends): the value at x is sum_k weight[k] y[first + k], a linear
// combination of at most four neighbouring points, so it also blends whole
// records tabulated at xs. Exact at the points, held at the end values
// outside them.
struct CubicWeights {
  size_t first = 0;
  int count = 0;
  std::array<double, 4> weight{};
};
CubicWeights CubicWeightsAt(std::span<const double> xs, double x);

// Bilinear interpolation on a rectangular grid: values[i * ys.size() + j] is
// the value at (xs[i], ys[j]). Clamped to the grid outside it.
class Table2D {
 public:
  Table2D() = default;
  Table2D(std::vector<double> xs, std::vector<double> ys, std::vector<double> values);
  double operator()(double x, double y) const;
  const std::vector<double>& xs() const { return xs_; }
  const std::vector<double>& ys() const { return ys_; }

 private:
  std::vector<double> xs_, ys_, values_;
};

// Natural cubic spline through (xs, ys), strictly increasing xs, at least two
// points (two points give a straight line). Outside the points it continues
// with the end slope (linear), which keeps it bounded.
class CubicSpline {
 public:
  CubicSpline() = default;
  CubicSpline(std::vector<double> xs, std::vector<double> ys);
  double operator()(double x) const;
  double Derivative(double x) const;

 private:
  size_t Segment(double x) const;
  std::vector<double> xs_, ys_, second_;  // second_: y'' at the knots
};

// Index i with xs[i] <= x < xs[i+1], clamped to [0, n-2]; xs has >= 2 points.
size_t FindSegment(std::span<const double> xs, double x);

// Throws InternalError unless xs is strictly increasing and matches ys.
void CheckTable(std::span<const double> xs, size_t ny, const char* what);

}  // namespace orc
