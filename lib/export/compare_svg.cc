// The overlay of several boats' polars at one wind speed (polar-compare).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "lib/core/units.h"
#include "lib/export/polar_compare.h"

namespace orc::polars {
namespace {

using units::MsToKnots;
using units::Radians;

// Eight colours; the dash moves on by one more with each round of them, so
// that no two of the first 32 boats share both.
constexpr const char* kBoatColours[] = {"#1c5fb8", "#d9480f", "#2b8a3e", "#862e9c",
                                        "#c2255c", "#0b7285", "#5c940d", "#e67700"};
constexpr const char* kBoatDashes[] = {"", "7 4", "2 3", "10 3 2 3"};
constexpr size_t kColourCount = std::size(kBoatColours);

// Coordinates to 0.1 px: compact and the same bytes every run.
std::string Px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", std::abs(v) < 0.05 ? 0.0 : v);
  return buf;
}

// The curve where the boat's source has data: every degree between its
// first and last point, with both ends and the optima.
std::vector<std::pair<double, double>> Samples(const WindCurve& w) {
  std::vector<double> angles = {w.first_twa_rad(), w.last_twa_rad(), w.beat().twa_rad,
                                w.run().twa_rad};
  for (double d = std::ceil(units::Degrees(w.first_twa_rad())); Radians(d) < w.last_twa_rad();
       d += 1) {
    angles.push_back(Radians(d));
  }
  std::sort(angles.begin(), angles.end());
  std::vector<std::pair<double, double>> out;
  for (double a : angles) {
    if (!out.empty() && a - out.back().first < 1e-9) continue;
    out.emplace_back(a, MsToKnots(w.Speed(a).speed_ms));
  }
  return out;
}

}  // namespace

std::string BoatColour(size_t i) { return kBoatColours[i % kColourCount]; }

std::string BoatDash(size_t i) {
  return kBoatDashes[(i / kColourCount + i) % std::size(kBoatDashes)];
}

std::string OverlaySvg(const WindComparison& wind) {
  const int width = 250, height = 350;
  const double cx = 34, cy = height / 2.0, radius = 150;
  double top = 1;
  std::vector<std::vector<std::pair<double, double>>> curves;
  for (const WindCurve* w : wind.curves) {
    curves.push_back(Samples(*w));
    for (const auto& [a, kt] : curves.back()) top = std::max(top, kt);
  }
  top = std::ceil(top);
  auto x = [&](double a, double kt) { return cx + radius * kt / top * std::sin(a); };
  auto y = [&](double a, double kt) { return cy - radius * kt / top * std::cos(a); };
  const std::string tws = std::to_string(std::lround(MsToKnots(wind.tws_ms))) + " kt";
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
                  std::to_string(width) + " " + std::to_string(height) +
                  "\" role=\"img\" aria-label=\"Polars at " + tws +
                  " true wind\">\n<style>.g{stroke:#d5dbe3;stroke-width:1;fill:none}"
                  ".t{font:11px 'DejaVu Sans',Arial,sans-serif;fill:#555}"
                  ".c{fill:none;stroke-width:2.2;stroke-linejoin:round}</style>\n";
  const int step = top > 10 ? 2 : 1;
  for (int k = step; k <= int(top); k += step) {
    const double r = radius * k / top;
    s += "<path class=\"g\" d=\"M" + Px(cx) + " " + Px(cy - r) + " A" + Px(r) + " " + Px(r) +
         " 0 0 1 " + Px(cx) + " " + Px(cy + r) + "\"/><text class=\"t\" x=\"" + Px(cx - 5) +
         "\" y=\"" + Px(cy - r + 4) + "\" text-anchor=\"end\">" + std::to_string(k) + "</text>\n";
  }
  for (int d = 0; d <= 180; d += 30) {
    const double a = Radians(d);
    s += "<line class=\"g\" x1=\"" + Px(cx) + "\" y1=\"" + Px(cy) + "\" x2=\"" + Px(x(a, top)) +
         "\" y2=\"" + Px(y(a, top)) + "\"/>";
    if (d > 0 && d < 180) {
      s += "<text class=\"t\" x=\"" + Px(x(a, top * 1.08)) + "\" y=\"" + Px(y(a, top * 1.08) + 4) +
           "\" text-anchor=\"middle\">" + std::to_string(d) + "\u00b0</text>";
    }
    s += "\n";
  }
  s += "<text class=\"t\" x=\"" + Px(cx + 6) + "\" y=\"14\">kt</text>";
  s += "<text x=\"" + Px(width - 6.0) +
       "\" y=\"18\" text-anchor=\"end\" "
       "style=\"font:bold 15px 'DejaVu Sans',Arial,sans-serif;fill:#123b63\">TWS " +
       tws + "</text>\n";
  for (size_t i = 0; i < curves.size(); ++i) {
    std::string points;
    for (const auto& [a, kt] : curves[i]) {
      if (!points.empty()) points += ' ';
      points += Px(x(a, kt));
      points += ',';
      points += Px(y(a, kt));
    }
    const std::string dash = BoatDash(i);
    s += "<polyline class=\"c\" stroke=\"" + BoatColour(i) + "\"" +
         (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + " points=\"" + points +
         "\"/>\n";
    for (const VmgPoint& o : {wind.curves[i]->beat(), wind.curves[i]->run()}) {
      const double kt = MsToKnots(o.speed_ms);
      s += "<circle cx=\"" + Px(x(o.twa_rad, kt)) + "\" cy=\"" + Px(y(o.twa_rad, kt)) +
           "\" r=\"3.4\" fill=\"" + BoatColour(i) + "\" stroke=\"#fff\" stroke-width=\"1\"/>";
    }
    s += "\n";
  }
  return s + "</svg>\n";
}

}  // namespace orc::polars
