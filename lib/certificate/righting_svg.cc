#include "lib/certificate/righting_svg.h"

#include <algorithm>
#include <cmath>

#include "lib/certificate/svg_parts.h"

namespace orc::certificate {

std::string RightingArmSvg(const RightingCurve& curve, int width, int height) {
  const size_t n = std::min(curve.heel_deg.size(), curve.gz_m.size());
  if (n < 2) return "";
  double top = 0.1, bottom = 0;
  for (size_t i = 0; i < n; ++i) {
    top = std::max(top, curve.gz_m[i]);
    bottom = std::min(bottom, curve.gz_m[i]);
  }
  // Grid lines at a round step giving at most six intervals, the range
  // rounded out to them.
  double step = 0.1;
  for (double s : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0}) {
    step = s;
    if ((top - bottom) / s <= 6) break;
  }
  top = std::ceil(top / step - 1e-9) * step;
  bottom = std::floor(bottom / step + 1e-9) * step;
  const double left = 40, right = width - 16.0, upper = 10, lower = height - 28.0;
  auto x = [&](double heel) { return left + (right - left) * heel / 180; };
  auto y = [&](double gz) { return lower - (lower - upper) * (gz - bottom) / (top - bottom); };
  std::string s = SvgOpen(width, height, "Righting arm curve: GZ against heel");
  for (int k = 0; bottom + k * step <= top + 1e-9; ++k) {
    const double gz = bottom + k * step;
    s += "<line class=\"grid\" x1=\"" + SvgNumber(left) + "\" y1=\"" + SvgNumber(y(gz)) +
         "\" x2=\"" + SvgNumber(right) + "\" y2=\"" + SvgNumber(y(gz)) + "\"" +
         (std::abs(gz) < 1e-9 ? " style=\"stroke:#8a96a3\"" : "") + "/><text x=\"" +
         SvgNumber(left - 4) + "\" y=\"" + SvgNumber(y(gz) + 4) +
         "\" class=\"tick\" text-anchor=\"end\">" + Decimals(gz, 1) + "</text>\n";
  }
  for (int a = 0; a <= 180; a += 30) {
    s += "<line class=\"grid\" x1=\"" + SvgNumber(x(a)) + "\" y1=\"" + SvgNumber(upper) +
         "\" x2=\"" + SvgNumber(x(a)) + "\" y2=\"" + SvgNumber(lower) + "\"/><text x=\"" +
         SvgNumber(x(a)) + "\" y=\"" + SvgNumber(lower + 14) +
         "\" class=\"tick\" text-anchor=\"middle\">" + std::to_string(a) + "\u00b0</text>\n";
  }
  s += "<text x=\"" + SvgNumber(left - 34) + "\" y=\"" + SvgNumber(upper + 4) +
       "\" class=\"tick\">m</text><text x=\"" + SvgNumber((left + right) / 2) + "\" y=\"" +
       SvgNumber(height - 2.0) +
       "\" class=\"tick\" text-anchor=\"middle\">heel, righting arm GZ</text>\n";
  std::string points;
  for (size_t i = 0; i < n; ++i) SvgPoint(&points, x(curve.heel_deg[i]), y(curve.gz_m[i]));
  s += "<polyline class=\"curve\" stroke=\"#123b63\" points=\"" + points + "\"/>\n";
  if (curve.lps_deg > 0 && curve.lps_deg <= 180) {
    const double lx = x(curve.lps_deg);
    // Left of the LPS the curve is above zero: the label goes under it when
    // the plot reaches below zero, over the curve's top otherwise.
    const double label_y = bottom < -step / 2 ? lower - 4 : upper + 12;
    s += "<line x1=\"" + SvgNumber(lx) + "\" y1=\"" + SvgNumber(upper) + "\" x2=\"" +
         SvgNumber(lx) + "\" y2=\"" + SvgNumber(lower) +
         "\" stroke=\"#b8222f\" stroke-dasharray=\"4 3\"/><text x=\"" + SvgNumber(lx - 4) +
         "\" y=\"" + SvgNumber(label_y) +
         "\" class=\"tick\" text-anchor=\"end\" style=\"fill:#b8222f\">LPS " +
         Decimals(curve.lps_deg, 1) + "\u00b0</text>\n";
  }
  return s + "</svg>\n";
}

}  // namespace orc::certificate
