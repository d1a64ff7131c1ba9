#pragma once

#include <string>
#include <vector>

#include "lib/fleet/fleet_run.h"
#include "lib/fleet/numbers.h"
#include "lib/fleet/stats.h"

namespace orc::fleet {

// One boat of the report: its numbers, and where it came from a published
// certificate, how far the computed one is from it.
struct BoatComparison {
  std::string name;      // boat folder
  std::string yacht;     // yacht name (computed certificate, else published)
  std::string division;  // C, R, S or empty
  bool has_computed = false;
  bool has_published = false;
  RatingNumbers computed, published;
  // Per Quantities(): computed against published, percent (when both).
  std::vector<double> delta_percent;
  // The largest difference of boat speed over the time-allowance table
  // (courses x wind speeds), percent, and where ("12 kt, 90°").
  double worst_speed_percent = 0;
  std::string worst_speed_at;
  std::string problem;
};

struct FleetReport {
  std::string out_dir, fleet_dir;
  std::vector<BoatComparison> boats;
  int computed = 0;   // boats with a computed certificate
  int published = 0;  // boats with a published one
  int compared = 0;   // with both
  // Of the compared boats, per Quantities(): the differences in percent.
  std::vector<Distribution> quantity;
  std::vector<std::vector<double>> quantity_deltas;
  // Boat speeds, percent, over every compared boat and cell of the table;
  // and per course and wind speed ([course][wind]).
  Distribution speeds;
  std::vector<double> speed_deltas;
  std::vector<double> wind_speed_kt;
  std::vector<std::string> courses;
  std::vector<std::vector<Distribution>> speed_cells;
};

// The comparison of every boat of a fleet run.
FleetReport BuildReport(const FleetRun& run);

// The page: distributions (median, 90th percentile, worst) with histograms
// and scatter plots, the speed table by course and wind speed, every boat.
std::string ReportHtml(const FleetReport& report);
// One line a boat: its numbers, the published ones, the differences.
std::string ReportCsv(const FleetReport& report);

}  // namespace orc::fleet
