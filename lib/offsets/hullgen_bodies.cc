#include "lib/offsets/hullgen_bodies.h"

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"

namespace orc::offsets::hullgen {
namespace {

// Bodies thinner than this at a station are not cut: a wand would not see them.
constexpr double kMinSpan = 0.0005;  // m

// Intersects [lo, hi] with {z : a + b z >= 0}.
void Clip(double a, double b, double* lo, double* hi) {
  if (std::fabs(b) < 1e-12) {
    if (a < 0) *hi = *lo - 1;  // empty
    return;
  }
  double root = -a / b;
  if (b > 0) {
    *lo = std::max(*lo, root);
  } else {
    *hi = std::min(*hi, root);
  }
}

class Canoe : public Body {
 public:
  explicit Canoe(const CanoeShape& s) : s_(s) {}

  bool Span(double x, double* lo, double* hi) const override {
    if (x < 0 || x > s_.loa) return false;
    *hi = s_.SheerZ(x);
    // The stem head is a point; keep a short vertical edge there.
    *lo = std::min(s_.KeelZ(x), *hi - 0.005);
    return true;
  }

  double HalfBreadth(double x, double z) const override {
    double lo, hi;
    if (!Span(x, &lo, &hi)) return 0;
    double t = std::clamp((z - lo) / (hi - lo), 0.0, 1.0);
    double p = s_.fullness;
    return s_.SheerHalfBreadth(x) * std::pow(1.0 - std::pow(1.0 - t, p), 1.0 / p);
  }

  std::vector<double> SampleZ(double x) const override {
    double lo, hi;
    std::vector<double> z;
    if (!Span(x, &lo, &hi)) return z;
    const int n = std::max(2, s_.points);
    for (int k = 0; k < n; ++k) {
      // Cosine spacing: dense at the keel and at the sheer, where the section
      // curves most.
      double t = 0.5 * (1.0 - std::cos(units::kPi * k / (n - 1)));
      z.push_back(lo + t * (hi - lo));
    }
    if (lo < 0 && hi > 0) z.push_back(0.0);  // the DWL itself
    return z;
  }

 private:
  CanoeShape s_;
};

class Foil : public Body {
 public:
  explicit Foil(const FoilShape& s) : s_(s) {}

  bool Span(double x, double* lo, double* hi) const override {
    *lo = s_.z_tip;
    *hi = s_.z_top;
    // x >= LE(z) = x_le + (z_root - z) tan(sweep)
    double tl = std::tan(s_.sweep_rad);
    Clip(x - s_.x_le - s_.z_root * tl, tl, lo, hi);
    // x <= TE(z) = te_root + (z_root - z) tt
    double te_root = s_.x_le + s_.root_chord;
    double tt = (s_.TrailingEdge(s_.z_tip) - te_root) / (s_.z_root - s_.z_tip);
    Clip(te_root + s_.z_root * tt - x, -tt, lo, hi);
    return *hi - *lo > kMinSpan;
  }

  double HalfBreadth(double x, double z) const override {
    double le = s_.LeadingEdge(z), c = s_.TrailingEdge(z) - le;
    if (c <= 0) return 0;
    double xi = (x - le) / c;
    if (xi < 0 || xi > 1) return 0;
    return NacaHalfThickness(xi) * s_.thickness_ratio * c;
  }

  std::vector<double> SampleZ(double x) const override {
    double lo, hi;
    std::vector<double> z;
    if (!Span(x, &lo, &hi)) return z;
    const int n = std::max(2, s_.points);
    for (int k = 0; k < n; ++k) z.push_back(lo + (hi - lo) * k / (n - 1));
    return z;
  }

 private:
  FoilShape s_;
};

class Bulb : public Body {
 public:
  explicit Bulb(const BulbShape& s) : s_(s) {}

  bool Span(double x, double* lo, double* hi) const override {
    double a = 0.5 * s_.height * s_.Radius(x);
    *lo = s_.z_axis - a;
    *hi = s_.z_axis + a;
    return 2 * a > kMinSpan;
  }

  double HalfBreadth(double x, double z) const override {
    double r = s_.Radius(x);
    double a = 0.5 * s_.height * r, b = 0.5 * s_.width * r;
    if (a <= 0) return 0;
    double u = (z - s_.z_axis) / a;
    return b * std::sqrt(std::max(0.0, 1.0 - u * u));
  }

  std::vector<double> SampleZ(double x) const override {
    double lo, hi;
    std::vector<double> z;
    if (!Span(x, &lo, &hi)) return z;
    const int n = std::max(3, s_.points);
    for (int k = 0; k < n; ++k) {
      double theta = -0.5 * units::kPi + units::kPi * k / (n - 1);
      z.push_back(s_.z_axis + 0.5 * (hi - lo) * std::sin(theta));
    }
    return z;
  }

 private:
  BulbShape s_;
};

}  // namespace

double CanoeShape::KeelZ(double x) const {
  const double x_fwd = bow_overhang, x_aft = bow_overhang + lwl;
  if (x < x_fwd) return SheerZ(0) * (1.0 - x / x_fwd);                 // raked stem
  if (x > x_aft) return transom_height * (x - x_aft) / (loa - x_aft);  // counter
  // Keel line of the underwater body: deepest at 55 % of LWL, rising as u^a
  // (a = 1.5 by default) to the forefoot and fairer aft; with the sections' fitted fullness this
  // gives modern yacht coefficients (LCB 0.53-0.56 of LWL, Cp ~0.53, Cwp
  // 0.70-0.76, BWL ~0.86 B on the sample fleet).
  const double u = std::clamp((x - x_fwd) / lwl, 0.0, 1.0);
  const double a = keel_line_exponent, um = 0.55, b = a * (1 - um) / um;
  const double g = std::pow(u / um, a) * std::pow((1 - u) / (1 - um), b);
  return -canoe_draft * g - transom_immersion * u * u * u;
}

double CanoeShape::SheerZ(double x) const {
  const double s = x / loa;
  const double spring = 0.012 * loa * 4 * s * (1 - s);  // the sheer dips amidships
  return freeboard_bow + (freeboard_stern - freeboard_bow) * s - spring;
}

double CanoeShape::SheerHalfBreadth(double x) const {
  const double s = std::clamp(x / loa, 0.0, 1.0), sm = max_beam_position;
  if (s <= sm) return 0.5 * beam * std::pow(1 - std::pow((sm - s) / sm, 1.8), 0.55);
  const double t = (s - sm) / (1 - sm);
  return 0.5 * beam * (1 - (1 - transom_beam_fraction) * t * t);
}

double FoilShape::LeadingEdge(double z) const { return x_le + (z_root - z) * std::tan(sweep_rad); }

double FoilShape::TrailingEdge(double z) const {
  const double te_root = x_le + root_chord;
  const double te_tip = LeadingEdge(z_tip) + tip_chord;
  return te_root + (z_root - z) / (z_root - z_tip) * (te_tip - te_root);
}

double BulbShape::Radius(double x) const {
  const double xi = (x - x_nose) / length, xm = 0.4;
  if (xi <= 0 || xi >= 1) return 0;
  if (xi < xm) return std::sqrt(1 - std::pow((xm - xi) / xm, 2));
  return 1 - std::pow((xi - xm) / (1 - xm), 2);
}

double NacaHalfThickness(double xi) {
  xi = std::clamp(xi, 0.0, 1.0);
  return 5.0 * (0.2969 * std::sqrt(xi) - 0.1260 * xi - 0.3516 * xi * xi + 0.2843 * xi * xi * xi -
                0.1036 * xi * xi * xi * xi);
}

std::unique_ptr<Body> MakeCanoe(const CanoeShape& shape) { return std::make_unique<Canoe>(shape); }
std::unique_ptr<Body> MakeFoil(const FoilShape& shape) { return std::make_unique<Foil>(shape); }
std::unique_ptr<Body> MakeBulb(const BulbShape& shape) { return std::make_unique<Bulb>(shape); }

}  // namespace orc::offsets::hullgen
