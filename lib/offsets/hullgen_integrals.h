#pragma once

#include <vector>

#include "lib/offsets/hullgen_bodies.h"

namespace orc::offsets::hullgen {

// Integrals of hullgen's analytic yacht below its design waterline (z = 0),
// for fitting the shape to displacement, wetted-surface and prismatic
// targets. Fast enough to be evaluated a few hundred times per hull.

// Canoe body alone: volume, largest immersed section and waterline length,
// from the superellipse sections in closed form (one cumulative table of the
// section shape per fullness, then Simpson's rule along X).
struct CanoeIntegrals {
  double volume_m3 = 0;
  double max_section_area_m2 = 0;  // AMS of the analytic body
  double lwl_m = 0;
  // Cp = volume / (max section area x LWL).
  double Prismatic() const;
};
CanoeIntegrals IntegrateCanoe(const CanoeShape& shape);

// Real wetted surface of the canoe body below z = 0 (both sides), from a
// quadrilateral mesh over the immersed sections.
double CanoeWettedArea(const CanoeShape& shape);

// Volume of the appendages outside the canoe body and below z = 0: what the
// union of the bodies adds to the canoe's own volume.
double AppendageVolumeOutside(const std::vector<const Body*>& appendages, const Body& canoe,
                              double loa_m, double z_bottom_m);

// Wetted surface of a foil between z_bottom and min(z_top, 0), both sides:
// the chord integrated over the span times the section's perimeter.
double FoilWettedArea(const FoilShape& foil, double z_bottom, double z_top);

// Wetted surface of a bulb below z = 0 (elliptic sections).
double BulbWettedArea(const BulbShape& bulb);

}  // namespace orc::offsets::hullgen
