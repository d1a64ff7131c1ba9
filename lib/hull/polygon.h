#pragma once

#include <limits>
#include <span>
#include <vector>

#include "lib/hull/waterplane.h"

namespace orc::hull {

// Integrals over the immersed part of one closed section contour, in the
// section frame of a waterplane (eta along the waterline, zeta depth below
// it). Exact for the polygon, by Green's theorem; the attenuated integrals
// (weight w = exp(-k zeta)) by 3-point Gauss-Legendre along each edge.
struct SectionMoments {
  double area = 0;       // immersed area, m2
  double eta = 0;        // integral of eta dA, m3
  double zeta = 0;       // integral of zeta dA, m3
  double chord = 0;      // length of the waterline inside the contour, m
  double chord_eta = 0;  // integral of eta along that waterline, m2
  // Depth of the deepest vertex below the waterline (negative when dry).
  double max_depth = -std::numeric_limits<double>::infinity();
  double area_w = 0;  // integral of w dA, m2
  double eta_w = 0;   // integral of eta w dA, m3
  double eta2_w = 0;  // integral of eta^2 w dA, m4

  SectionMoments& operator+=(const SectionMoments& o);
};

// Green's theorem sums over the edges of a closed contour in the station
// plane (edge i from point i to the next, the last back to the first), as
// prefix sums: [i] holds the sums over edges 0 .. i - 1, [n] over all n.
// Area, centroid and second moments transform exactly under the rotation to a
// section frame, so a waterline clip needs only the sums of its wet runs and
// the terms of the few edges it makes.
// Blocks of consecutive points with their bounding boxes let a waterline
// that misses a block skip its points.
struct ContourSums {
  struct Sum {
    double a2 = 0;  // sum of y_p z_q - y_q z_p: twice the signed area
    double sy = 0;  // sum of (y_p + y_q) times that: 6 int(y dA), signed
    double sz = 0;  // the same with z
  };
  struct Box {
    double y_low, y_high, z_low, z_high;
  };
  static constexpr size_t kBlock = 16;  // points
  std::vector<Sum> prefix;
  std::vector<Box> blocks;  // points kBlock b .. kBlock (b + 1) - 1
};
ContourSums SumContour(std::span<const Point2> contour);

// The immersed moments of a closed contour (either orientation). With
// attenuated false, the *_w fields stay zero and k is unused. sums are the
// contour's (SumContour), for the unattenuated moments; without them, or
// attenuated, every edge of the contour is walked.
SectionMoments ImmersedMoments(std::span<const Point2> contour, const ContourSums& sums,
                               const SectionFrame& frame, bool attenuated, double k);
SectionMoments ImmersedMoments(std::span<const Point2> contour, const SectionFrame& frame,
                               bool attenuated, double k);

// Area of a closed contour (positive) and its centroid.
double ContourArea(std::span<const Point2> contour);
Point2 ContourCentroid(std::span<const Point2> contour);

// The part of a closed contour where a*y + b*z <= c (Sutherland-Hodgman:
// for a non-convex contour the result may hold zero-width bridges along the
// cut, which add nothing to areas and moments).
std::vector<Point2> ClipContour(std::span<const Point2> contour, double a, double b, double c);
// The same into out (its storage reused).
void ClipContour(std::span<const Point2> contour, double a, double b, double c,
                 std::vector<Point2>* out);

// Signed turn (rad) at b walking a -> b -> c in the (y, z) plane; positive
// is a left turn (concave, as at a keel root when scanning a section down).
double SignedTurn(const Point2& a, const Point2& b, const Point2& c);

// Whether p lies strictly inside the closed contour (even-odd rule).
bool InsideContour(std::span<const Point2> contour, const Point2& p);

}  // namespace orc::hull
