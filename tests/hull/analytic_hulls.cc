#include "tests/hull/analytic_hulls.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace orc::testing {
namespace {

using orc::v1::Hull;
using orc::v1::Station;

void Header(Hull* hull, double loa) {
  auto* h = hull->mutable_header();
  h->set_machine_code(1);
  h->set_units(orc::v1::OFFSET_UNITS_MILLIMETRES);
  h->set_file_name("TEST");
  h->set_loa_m(loa);
  h->mutable_metric();
}

void Add(Station* s, double y, double z, int code = 0) {
  auto* p = s->add_points();
  p->set_y_m(y);
  p->set_z_m(z);
  p->set_code(code);
}

void Finish(Hull* hull, Station* s) {
  s->set_side(orc::v1::STATION_SIDE_BOTH);
  s->set_number(hull->stations_size());
  s->set_sheer_index(s->points_size() - 1);
  s->mutable_points(s->points_size() - 1)->set_code(1);
  s->set_source_line(hull->stations_size() * 10);
}

// Stations of parabolic sections y = half(x) (1 - (z/T)^2) below z = 0,
// wall-sided to the sheer, at n equally spaced x from 0 to length.
template <class HalfBreadth>
Hull ParabolicHull(double length, double draft, double depth, int n, int points,
                   const HalfBreadth& half_breadth) {
  Hull hull;
  Header(&hull, length);
  hull.mutable_header()->set_nst(n);
  for (int i = 0; i < n; ++i) {
    const double x = length * i / (n - 1);
    const double half = half_breadth(x);
    Station* s = hull.add_stations();
    s->set_x_m(x);
    for (int k = 0; k < points; ++k) {
      const double z = -draft + draft * k / (points - 1);
      const double r = z / draft;
      Add(s, std::max(0.0, half * (1.0 - r * r)), z);
    }
    Add(s, half, depth);
    Finish(&hull, s);
  }
  hull.mutable_stations(1)->set_code(orc::v1::STATION_CODE_FORWARD_FREEBOARD);
  hull.mutable_stations(n - 2)->set_code(orc::v1::STATION_CODE_AFT_FREEBOARD);
  return hull;
}

}  // namespace

Hull WigleyHull(const WigleySpec& w) {
  return ParabolicHull(w.length, w.draft, w.depth, w.stations, w.points, [&](double x) {
    const double u = 2.0 * x / w.length - 1.0;
    return 0.5 * w.beam * (1.0 - u * u);
  });
}

Hull TaperedHull(const TaperedSpec& t) {
  return ParabolicHull(t.length, t.draft, t.depth, t.stations, t.points, [&](double x) {
    const double xi = x / t.length;
    const double f = t.stern == TaperedSpec::Stern::kPointed ? 27.0 / 4.0 * xi * (1 - xi) * (1 - xi)
                                                             : xi * (2 - xi);
    return 0.5 * t.beam * f;
  });
}

TaperedExact::TaperedExact(const TaperedSpec& t) {
  const double L = t.length;
  const bool pointed = t.stern == TaperedSpec::Stern::kPointed;
  const double integral = pointed ? 9.0 * L / 16.0 : 2.0 * L / 3.0;
  const double moment = pointed ? 9.0 * L * L / 40.0 : 5.0 * L * L / 12.0;
  volume = 2.0 / 3.0 * t.beam * t.draft * integral;
  waterplane = t.beam * integral;
  lcf = moment / integral;
  lwl = L;
}

Hull BoxHull(const BoxSpec& b) {
  Hull hull;
  Header(&hull, b.length);
  std::vector<double> xs;
  for (int i = 0; i < b.stations; ++i) xs.push_back(b.length * i / (b.stations - 1));
  if (b.keel_span > 0) {
    for (int i = 0; i < b.keel_stations; ++i) {
      xs.push_back(b.keel_x0 + (b.keel_x1 - b.keel_x0) * i / (b.keel_stations - 1));
    }
    if (b.bulb_overhang > 0) {
      for (double d : {0.5, 1.0}) {
        xs.push_back(b.keel_x0 - d * b.bulb_overhang);
        xs.push_back(b.keel_x1 + d * b.bulb_overhang);
      }
    }
  }
  if (b.rudder_span > 0) {
    for (int i = 0; i < b.rudder_stations; ++i) {
      xs.push_back(b.rudder_x0 + (b.rudder_x1 - b.rudder_x0) * i / (b.rudder_stations - 1));
    }
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(
      std::unique(xs.begin(), xs.end(), [](double a, double c) { return std::fabs(a - c) < 1e-9; }),
      xs.end());
  const double bottom = -b.draft, sheer = b.depth - b.draft;
  for (double x : xs) {
    Station* s = hull.add_stations();
    s->set_x_m(x);
    const bool keel = b.keel_span > 0 && x >= b.keel_x0 - 1e-9 && x <= b.keel_x1 + 1e-9;
    const bool bulb_only = b.keel_span > 0 && b.bulb_overhang > 0 && !keel &&
                           x >= b.keel_x0 - b.bulb_overhang - 1e-9 &&
                           x <= b.keel_x1 + b.bulb_overhang + 1e-9;
    const bool rudder = b.rudder_span > 0 && x >= b.rudder_x0 - 1e-9 && x <= b.rudder_x1 + 1e-9;
    double root_y = 0;
    if (keel) {
      const double xi = (x - b.keel_x0) / (b.keel_x1 - b.keel_x0);
      const double t = 0.5 * b.keel_thickness * 4.0 * xi * (1.0 - xi);
      const double tip = bottom - b.keel_span;
      double fin_from = tip;  // where the fin's flat sides start
      Add(s, 0, tip);
      const double r = b.bulb_overhang > 0
                           ? b.bulb_radius
                           : b.bulb_radius * std::sqrt(std::max(0.0, 4.0 * xi * (1.0 - xi)));
      if (r > t) {
        // Half circle of radius r centred r above the tip, up to the fin.
        const double zc = tip + r, top = std::asin(t / r);
        for (int k = 1; k <= b.bulb_points; ++k) {
          const double a = -M_PI / 2 + (M_PI - top) * k / b.bulb_points;  // from the bottom round
          Add(s, r * std::cos(a), zc + r * std::sin(a));
        }
        fin_from = zc + r * std::sin(M_PI / 2 - top);
      } else if (b.winglet_span > t) {
        Add(s, b.winglet_span, tip);
        Add(s, b.winglet_span, tip + b.winglet_thickness);
        fin_from = tip + b.winglet_thickness;
      }
      for (int k = 0; k < b.keel_points; ++k)
        Add(s, t, fin_from + (bottom - fin_from) * k / (b.keel_points - 1));
      root_y = t;
    } else if (bulb_only) {
      // The bulb ahead of or behind the fin, severed from the hull by a gap;
      // its ends taper to a point at the overhang's end.
      const double edge = x < b.keel_x0 ? b.keel_x0 - b.bulb_overhang : b.keel_x1 + b.bulb_overhang;
      const double f = std::min(1.0, std::fabs(x - edge) / (0.5 * b.bulb_overhang));
      const double r = b.bulb_radius * std::sqrt(f), tip = bottom - b.keel_span;
      Add(s, 0, tip + b.bulb_radius - r);
      for (int k = 1; k <= b.bulb_points; ++k) {
        const double a = -M_PI / 2 + M_PI * k / b.bulb_points;
        Add(s, std::max(0.0, r * std::cos(a)), tip + b.bulb_radius + r * std::sin(a));
      }
      Add(s, -0.1, 0.5 * (tip + bottom), 9);
      Add(s, 0, bottom);
    } else if (rudder) {
      const double tip = bottom - b.rudder_gap - b.rudder_span;
      Add(s, 0, tip);
      Add(s, 0.5 * b.rudder_thickness, tip);
      Add(s, 0.5 * b.rudder_thickness, bottom - b.rudder_gap);
      Add(s, 0, bottom - b.rudder_gap);
      Add(s, -0.1, bottom - 0.5 * b.rudder_gap, 2);
      Add(s, 0, bottom);
    } else {
      Add(s, 0, bottom);
    }
    for (int k = 1; k <= b.bottom_points; ++k) {
      const double y = root_y + (0.5 * b.beam - root_y) * k / b.bottom_points;
      Add(s, y, bottom);
    }
    for (int k = 1; k <= b.side_points; ++k)
      Add(s, 0.5 * b.beam, bottom + (sheer - bottom) * k / b.side_points);
    Finish(&hull, s);
  }
  hull.mutable_header()->set_nst(hull.stations_size());
  hull.mutable_stations(1)->set_code(orc::v1::STATION_CODE_FORWARD_FREEBOARD);
  hull.mutable_stations(hull.stations_size() - 2)->set_code(orc::v1::STATION_CODE_AFT_FREEBOARD);
  return hull;
}

double WigleyWettedArea(const WigleySpec& w) {
  const int nx = 2000, nz = 1000;
  double area = 0;
  for (int i = 0; i < nx; ++i) {
    const double u = -1.0 + 2.0 * (i + 0.5) / nx;  // 2x'/L
    for (int k = 0; k < nz; ++k) {
      const double r = -1.0 + (k + 0.5) / nz;  // z/T
      const double yx = 0.5 * w.beam * (-2.0 * u) * (2.0 / w.length) * (1.0 - r * r);
      const double yz = 0.5 * w.beam * (1.0 - u * u) * (-2.0 * r) / w.draft;
      area += std::sqrt(1.0 + yx * yx + yz * yz);
    }
  }
  return 2.0 * area * (w.length / nx) * (w.draft / nz);
}

}  // namespace orc::testing
