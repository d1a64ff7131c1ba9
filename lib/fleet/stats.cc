#include "lib/fleet/stats.h"

#include <algorithm>
#include <cmath>

namespace orc::fleet {

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double at = q * double(sorted.size() - 1);
  const size_t i = size_t(std::floor(at));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (at - double(i)) * (sorted[i + 1] - sorted[i]);
}

Distribution DistributionOf(const std::vector<std::pair<double, std::string>>& labelled) {
  Distribution d;
  d.count = int(labelled.size());
  if (labelled.empty()) return d;
  std::vector<double> magnitudes;
  for (const auto& [v, label] : labelled) {
    magnitudes.push_back(std::fabs(v));
    // The first of equal magnitudes keeps its place: the same label every run.
    if (std::fabs(v) > std::fabs(d.worst) || d.worst_label.empty()) {
      d.worst = v;
      d.worst_label = label;
    }
  }
  std::sort(magnitudes.begin(), magnitudes.end());
  d.median = Quantile(magnitudes, 0.5);
  d.p90 = Quantile(magnitudes, 0.9);
  return d;
}

}  // namespace orc::fleet
