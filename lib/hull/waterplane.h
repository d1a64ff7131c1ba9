#pragma once

#include <cmath>

namespace orc::hull {

// A point of a station plane: y to starboard, z up, in the offsets' frame (m).
struct Point2 {
  double y = 0;
  double z = 0;
};

// A point of the hull: x aft from the stem, y to starboard, z up (m).
struct Point3 {
  double x = 0;
  double y = 0;
  double z = 0;
};

// A flat water surface in the hull's frame, heeled by heel_rad (starboard
// down is positive) and trimmed by slope (rise of the waterline per metre
// aft in the station planes: positive is down by the stern).
//
// In the plane of a station at x, the waterline is the line
//   -sin(heel) y + cos(heel) z = height + slope x,
// and the section frame of that station is
//   eta  = cos(heel) y + sin(heel) z   (along the waterline, to starboard-up)
//   zeta = height + slope x - (-sin(heel) y + cos(heel) z)   (depth below it).
// The immersed part of the hull is zeta > 0. Depths are measured in the
// station plane; with trims of a few hundredths they differ from true depths
// by (1 + slope^2)^-1/2, far below the precision of any offset file.
struct Waterplane {
  double heel_rad = 0;
  double slope = 0;
  double height_m = 0;  // waterline height at x = 0 (the stem) when upright

  static Waterplane Level(double height) { return Waterplane{0, 0, height}; }

  double Sin() const { return std::sin(heel_rad); }
  double Cos() const { return std::cos(heel_rad); }
  // The waterline's offset in the station plane at x.
  double Offset(double x) const { return height_m + slope * x; }
  double Depth(const Point3& p) const { return Offset(p.x) + Sin() * p.y - Cos() * p.z; }
  // The same plane moved up (deeper immersion) by dh at every station.
  Waterplane Raised(double dh) const { return Waterplane{heel_rad, slope, height_m + dh}; }
};

// Trigonometry of one waterplane evaluated once for many points.
struct SectionFrame {
  double s = 0;       // sin(heel)
  double c = 1;       // cos(heel)
  double offset = 0;  // waterline offset at this station

  SectionFrame(const Waterplane& plane, double x)
      : s(plane.Sin()), c(plane.Cos()), offset(plane.Offset(x)) {}
  double Eta(const Point2& p) const { return c * p.y + s * p.z; }
  double Zeta(const Point2& p) const { return offset + s * p.y - c * p.z; }
  // Back from the section frame to the station plane.
  Point2 ToStation(double eta, double zeta) const {
    const double w = offset - zeta;  // -s y + c z
    return {c * eta - s * w, s * eta + c * w};
  }
};

}  // namespace orc::hull
