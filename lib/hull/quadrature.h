#pragma once

#include <span>
#include <vector>

namespace orc::hull {

// Weights w such that the integral along x of a sectional quantity sampled
// at nodes x[i] is sum(w[i] f[i]).
//
// Nodes are in non-decreasing x. A node with run_start[i] (or the same x as
// the node before it: a step, as at a double station) begins a new run, and
// nothing is integrated across the break. Within a run the quadratic through
// each pair of intervals is integrated (Simpson's rule on uneven spacing),
// an odd last interval with the quadratic through the last three nodes; a
// pair whose intervals differ by more than a factor of 4, and a run of two
// nodes, use the trapezoid, whose weights never turn negative.
std::vector<double> QuadratureWeights(std::span<const double> x, std::span<const char> run_start);

}  // namespace orc::hull
