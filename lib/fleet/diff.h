#pragma once

#include <string>
#include <vector>

#include "lib/fleet/fleet_run.h"
#include "lib/fleet/numbers.h"
#include "lib/fleet/stats.h"

namespace orc::fleet {

// One boat of two runs of the same fleet.
struct BoatChange {
  std::string name;
  std::string yacht;
  std::string division;
  bool in_a = false;  // has a computed certificate in run A
  bool in_b = false;
  RatingNumbers a, b;
  // Per Quantities(), when in both: B - A, and the same in percent of A.
  std::vector<double> change;
  std::vector<double> change_percent;
  // The largest change of boat speed over the time-allowance table, percent
  // of A, and where ("12 kt, 90°").
  double worst_speed_percent = 0;
  std::string worst_speed_at;
  // Rank by GPH within the division (1 the fastest) among the boats rated in
  // both runs; 0 when not in both.
  int rank_a = 0, rank_b = 0;
};

struct FleetDiff {
  std::string a_dir, b_dir;
  std::vector<BoatChange> boats;  // every boat of either run, in name order
  int in_both = 0;
  int changed = 0;                     // in both, with any quantity or speed changed
  int rank_changes = 0;                // in both, with another rank in the division
  std::vector<Distribution> quantity;  // per Quantities(), of the change in percent
  std::vector<std::vector<double>> quantity_changes;
  Distribution speeds;  // of the largest speed change of each boat
};

// What changed between two runs of one fleet (a rules edit, a swapped
// stage), boat by boat.
FleetDiff BuildDiff(const FleetRun& a, const FleetRun& b);

// The page: how much each number moved over the fleet (median, 90th
// percentile, largest, histograms), the boats whose rank in their division
// changed, and every boat that changed.
std::string DiffHtml(const FleetDiff& diff);
// One line a boat in both runs: A, B and the change of each number.
std::string DiffCsv(const FleetDiff& diff);

}  // namespace orc::fleet
