#pragma once

#include <string>
#include <vector>

#include "lib/certificate/certificate_view.h"
#include "proto/polar.pb.h"

namespace orc::certificate {

// The colour of the i-th of n wind speeds, light air blue to strong wind red.
std::string WindColour(size_t i, size_t n);

// A polar diagram: boat speed (kt) as the radius against true wind angle,
// 0 deg at the top and 180 at the bottom, one curve per wind speed with its
// optimum beat and run angles dotted; inline SVG.
std::string PolarDiagramSvg(const std::vector<PlotCurve>& curves, int width, int height);

// The same curves on Cartesian axes: speed against true wind angle.
std::string SpeedAngleSvg(const std::vector<PlotCurve>& curves, int width, int height);

// The best-of-configurations curve of every wind speed of a velocity
// prediction (polar.pb) with its beat and run optima, in knots and degrees.
std::vector<PlotCurve> PlotCurvesOf(const orc::v1::Polar& polar);

}  // namespace orc::certificate
