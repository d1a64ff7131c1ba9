#pragma once

#include <string>
#include <utility>
#include <vector>

namespace orc::fleet {

// How large a set of differences is: of their absolute values, the median,
// the 90th percentile (linear between order statistics) and the largest,
// with the label (boat, cell) of the largest. All zero when empty.
struct Distribution {
  int count = 0;
  double median = 0;
  double p90 = 0;
  double worst = 0;  // signed: the difference of largest magnitude
  std::string worst_label;
};
Distribution DistributionOf(const std::vector<std::pair<double, std::string>>& labelled);

// The q-quantile (0..1) of sorted values, linear between order statistics.
double Quantile(const std::vector<double>& sorted, double q);

}  // namespace orc::fleet
