#pragma once

#include <vector>

#include "lib/core/interpolation.h"

namespace orc::aero {

// Linear interpolation held at the ends, as InterpolateLinear does, for the
// model's inner loop: on tables checked when the model is built, without the
// per-call checks (whose message InterpolateLinear builds on every call),
// and with one search shared by the columns of a table.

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

inline double ValueAt(const std::vector<double>& ys, GridPosition p) {
  return p.t == 0 ? ys[p.i] : ys[p.i] + p.t * (ys[p.i + 1] - ys[p.i]);
}

// A table of the aero rules (linear or monotone cubic, as it was built).
inline double Lookup(const Table1D& table, double x) { return table(x); }

}  // namespace orc::aero
