#pragma once

#include <cmath>

#include "lib/aero/configuration.h"
#include "lib/aero/sin_cos.h"

namespace orc::aero {

// What one windage element (or all of one kind) adds to the aerodynamic
// forces (5.3, eqs 5.26-5.27, 5.53-5.55). The drag acts along the apparent
// wind at the element's own height; thrust is along the track (negative:
// the drag holds the boat back), the heeling force across the mast plane.
struct WindageForces {
  double drag_n = 0;             // q Cd A_ref (eqs 5.26, 5.27)
  double thrust_n = 0;           // FRA_x = -D cos(beta)
  double heeling_force_n = 0;    // FHA_x = D sin(beta)
  double heeling_moment_nm = 0;  // HMA_x = FHA_x z
};

// Eq 5.27 times A_ref: the element's drag area at a local AWA in [0, pi],
// head-on area and coefficient weighted by |cos(beta)| (the text's cos(beta)
// sgn(90 - beta): 180 degrees is the head-on case again) and the side ones
// by sin(beta). side_area_m2 is the element's side area at the heel;
// exposed is the share of both areas exposed at rfm.
double WindageDragArea(const WindageElement& element, double awa_rad, double side_area_m2,
                       double exposed);
// The same with the angle's sine and cosine given (the same result);
// inline, as the model evaluates it for every element at every iteration.
inline double WindageDragArea(const WindageElement& e, SinCos awa, double side_area_m2,
                              double exposed) {
  return exposed * (e.cd_front * e.area_front_m2 * std::abs(awa.cos) +
                    e.cd_side * side_area_m2 * awa.sin);  // eq 5.27
}

// The share of an element's areas exposed at the mainsail reduction rfm
// (Table 5.12: the mast beside the sail, x rfm, and above it, x (1 - rfm)).
inline double ExposedShare(ReefShare share, double rfm) {
  switch (share) {
    case ReefShare::kRfm: return rfm;
    case ReefShare::kOneMinusRfm: return 1 - rfm;
    case ReefShare::kAll: break;
  }
  return 1;
}

// The element's height above the waterline at a heel and rfm (Table 5.12),
// which is also the arm of its heeling moment.
double WindageHeight(const WindageElement& element, double heel_rad, double rfm);
// The same with the heel's sine and cosine given (the same result; inline).
inline double WindageHeight(const WindageElement& e, SinCos heel, double rfm) {
  return e.zce_m + e.zce_heel_m * heel.sin + e.zce_rfm_m * rfm;  // Table 5.12
}

// Mast and rigging heights are measured along the mast: their height above
// the water, where the wind gradient is taken, is z cos(heel). The hull and
// crew heights of Table 5.12 already follow the heel (B sin(phi) terms).
bool AlongMast(WindageKind kind);

}  // namespace orc::aero
