// The plain CSV grid: a header of wind speeds, the beat rows, a row per
// fixed angle, the run rows. Cells a wind has no data for are empty.
#include "lib/core/units.h"
#include "lib/export/polar_formats.h"
#include "lib/export/polar_grid.h"

namespace orc::polars {
namespace {

using units::Degrees;
using units::MsToKnots;

std::string CsvRow(const std::string& label, const std::vector<std::string>& cells) {
  std::string line = label;
  for (const std::string& c : cells) line += "," + c;
  return line + "\n";
}

template <class F>
std::vector<std::string> OptimumCells(const std::vector<VmgPoint>& optima, const F& value) {
  std::vector<std::string> cells;
  for (const VmgPoint& o : optima) cells.push_back(value(o));
  return cells;
}

}  // namespace

std::string CsvPolar(const SailingPolar& polar, const std::vector<double>& angles_deg) {
  const PolarGrid grid = GridOf(polar, {angles_deg, false});
  std::vector<std::string> tws;
  for (double w : grid.tws_ms) tws.push_back(Trimmed(MsToKnots(w), kSpeedDecimals));
  auto angle = [](const VmgPoint& o) { return Trimmed(Degrees(o.twa_rad), kAngleDecimals); };
  auto speed = [](const VmgPoint& o) { return Trimmed(MsToKnots(o.speed_ms), kSpeedDecimals); };
  auto vmg = [](const VmgPoint& o) { return Trimmed(MsToKnots(o.vmg_ms()), kSpeedDecimals); };

  std::string out = CsvRow("TWA/TWS", tws);
  out += CsvRow("Beat angle", OptimumCells(grid.beat, angle));
  out += CsvRow("Beat speed", OptimumCells(grid.beat, speed));
  out += CsvRow("Beat VMG", OptimumCells(grid.beat, vmg));
  for (size_t r = 0; r < grid.twa_rad.size(); ++r) {
    std::vector<std::string> cells;
    for (const GridCell& c : grid.cells[r]) {
      cells.push_back(c.basis == Basis::kData ? Trimmed(MsToKnots(c.speed_ms), kSpeedDecimals)
                                              : "");
    }
    out += CsvRow(Trimmed(Degrees(grid.twa_rad[r]), kAngleDecimals), cells);
  }
  out += CsvRow("Run VMG", OptimumCells(grid.run, vmg));
  out += CsvRow("Run speed", OptimumCells(grid.run, speed));
  out += CsvRow("Gybe angle", OptimumCells(grid.run, angle));
  return out;
}

}  // namespace orc::polars
