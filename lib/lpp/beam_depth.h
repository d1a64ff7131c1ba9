#pragma once

#include "lib/hull/immersion.h"
#include "proto/rules_lpp.pb.h"

namespace orc::lpp {

// Effective beam, depth and maximum sections of the canoe body (4.2.5).
struct BeamDepth {
  double b_m = 0;      // B, eq 4.14
  double t_m = 0;      // T, eq 4.15
  double btr = 0;      // BTR, eq 4.13
  double ams1_m2 = 0;  // AMS1, maximum of int b dz over length (both sides)
  double ams2_m2 = 0;  // AMS2, maximum of int b exp(-10 z / LSM0) dz
  double x_ams1_m = 0;
};

// From an immersion of the canoe body carrying the attenuated integrals
// with k = attenuation / LSM0.
//
// Eq 4.14 with b the half-breadth of a horizontal slice:
//   (2/3) b^3 = int over the slice of y^2 dy, b = (1/2) int over it of dy,
// so B = 3.45 sqrt(2 int int y^2 w dA dx / int int w dA dx), w the
// attenuation. Heeled, y is measured along the waterline from the
// attenuated centroid of the immersed volume, which is the centreline
// upright. The maxima over length are taken between stations from the
// parabola through the largest station and its neighbours.
BeamDepth ComputeBeamDepth(const hull::Immersion& canoe, const orc::v1::BeamDepthRules& rules);

// The maximum of a quantity sampled at the measured stations of an
// immersion: the vertex of the parabola through the largest station value
// and its neighbours when it lies between them, else the largest value.
double SmoothMaximum(const hull::Immersion& im, double (*value)(const hull::Node&), double* x_at);

}  // namespace orc::lpp
