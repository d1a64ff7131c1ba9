#include "lib/aero/windage.h"

#include <cmath>

namespace orc::aero {

double WindageDragArea(const WindageElement& e, double awa_rad, double side_area_m2,
                       double exposed) {
  return WindageDragArea(e, SinCos::Of(awa_rad), side_area_m2, exposed);
}

double WindageHeight(const WindageElement& e, double heel_rad, double rfm) {
  return WindageHeight(e, SinCos::Of(heel_rad), rfm);
}

bool AlongMast(WindageKind kind) {
  return kind == WindageKind::kMastSail || kind == WindageKind::kMastBare ||
         kind == WindageKind::kRigging;
}

}  // namespace orc::aero
