#pragma once

#include <string>

namespace orc::certificate {

// Pieces shared by the certificate's inline SVG plots.

// A coordinate to 0.1 px: compact and the same bytes every run.
std::string SvgNumber(double v);

// Appends "x,y" to an SVG points list.
void SvgPoint(std::string* points, double x, double y);

// The opening <svg> element with the plots' styles (classes axis, tick,
// grid, curve); title is its accessible label.
std::string SvgOpen(int width, int height, const char* title);

}  // namespace orc::certificate
