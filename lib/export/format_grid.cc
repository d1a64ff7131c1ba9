// The semicolon grid OpenCPN's weather routing and qtVlm read: a header
// "twa/tws;6;8;..." and a row per angle, every cell a number, no comments
// (qtVlm has none). The rows are the fixed angles and every wind's beat and
// run angle, so that interpolation between rows meets each optimum; where a
// wind has no data at a row (upwind of its beat angle on a certificate) the
// cell holds WindCurve::Speed's estimate, which never beats the optimum.
#include "lib/core/units.h"
#include "lib/export/polar_formats.h"
#include "lib/export/polar_grid.h"

namespace orc::polars {

std::string GridPolar(const SailingPolar& polar, const std::vector<double>& angles_deg) {
  const PolarGrid grid = GridOf(polar, {angles_deg, true});
  std::string out = "twa/tws";
  for (double w : grid.tws_ms) {
    out += ';';
    out += Trimmed(units::MsToKnots(w), kSpeedDecimals);
  }
  out += "\n";
  for (size_t r = 0; r < grid.twa_rad.size(); ++r) {
    out += Trimmed(units::Degrees(grid.twa_rad[r]), kAngleDecimals);
    for (const GridCell& c : grid.cells[r]) {
      out += ';';
      out += Trimmed(units::MsToKnots(c.speed_ms), kSpeedDecimals);
    }
    out += "\n";
  }
  return out;
}

}  // namespace orc::polars
