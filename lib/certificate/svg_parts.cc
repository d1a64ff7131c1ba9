#include "lib/certificate/svg_parts.h"

#include <cmath>
#include <cstdio>

namespace orc::certificate {

std::string SvgNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", std::abs(v) < 0.05 ? 0.0 : v);
  return buf;
}

void SvgPoint(std::string* points, double x, double y) {
  if (!points->empty()) *points += ' ';
  *points += SvgNumber(x);
  *points += ',';
  *points += SvgNumber(y);
}

std::string SvgOpen(int width, int height, const char* title) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + std::to_string(width) + " " +
         std::to_string(height) + "\" width=\"" + std::to_string(width) + "\" height=\"" +
         std::to_string(height) + "\" role=\"img\" aria-label=\"" + title +
         "\">\n<style>.axis{font:12px 'DejaVu Sans',Arial,sans-serif;fill:#333}"
         ".tick{font:11px 'DejaVu Sans',Arial,sans-serif;fill:#555}"
         ".grid{stroke:#d5dbe3;stroke-width:1;fill:none}"
         ".curve{fill:none;stroke-width:2;stroke-linejoin:round}</style>\n";
}

}  // namespace orc::certificate
