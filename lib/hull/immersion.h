#pragma once

#include <vector>

#include "lib/hull/polygon.h"
#include "lib/hull/sections.h"
#include "lib/hull/waterplane.h"

namespace orc::hull {

// What ImmerseBody computes besides areas, centroids and waterlines.
struct ImmersionOptions {
  bool attenuated = false;  // the exp(-k zeta) weighted integrals
  double k = 0;             // attenuation rate, 1/m
};

// The immersed section of one body at one integration node along x.
struct Node {
  double x = 0;
  SectionMoments m;
  Point2 centroid_moment;  // integral of (y, z) dA in the station plane, m3
  int station = -1;        // index of the measured station; -1 for an added node
  bool run_start = false;
};

// One body (or several) below a waterplane, integrated along x over the
// measured stations, with a node added where the waterline ends between two
// stations and nodes refined towards a waterline end where the sections
// vanish (see ImmerseBody).
struct Immersion {
  // The measured stations and the waterline ends, in order of x.
  std::vector<Node> nodes;
  // The quadrature: points (the nodes, and the modelled end zones) with
  // their weights. Not in one order of x where two end zones are blended.
  std::vector<Node> points;
  std::vector<double> weights;

  double volume = 0;           // m3
  Point3 moment;               // integral of (x, y, z) dV, m4
  double waterplane_area = 0;  // integral of the waterline chord, m2
  double waterplane_x = 0;     // integral of chord x, m3
  double waterplane_xx = 0;    // integral of chord x^2, m4
  double waterplane_eta = 0;   // integral of the chord's eta moment, m3
  double x_forward = 0;        // forward end of the waterline (m from the stem)
  double x_aft = 0;            // aft end of the waterline
  double max_chord = 0;        // widest waterline of a measured station, m
  double max_area = 0;         // largest immersed section of a measured station, m2
  double x_max_area = 0;
  double max_depth = 0;  // deepest point below the waterline, m (0 when dry)
  bool immersed = false;
  ImmersionOptions options;  // what the attenuated integrals were computed with

  Point3 Centroid() const;  // centre of the immersed volume (body frame)
  double Lcf() const;       // x of the waterplane centroid
  // The integral of f(node) dx with the quadrature weights.
  template <class F>
  double Integrate(F f) const {
    double sum = 0;
    for (size_t i = 0; i < points.size(); ++i) sum += weights[i] * f(points[i]);
    return sum;
  }

  // Adds the volume integrals of another body (appendages to the canoe body).
  void AddVolume(const Immersion& other);
};

// The contour sums of every piece of a geometry (SumContour), made once for
// the many flotations of a hull.
struct GeometrySums {
  GeometrySums() = default;
  explicit GeometrySums(const HullGeometry& geometry);
  std::vector<std::vector<ContourSums>> pieces;  // [station][piece]
};

// The immersed part of one body.
//
// Sections are exact polygons; along x the sectional integrals are
// integrated with QuadratureWeights. Where the waterline ends between two
// stations (the profile crosses it), a node with zero section is added at
// the crossing, found by linear interpolation of the depth of the deepest
// point. From a vanishing end of the waterline to the first station beyond
// it (the end zone), points are refined geometrically with the sectional
// quantities of a model through that station and the next: powers of the
// distance from the end where the area grows faster than linearly (a bow,
// both breadth and depth vanishing), else the quadratic through zero at the
// end (linear where it would turn negative). So integrands with an infinite
// slope at the end (the A^t of eq 4.12) converge. While that first station
// is nearer the end than half the next spacing, the zone is blended
// linearly with the zone to the second station, so that the integrals
// change smoothly as stations near the ends wet and dry.
// sums, where given, are GeometrySums(geometry): a model floated many times
// makes them once; without them each section makes its own.
Immersion ImmerseBody(const HullGeometry& geometry, int body, const Waterplane& plane,
                      const ImmersionOptions& options, const GeometrySums* sums = nullptr);

}  // namespace orc::hull
