#pragma once

#include <array>
#include <vector>

#include "lib/hull/sections.h"
#include "lib/hull/waterplane.h"

namespace orc::hull {

// The surface of one body as triangles, for wetted areas: each piece's
// surface curve is resampled at equal fractions of its length, and the
// corresponding points of neighbouring stations are joined (a ruled surface
// between stations, exact for developable hulls and second-order accurate
// otherwise). Body ends (transom, appendage edges) are left open.
class SurfaceMesh {
 public:
  SurfaceMesh() = default;
  // samples: points per closed curve (open curves get half).
  SurfaceMesh(const HullGeometry& geometry, int body, int samples);

  // Area below the waterplane, m2.
  double WettedArea(const Waterplane& plane) const;
  // Area below the waterplane with z_low <= z <= z_high (body frame), m2.
  double WettedAreaBetween(const Waterplane& plane, double z_low, double z_high) const;

 private:
  // Consecutive triangles (neighbours on the hull) under one bounding box,
  // so that a run wholly dry or wholly wet is known from the box's corners.
  struct Group {
    size_t begin = 0, end = 0;  // triangles [begin, end)
    Point3 low, high;           // the box
  };
  std::vector<std::array<Point3, 3>> triangles_;
  std::vector<double> areas_;
  std::vector<Group> groups_;
};

}  // namespace orc::hull
