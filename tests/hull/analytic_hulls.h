#pragma once

#include "proto/hull.pb.h"

namespace orc::testing {

// Hulls with known hydrostatics, built as offsets (stations bow to stern,
// half sections bottom up, metres, point code 1 on the sheer) for the tests.

// The Wigley hull y = B/2 (1 - (2x'/L)^2)(1 - (z/T)^2) below the waterline
// z = 0 (x' from midships), wall-sided up to the sheer at z = depth. Its
// end stations are lines (zero breadth): the hull closes at both ends.
struct WigleySpec {
  double length = 10.0;
  double beam = 1.0;
  double draft = 0.625;
  double depth = 0.8;  // sheer height above the waterline
  int stations = 41;   // equally spaced, including both ends
  int points = 61;     // below the waterline per station
};
orc::v1::Hull WigleyHull(const WigleySpec& spec);

// A hull of parabolic sections y = B/2 f(x) (1 - (z/T)^2) below z = 0,
// wall-sided up to the sheer at z = depth, with a waterline f of one of two
// sterns (stations equally spaced, both ends included, no point codes but
// the sheer's):
// - kPointed, a canoe stern: f = 27/4 (x/L) (1 - x/L)^2, closing to a line
//   at the bow (linearly) and at the stern (quadratically); its last station
//   has zero breadth. Integral of f 9L/16, of x f 9L^2/40: LCF = LCB = 0.4 L.
// - kTransom: f = (x/L) (2 - x/L), widest at the transom (x = L). Integral
//   of f 2L/3, of x f 5L^2/12: LCF = LCB = 5L/8.
struct TaperedSpec {
  enum class Stern { kPointed, kTransom };
  Stern stern = Stern::kPointed;
  double length = 10.0;
  double beam = 2.0;
  double draft = 0.5;
  double depth = 0.8;
  int stations = 21;
  int points = 41;  // below the waterline per station
};
orc::v1::Hull TaperedHull(const TaperedSpec& spec);

// The exact hydrostatics of a TaperedHull floating at z = 0.
struct TaperedExact {
  double volume;      // 2/3 B T (integral of f)
  double waterplane;  // B (integral of f)
  double lcf;         // = LCB, the sections being alike
  double lwl;         // L: both ends wet to the end
  explicit TaperedExact(const TaperedSpec& spec);
};

// A wall-sided box, keel at z = -draft, sheer at z = depth - draft.
// Optional appendages: a fin keel of rectangular planform from keel_x0 to
// keel_x1 with a parabolic thickness distribution, span keel_span below the
// bottom; a spade rudder separated from the hull by a poke-through gap.
struct BoxSpec {
  double length = 10.0;
  double beam = 3.0;
  double depth = 2.0;
  double draft = 0.5;
  int stations = 21;
  int side_points = 8;    // on the side, bottom to sheer
  int bottom_points = 6;  // on the bottom, centreline to bilge
  // Fin keel (absent when keel_span is 0).
  double keel_span = 0;
  double keel_x0 = 4.0, keel_x1 = 5.5;
  double keel_thickness = 0.18;  // maximum, at mid-chord
  int keel_stations = 7;         // across the chord, both edges included
  int keel_points = 10;          // down each side of the fin
  // A bulb of circular section at the fin's tip, its radius bulb_radius at
  // mid-chord tapering as sqrt(4 xi (1 - xi)) to the edges (0: none).
  double bulb_radius = 0;
  int bulb_points = 12;  // round the half circle
  // The bulb reaching this far ahead of and behind the fin, at constant
  // radius bulb_radius there, below a poke-through (0: as long as the fin).
  double bulb_overhang = 0;
  // Winglets at the tip: a flat plate of half-width winglet_span and
  // thickness winglet_thickness (0: none).
  double winglet_span = 0;
  double winglet_thickness = 0.04;
  // Rudder (absent when rudder_span is 0): rectangular, constant thickness.
  double rudder_span = 0;
  double rudder_x0 = 8.6, rudder_x1 = 9.0;
  double rudder_thickness = 0.05;
  double rudder_gap = 0.02;
  int rudder_stations = 3;
};
orc::v1::Hull BoxHull(const BoxSpec& spec);

// Numerical surface area of the Wigley hull below z = 0 (both sides), by
// dense midpoint integration of sqrt(1 + y_x^2 + y_z^2).
double WigleyWettedArea(const WigleySpec& spec);

}  // namespace orc::testing
