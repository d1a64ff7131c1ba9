#include "lib/certificate/polar_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lib/certificate/svg_parts.h"
#include "lib/core/units.h"

namespace orc::certificate {
namespace {

const auto N = SvgNumber;
const auto Point = SvgPoint;

double MaxSpeed(const std::vector<PlotCurve>& curves) {
  double top = 1;
  for (const auto& c : curves) {
    for (double v : c.speed_kt) top = std::max(top, v);
  }
  return std::ceil(top);
}

std::string Legend(const std::vector<PlotCurve>& curves, double x, double y) {
  std::string s = "<text x=\"" + N(x) + "\" y=\"" + N(y) + "\" class=\"axis\">TWS</text>\n";
  for (size_t i = 0; i < curves.size(); ++i) {
    const double yy = y + 16 * double(i + 1);
    s += "<line x1=\"" + N(x) + "\" y1=\"" + N(yy - 4) + "\" x2=\"" + N(x + 22) + "\" y2=\"" +
         N(yy - 4) + "\" stroke=\"" + WindColour(i, curves.size()) + "\" stroke-width=\"2.5\"/>";
    char label[32];
    std::snprintf(label, sizeof(label), "%g kt", curves[i].wind_speed_kt);
    s += "<text x=\"" + N(x + 28) + "\" y=\"" + N(yy) + "\" class=\"tick\">" + label + "</text>\n";
  }
  return s;
}

}  // namespace

std::string WindColour(size_t i, size_t n) {
  static const char* kPalette[] = {"#2b4c9b", "#2f73b7", "#2f9bc4", "#2fae93", "#6cb84a",
                                   "#c9b12a", "#ef8a17", "#de5a1f", "#b8222f"};
  const size_t k = n <= 1 ? 0 : (i * 8 + (n - 1) / 2) / (n - 1);
  return kPalette[std::min<size_t>(k, 8)];
}

std::string PolarDiagramSvg(const std::vector<PlotCurve>& curves, int width, int height) {
  const double top = MaxSpeed(curves);
  const double cx = 60, cy = height / 2.0;
  const double radius = std::min(width - 190.0, height / 2.0 - 30);
  auto x = [&](double twa_deg, double kt) {
    return cx + radius * kt / top * std::sin(units::Radians(twa_deg));
  };
  auto y = [&](double twa_deg, double kt) {
    return cy - radius * kt / top * std::cos(units::Radians(twa_deg));
  };
  std::string s = SvgOpen(width, height, "Polar diagram: boat speed against true wind angle");
  const int ring_step = top > 10 ? 2 : 1;
  for (int k = ring_step; k <= int(top); k += ring_step) {
    const double r = radius * k / top;
    s += "<path class=\"grid\" d=\"M" + N(cx) + " " + N(cy - r) + " A" + N(r) + " " + N(r) +
         " 0 0 1 " + N(cx) + " " + N(cy + r) + "\"/>";
    s += "<text x=\"" + N(cx - 6) + "\" y=\"" + N(cy - r + 4) +
         "\" class=\"tick\" text-anchor=\"end\">" + std::to_string(k) + "</text>\n";
  }
  for (int a = 0; a <= 180; a += 15) {
    s += "<line class=\"grid\" x1=\"" + N(cx) + "\" y1=\"" + N(cy) + "\" x2=\"" + N(x(a, top)) +
         "\" y2=\"" + N(y(a, top)) + "\"/>";
    if (a % 30 == 0) {
      s += "<text x=\"" + N(x(a, top * 1.06)) + "\" y=\"" + N(y(a, top * 1.06) + 4) +
           "\" class=\"tick\" text-anchor=\"middle\">" + std::to_string(a) + "\u00b0</text>\n";
    }
  }
  s += "<text x=\"" + N(cx - 40) + "\" y=\"" + N(cy + 4) + "\" class=\"axis\">kt</text>\n";
  for (size_t i = 0; i < curves.size(); ++i) {
    const PlotCurve& c = curves[i];
    const std::string colour = WindColour(i, curves.size());
    std::string points;
    for (size_t k = 0; k < c.twa_deg.size(); ++k) {
      Point(&points, x(c.twa_deg[k], c.speed_kt[k]), y(c.twa_deg[k], c.speed_kt[k]));
    }
    s += "<polyline class=\"curve\" stroke=\"" + colour + "\" points=\"" + points + "\"/>\n";
    for (auto [a, v] :
         {std::pair{c.beat_twa_deg, c.beat_speed_kt}, {c.gybe_twa_deg, c.gybe_speed_kt}}) {
      s += "<circle cx=\"" + N(x(a, v)) + "\" cy=\"" + N(y(a, v)) + "\" r=\"3.2\" fill=\"" +
           colour + "\" stroke=\"#fff\" stroke-width=\"1\"/>";
    }
    s += "\n";
  }
  s += Legend(curves, width - 110.0, 30);
  return s + "</svg>\n";
}

std::string SpeedAngleSvg(const std::vector<PlotCurve>& curves, int width, int height) {
  const double top = MaxSpeed(curves);
  const double left = 50, right = width - 130.0, upper = 20, lower = height - 40.0;
  auto x = [&](double twa) { return left + (right - left) * twa / 180; };
  auto y = [&](double kt) { return lower - (lower - upper) * kt / top; };
  std::string s = SvgOpen(width, height, "Boat speed against true wind angle");
  for (int k = 0; k <= int(top); ++k) {
    s += "<line class=\"grid\" x1=\"" + N(left) + "\" y1=\"" + N(y(k)) + "\" x2=\"" + N(right) +
         "\" y2=\"" + N(y(k)) + "\"/>";
    if (top <= 12 || k % 2 == 0) {
      s += "<text x=\"" + N(left - 6) + "\" y=\"" + N(y(k) + 4) +
           "\" class=\"tick\" text-anchor=\"end\">" + std::to_string(k) + "</text>\n";
    }
  }
  for (int a = 0; a <= 180; a += 30) {
    s += "<line class=\"grid\" x1=\"" + N(x(a)) + "\" y1=\"" + N(upper) + "\" x2=\"" + N(x(a)) +
         "\" y2=\"" + N(lower) + "\"/><text x=\"" + N(x(a)) + "\" y=\"" + N(lower + 16) +
         "\" class=\"tick\" text-anchor=\"middle\">" + std::to_string(a) + "\u00b0</text>\n";
  }
  s += "<text x=\"" + N((left + right) / 2) + "\" y=\"" + N(height - 6.0) +
       "\" class=\"axis\" text-anchor=\"middle\">true wind angle</text>";
  s += "<text x=\"14\" y=\"" + N(upper + 10) + "\" class=\"axis\">kt</text>\n";
  for (size_t i = 0; i < curves.size(); ++i) {
    const PlotCurve& c = curves[i];
    std::string points;
    for (size_t k = 0; k < c.twa_deg.size(); ++k) {
      Point(&points, x(c.twa_deg[k]), y(c.speed_kt[k]));
    }
    s += "<polyline class=\"curve\" stroke=\"" + WindColour(i, curves.size()) + "\" points=\"" +
         points + "\"/>\n";
  }
  s += Legend(curves, width - 110.0, 30);
  return s + "</svg>\n";
}

std::vector<PlotCurve> PlotCurvesOf(const orc::v1::Polar& polar) {
  std::vector<PlotCurve> curves;
  for (const orc::v1::WindPolar& w : polar.winds()) {
    PlotCurve c;
    c.wind_speed_kt = units::MsToKnots(w.tws_ms());
    for (int i = 0; i < w.twa_rad_size() && i < w.speed_ms_size(); ++i) {
      c.twa_deg.push_back(units::Degrees(w.twa_rad(i)));
      c.speed_kt.push_back(units::MsToKnots(w.speed_ms(i)));
    }
    c.beat_twa_deg = units::Degrees(w.beat().twa_rad());
    c.beat_speed_kt = units::MsToKnots(w.beat().speed_ms());
    c.gybe_twa_deg = units::Degrees(w.run().twa_rad());
    c.gybe_speed_kt = units::MsToKnots(w.run().speed_ms());
    curves.push_back(std::move(c));
  }
  return curves;
}

}  // namespace orc::certificate
