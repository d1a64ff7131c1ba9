#pragma once

#include <memory>
#include <vector>

namespace orc::offsets::hullgen {

// The analytic bodies hullgen cuts into stations. Each covers, at a station
// X, one interval of Z, and has a half-breadth there.
class Body {
 public:
  virtual ~Body() = default;
  // The Z interval the body covers at x; false when the station misses it.
  virtual bool Span(double x, double* z_lo, double* z_hi) const = 0;
  // Half-breadth at (x, z) inside the span.
  virtual double HalfBreadth(double x, double z) const = 0;
  // Z values to sample at x (inside the span, ends included).
  virtual std::vector<double> SampleZ(double x) const = 0;
};

// The canoe body: superellipse sections between the keel line and the sheer.
struct CanoeShape {
  double loa, lwl, bow_overhang, beam, canoe_draft;
  double freeboard_bow, freeboard_stern, max_beam_position, transom_beam_fraction;
  double transom_height, transom_immersion;
  double fullness = 2.0;  // superellipse exponent: 1 a V, 2 an ellipse, more a box
  // Exponent of the keel line's rise to the forefoot: larger makes finer
  // ends and a lower prismatic coefficient.
  double keel_line_exponent = 1.5;
  int points = 24;

  double KeelZ(double x) const;   // canoe body bottom
  double SheerZ(double x) const;  // sheer height
  double SheerHalfBreadth(double x) const;
};
std::unique_ptr<Body> MakeCanoe(const CanoeShape& shape);

// A tapered, swept foil hanging from (or into) the hull: root chord at
// z_root with its leading edge at x_le, tip chord at z_tip (below), NACA
// 4-digit thickness t/c. It extends above z_root to z_top unchanged in
// planform, so that it meets the canoe body without a gap.
struct FoilShape {
  double x_le, z_root, z_top, z_tip;
  double root_chord, tip_chord, sweep_rad, thickness_ratio;
  int points = 10;

  double LeadingEdge(double z) const;
  double TrailingEdge(double z) const;
};
std::unique_ptr<Body> MakeFoil(const FoilShape& shape);

// A bulb: elliptic sections (width x height) along a profile that is
// elliptic ahead of its widest point and parabolic behind it.
struct BulbShape {
  double x_nose, length, z_axis, height, width;
  int points = 13;

  double Radius(double x) const;  // fraction of the largest section, 0..1
};
std::unique_ptr<Body> MakeBulb(const BulbShape& shape);

// Half thickness of a NACA 4-digit symmetric section with a closed trailing
// edge, per unit chord and per unit t/c, at chord fraction xi in [0, 1].
double NacaHalfThickness(double xi);

}  // namespace orc::offsets::hullgen
