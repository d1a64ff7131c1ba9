#include "lib/aero/windage.h"

#include <cmath>

namespace orc::aero {

double WindageDragArea(const WindageElement& e, double awa_rad, double side_area_m2,
                       double exposed) {
  return exposed * (e.cd_front * e.area_front_m2 * std::abs(std::cos(awa_rad)) +
                    e.cd_side * side_area_m2 * std::sin(awa_rad));  // eq 5.27
}

double ExposedShare(ReefShare share, double rfm) {
  switch (share) {
    case ReefShare::kRfm: return rfm;
    case ReefShare::kOneMinusRfm: return 1 - rfm;
    case ReefShare::kAll: break;
  }
  return 1;
}

double WindageHeight(const WindageElement& e, double heel_rad, double rfm) {
  return e.zce_m + e.zce_heel_m * std::sin(heel_rad) + e.zce_rfm_m * rfm;  // Table 5.12
}

bool AlongMast(WindageKind kind) {
  return kind == WindageKind::kMastSail || kind == WindageKind::kMastBare ||
         kind == WindageKind::kRigging;
}

}  // namespace orc::aero
