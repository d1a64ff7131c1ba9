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

// The immersed moments of a closed contour (either orientation). With
// attenuated false, the *_w fields stay zero and k is unused.
SectionMoments ImmersedMoments(std::span<const Point2> contour, const SectionFrame& frame,
                               bool attenuated, double k);

// Area of a closed contour (positive) and its centroid.
double ContourArea(std::span<const Point2> contour);
Point2 ContourCentroid(std::span<const Point2> contour);

// The part of a closed contour where a*y + b*z <= c (Sutherland-Hodgman:
// for a non-convex contour the result may hold zero-width bridges along the
// cut, which add nothing to areas and moments).
std::vector<Point2> ClipContour(std::span<const Point2> contour, double a, double b, double c);

// Signed turn (rad) at b walking a -> b -> c in the (y, z) plane; positive
// is a left turn (concave, as at a keel root when scanning a section down).
double SignedTurn(const Point2& a, const Point2& b, const Point2& c);

// Whether p lies strictly inside the closed contour (even-odd rule).
bool InsideContour(std::span<const Point2> contour, const Point2& p);

}  // namespace orc::hull
