#pragma once

#include <string>
#include <vector>

#include "lib/export/sailing_polar.h"

namespace orc::polars {

// One cell of a grid: the boat speed at a row's angle and a column's wind.
struct GridCell {
  double speed_ms = 0;
  Basis basis = Basis::kData;
};

// A polar sampled on rows of true wind angle by columns of true wind speed.
struct PolarGrid {
  std::vector<double> tws_ms;                // columns, increasing
  std::vector<double> twa_rad;               // rows, increasing
  std::vector<std::vector<GridCell>> cells;  // [row][column]
  std::vector<VmgPoint> beat, run;           // per column
};

// How the rows are chosen.
struct GridOptions {
  // Row angles in degrees, strictly increasing within (0, 180].
  std::vector<double> angles_deg;
  // Also a row at every column's beat and run angle, so that a program
  // interpolating between rows meets each optimum (a grid of fixed angles
  // alone cuts the corner between its two rows either side).
  bool optimum_rows = false;

  bool IsValid(std::string* why) const;
};

// Every 5 deg from 30 to 180 deg: our choice, not ORC's (a certificate
// prints the eight angles of 8.1.1).
std::vector<double> DefaultAngles();
// Every step_deg from step_deg to 180 deg (polar-export --step); InputError
// unless step_deg is in [0.5, 90] (our bounds: finer is no more information
// than the source has, coarser is no curve).
std::vector<double> AnglesEvery(double step_deg);

// Samples every wind of the polar on the rows (WindCurve::Speed), put at
// whole tenths of a degree (the finest angle the formats print). Rows where
// no wind has data are left out.
PolarGrid GridOf(const SailingPolar& polar, const GridOptions& options);

}  // namespace orc::polars
