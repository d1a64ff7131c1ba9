#pragma once

#include <string>
#include <utility>
#include <vector>

namespace orc::fleet {

// Plots for the fleet pages, as inline SVG: deterministic text (coordinates
// to 0.1 px), no script, readable without CSS.

struct HistogramSpec {
  std::string title;
  std::string x_label;  // e.g. "GPH computed - published, %"
  int bins = 30;
  // Values beyond these quantiles are gathered into the end bins (marked
  // with their count) so that a few wild boats do not flatten the rest.
  double clip_quantile = 0.01;
};
std::string HistogramSvg(const std::vector<double>& values, const HistogramSpec& spec);

struct ScatterSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool identity_line = true;  // y = x, for computed against published
};
// Points with a label each (shown on hover).
struct ScatterPoint {
  double x = 0, y = 0;
  std::string label;
};
std::string ScatterSvg(const std::vector<ScatterPoint>& points, const ScatterSpec& spec);

// About `target` round tick values covering [lo, hi] (steps 1, 2, 2.5, 5 x 10^k).
std::vector<double> NiceTicks(double lo, double hi, int target);

}  // namespace orc::fleet
