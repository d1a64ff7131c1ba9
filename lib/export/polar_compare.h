#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/export/sailing_polar.h"

namespace orc::polars {

// Values of several boats side by side: one per boat, none where a boat's
// source does not give it.
struct SideBySide {
  std::string label;
  std::vector<std::optional<double>> values;
  int decimals = 1;  // printed with: 2 for speeds (0.01 kt), 1 for angles and s/NM
};

// One wind speed of every boat.
struct WindComparison {
  double tws_ms = 0;
  std::vector<const WindCurve*> curves;  // per boat, into the polars compared
  // Boat speeds in knots: beat VMG and angle, the fixed angles (where the
  // boat's source has a speed there), run VMG and gybe angle.
  std::vector<SideBySide> speeds;
};

// The polars of several boats and their courses, side by side.
struct Comparison {
  std::vector<std::string> labels, descriptions;
  std::vector<WindComparison> winds;  // the wind speeds every polar has
  // The single numbers (s/NM): GPH, All purpose, Windward/Leeward, Coastal,
  // predominantly upwind and downwind.
  std::vector<SideBySide> single_numbers;
  // Time allowances (s/NM) of the selected courses at the certificate wind
  // speeds every boat's table has: per course, one row per wind speed.
  std::vector<double> course_winds_kt;
  std::vector<std::pair<std::string, std::vector<SideBySide>>> courses;
};

struct CompareOptions {
  // The fixed angles of the speed tables, degrees in (0, 180]; by default
  // the certificate's (8.1.1).
  std::vector<double> angles_deg = {52, 60, 75, 90, 110, 120, 135, 150};
  bool IsValid(std::string* why) const;
};

// Lays out the comparison; InputError when fewer than two polars are given
// or they share no wind speed. The polars must outlive the result.
Comparison CompareOf(const std::vector<SailingPolar>& polars, const CompareOptions& options);

// One self-contained HTML page (inline CSS and SVG, no scripts), laid out
// for a phone as for a desktop: the boats, their single numbers, the course
// allowances, and per wind speed the polars overlaid with the speed table.
std::string ComparisonHtml(const Comparison& comparison);

// The polars of one wind speed overlaid: boat speed as the radius against
// true wind angle (0 deg at the top), each boat in its colour and dash, its
// beat and run optima dotted.
std::string OverlaySvg(const WindComparison& wind);

// The colour and dash pattern of the i-th boat.
std::string BoatColour(size_t i);
std::string BoatDash(size_t i);

}  // namespace orc::polars
