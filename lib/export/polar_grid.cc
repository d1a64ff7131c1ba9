#include "lib/export/polar_grid.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::polars {
namespace {

// Rows are put at whole tenths of a degree, the finest angle the formats
// print, so that no two rows print alike.
long Tenths(double twa_deg) { return std::lround(twa_deg * 10); }

}  // namespace

bool GridOptions::IsValid(std::string* why) const {
  std::string problem;
  if (angles_deg.empty() && !optimum_rows) problem = "no angles — expected at least one row";
  for (size_t i = 0; i < angles_deg.size() && problem.empty(); ++i) {
    const double a = angles_deg[i];
    if (!(a > 0 && a <= 180)) {
      problem = "angle " + FormatNumber(a) + " deg — expected (0, 180]";
    } else if (i > 0 && !(a > angles_deg[i - 1])) {
      problem = "angle " + FormatNumber(a) + " deg after " + FormatNumber(angles_deg[i - 1]) +
                " — expected increasing angles";
    }
  }
  if (why) *why = problem;
  return problem.empty();
}

std::vector<double> DefaultAngles() {
  std::vector<double> a;
  for (int d = 30; d <= 180; d += 5) a.push_back(d);
  return a;
}

std::vector<double> AnglesEvery(double step_deg) {
  if (!(step_deg >= 0.5 && step_deg <= 90)) {
    throw InputError("--step " + FormatNumber(step_deg) + ": expected 0.5 to 90 degrees");
  }
  std::vector<double> a;
  // 1e-9: the last step lands on 180 but for round-off.
  for (double d = step_deg; d < 180 + 1e-9; d += step_deg) a.push_back(std::min(d, 180.0));
  return a;
}

PolarGrid GridOf(const SailingPolar& polar, const GridOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("polar grid: " + why);
  PolarGrid grid;
  std::set<long> rows;
  for (double a : options.angles_deg) rows.insert(Tenths(a));
  for (const WindCurve& w : polar.winds) {
    grid.tws_ms.push_back(w.tws_ms());
    grid.beat.push_back(w.beat());
    grid.run.push_back(w.run());
    if (options.optimum_rows) {
      rows.insert(Tenths(units::Degrees(w.beat().twa_rad)));
      rows.insert(Tenths(units::Degrees(w.run().twa_rad)));
    }
  }
  for (long tenths : rows) {
    const double a = units::Radians(tenths / 10.0);
    std::vector<GridCell> cells;
    bool any_data = false;
    for (const WindCurve& w : polar.winds) {
      const SpeedSample s = w.Speed(a);
      cells.push_back({s.speed_ms, s.basis});
      any_data = any_data || s.basis == Basis::kData;
    }
    if (!any_data) continue;
    grid.twa_rad.push_back(a);
    grid.cells.push_back(std::move(cells));
  }
  return grid;
}

}  // namespace orc::polars
