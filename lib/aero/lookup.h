#pragma once

#include <algorithm>
#include <vector>

#include "lib/core/interpolation.h"

namespace orc::aero {

// The sails' tables in the model's inner loop: located as InterpolateLinear
// locates (held at the ends), on tables checked when the model is built,
// without per-call checks, with one search shared by the columns of a
// table, and evaluated as the monotone cubic carried by values and slopes.

// Where x falls in a strictly increasing grid: segment i and weight t.
struct GridPosition {
  size_t i = 0;
  double t = 0;
};

inline GridPosition Locate(const std::vector<double>& xs, double x) {
  if (xs.size() == 1 || x <= xs.front()) return {0, 0};
  if (x >= xs.back()) return {xs.size() - 2, 1};
  const size_t i = FindSegment(xs, x);
  return {i, (x - xs[i]) / (xs[i + 1] - xs[i])};
}

// Several strictly increasing grids located at the same x (the sails'
// tables at one AWA) with one search: in the union of their points, whose
// segment at x (Row) lies within one segment of every grid, kept in a table.
// Locate(k, grid, row, x) is Locate(grid, x) for grid the kth of those it was
// built from, to the bit: the points of a grid at or below x are those at or
// below the union's point that starts the row.
class SharedGrid {
 public:
  SharedGrid() = default;
  explicit SharedGrid(const std::vector<const std::vector<double>*>& grids) : count_(grids.size()) {
    for (const std::vector<double>* g : grids) points_.insert(points_.end(), g->begin(), g->end());
    std::sort(points_.begin(), points_.end());
    points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
    for (size_t row = 0; row + 1 < points_.size(); ++row) {
      for (const std::vector<double>* g : grids)
        segments_.push_back(g->size() > 1 ? FindSegment(*g, points_[row]) : 0);
    }
  }

  size_t Row(double x) const { return points_.size() > 1 ? FindSegment(points_, x) : 0; }

  GridPosition Locate(size_t k, const std::vector<double>& xs, size_t row, double x) const {
    if (xs.size() == 1 || x <= xs.front()) return {0, 0};
    if (x >= xs.back()) return {xs.size() - 2, 1};
    const size_t i = segments_[row * count_ + k];
    return {i, (x - xs[i]) / (xs[i + 1] - xs[i])};
  }

 private:
  size_t count_ = 0;
  std::vector<double> points_;
  std::vector<size_t> segments_;  // row by row, one per grid
};

// The cubic Hermite value at p on a grid xs with values ys and slopes ms
// (held at the end values outside, as Locate places them).
inline double CubicAt(const std::vector<double>& xs, const std::vector<double>& ys,
                      const std::vector<double>& ms, GridPosition p) {
  if (p.t == 0) return ys[p.i];
  if (p.t == 1) return ys[p.i + 1];
  const HermiteBasis b(p.t);
  const double h = xs[p.i + 1] - xs[p.i];
  return b.h00 * ys[p.i] + b.h10 * h * ms[p.i] + b.h01 * ys[p.i + 1] + b.h11 * h * ms[p.i + 1];
}

// A table of the aero rules (linear or monotone cubic, as it was built).
inline double Lookup(const Table1D& table, double x) { return table(x); }

}  // namespace orc::aero
