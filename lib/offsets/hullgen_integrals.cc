#include "lib/offsets/hullgen_integrals.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "lib/core/units.h"

namespace orc::offsets::hullgen {
namespace {

// The section of the canoe body at x: keel z, sheer z and sheer half-breadth,
// as the Canoe body cuts it (the stem keeps a 5 mm edge).
struct Section {
  double lo = 0, hi = 0, half_breadth = 0;
};

Section SectionAt(const CanoeShape& s, double x) {
  Section c;
  c.hi = s.SheerZ(x);
  c.lo = std::min(s.KeelZ(x), c.hi - 0.005);
  c.half_breadth = s.SheerHalfBreadth(x);
  return c;
}

// Superellipse section shape g(t) = (1 - (1 - t)^p)^(1/p), t the height
// fraction from keel to sheer, and its integral G(t) tabulated on a grid
// dense at the keel, where g rises steeply.
class SectionShape {
 public:
  explicit SectionShape(double p) : p_(p) {
    for (int k = 0; k <= kN; ++k) {
      t_[k] = double(k) * k / (double(kN) * kN);
      g_[k] = Shape(t_[k]);
      integral_[k] =
          k == 0 ? 0 : integral_[k - 1] + 0.5 * (g_[k] + g_[k - 1]) * (t_[k] - t_[k - 1]);
    }
  }
  double Shape(double t) const {
    t = std::clamp(t, 0.0, 1.0);
    return std::pow(1.0 - std::pow(1.0 - t, p_), 1.0 / p_);
  }
  double Integral(double t) const {
    t = std::clamp(t, 0.0, 1.0);
    const int k = std::min(kN - 1, int(std::sqrt(t) * kN));
    const double u = (t - t_[k]) / (t_[k + 1] - t_[k]);
    return integral_[k] + u * (integral_[k + 1] - integral_[k]);
  }

 private:
  static constexpr int kN = 256;
  double p_;
  std::array<double, kN + 1> t_{}, g_{}, integral_{};
};

// Half-perimeter per unit chord of a NACA 4-digit section of this t/c.
double NacaPerimeterFactor(double thickness_ratio) {
  constexpr int n = 200;
  double length = 0, x0 = 0, y0 = 0;
  for (int i = 1; i <= n; ++i) {
    const double xi = 0.5 * (1.0 - std::cos(units::kPi * i / n));
    const double y = thickness_ratio * NacaHalfThickness(xi);
    length += std::hypot(xi - x0, y - y0);
    x0 = xi;
    y0 = y;
  }
  return length;
}

}  // namespace

double CanoeIntegrals::Prismatic() const {
  return max_section_area_m2 > 0 && lwl_m > 0 ? volume_m3 / (max_section_area_m2 * lwl_m) : 0;
}

CanoeIntegrals IntegrateCanoe(const CanoeShape& shape) {
  const SectionShape g(shape.fullness);
  auto area = [&](double x) {
    const Section c = SectionAt(shape, x);
    if (c.lo >= 0) return 0.0;
    return 2 * c.half_breadth * (c.hi - c.lo) * g.Integral(-c.lo / (c.hi - c.lo));
  };
  CanoeIntegrals out;
  constexpr int nx = 400;
  const double h = shape.loa / nx;
  double sum = 0;
  for (int i = 0; i <= nx; ++i) {
    const double a = area(i == nx ? shape.loa : i * h);
    out.max_section_area_m2 = std::max(out.max_section_area_m2, a);
    sum += (i == 0 || i == nx ? 1 : i % 2 ? 4 : 2) * a;
  }
  out.volume_m3 = sum * h / 3;
  // The waterline ends where the keel line crosses z = 0: at the DWL's
  // forward end, and aft at its aft end or the immersed transom.
  out.lwl_m = std::min(shape.loa, shape.bow_overhang + shape.lwl) - shape.bow_overhang;
  return out;
}

double CanoeWettedArea(const CanoeShape& shape) {
  constexpr int nx = 240, m = 24;
  struct P {
    double x, y, z;
  };
  const SectionShape g(shape.fullness);
  auto row = [&](double x) {
    std::array<P, m + 1> r;
    const Section c = SectionAt(shape, x);
    const double t_water = c.lo >= 0 ? 0.0 : std::min(1.0, -c.lo / (c.hi - c.lo));
    for (int j = 0; j <= m; ++j) {
      const double t = t_water * double(j) * j / (double(m) * m);
      r[j] = {x, c.lo >= 0 ? 0.0 : c.half_breadth * g.Shape(t),
              std::min(0.0, c.lo + t * (c.hi - c.lo))};
    }
    return r;
  };
  double area = 0;
  std::array<P, m + 1> a = row(0);
  for (int i = 1; i <= nx; ++i) {
    const std::array<P, m + 1> b = row(i == nx ? shape.loa : shape.loa * i / nx);
    for (int j = 0; j < m; ++j) {
      const P d1{b[j + 1].x - a[j].x, b[j + 1].y - a[j].y, b[j + 1].z - a[j].z};
      const P d2{a[j + 1].x - b[j].x, a[j + 1].y - b[j].y, a[j + 1].z - b[j].z};
      area += 0.5 * std::sqrt(std::pow(d1.y * d2.z - d1.z * d2.y, 2) +
                              std::pow(d1.z * d2.x - d1.x * d2.z, 2) +
                              std::pow(d1.x * d2.y - d1.y * d2.x, 2));
    }
    a = b;
  }
  return 2 * area;
}

double AppendageVolumeOutside(const std::vector<const Body*>& appendages, const Body& canoe,
                              double loa_m, double z_bottom_m) {
  constexpr int nx = 600, nz = 48;
  const double h = loa_m / nx;
  double volume = 0;
  for (int i = 0; i <= nx; ++i) {
    const double x = i * h;
    std::vector<std::pair<double, double>> spans;
    for (const Body* b : appendages) {
      double lo, hi;
      if (!b->Span(x, &lo, &hi)) continue;
      lo = std::max(lo, z_bottom_m);
      hi = std::min(hi, 0.0);
      if (hi > lo) spans.push_back({lo, hi});
    }
    if (spans.empty()) continue;
    std::sort(spans.begin(), spans.end());
    std::vector<std::pair<double, double>> merged{spans.front()};
    for (const auto& s : spans) {
      if (s.first <= merged.back().second) {
        merged.back().second = std::max(merged.back().second, s.second);
      } else {
        merged.push_back(s);
      }
    }
    double area = 0;
    for (const auto& [lo, hi] : merged) {
      const double dz = (hi - lo) / nz;
      for (int k = 0; k <= nz; ++k) {
        const double z = lo + k * dz;
        double y = 0;
        for (const Body* b : appendages) {
          double blo, bhi;
          if (b->Span(x, &blo, &bhi) && z >= blo - 1e-9 && z <= bhi + 1e-9)
            y = std::max(y, b->HalfBreadth(x, z));
        }
        const double outside = std::max(0.0, y - canoe.HalfBreadth(x, z));
        area += (k == 0 || k == nz ? 0.5 : 1.0) * outside * dz;
      }
    }
    volume += (i == 0 || i == nx ? 0.5 : 1.0) * 2 * area * h;
  }
  return volume;
}

double FoilWettedArea(const FoilShape& foil, double z_bottom, double z_top) {
  z_top = std::min(z_top, 0.0);
  if (z_top <= z_bottom) return 0;
  auto chord = [&](double z) { return foil.TrailingEdge(z) - foil.LeadingEdge(z); };
  const double lateral =
      0.5 * (chord(z_bottom) + chord(z_top)) * (z_top - z_bottom);  // chord is linear in z
  return 2 * NacaPerimeterFactor(foil.thickness_ratio) * lateral;
}

double BulbWettedArea(const BulbShape& bulb) {
  constexpr int n = 200;
  double area = 0, r0 = 0;
  for (int i = 1; i <= n; ++i) {
    const double x0 = bulb.x_nose + bulb.length * (i - 1) / n,
                 x1 = bulb.x_nose + bulb.length * i / n;
    const double r1 = bulb.Radius(x1);
    const double r = 0.5 * (r0 + r1);
    const double a = 0.5 * bulb.height * r, b = 0.5 * bulb.width * r;
    const double perimeter = units::kPi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
    const double dr = 0.25 * (bulb.height + bulb.width) * (r1 - r0);  // mean radius change
    area += perimeter * std::hypot(x1 - x0, dr);
    r0 = r1;
  }
  return area;
}

}  // namespace orc::offsets::hullgen
