#include "lib/aero/environment.h"

#include <cmath>

namespace orc::aero {

WindProfile::WindProfile(double z0_m, double zref_m)
    : z0_m_(z0_m), zref_m_(zref_m), inverse_log_ref_(1 / std::log(zref_m / z0_m)) {}

TrueWind::TrueWind(double tws_ms, double twa_rad, double speed_ms, double heel_rad)
    : TrueWind(tws_ms, SinCos::Of(twa_rad), speed_ms, SinCos::Of(heel_rad)) {}

TrueWind::TrueWind(double tws_ms, SinCos twa, double speed_ms, SinCos heel)
    : along_(tws_ms * twa.cos), across_(tws_ms * twa.sin * heel.cos), speed_ms_(speed_ms) {}

ApparentWind WindTriangle(double tws_ms, double twa_rad, double speed_ms, double heel_rad,
                          double profile_factor) {
  return TrueWind(tws_ms, twa_rad, speed_ms, heel_rad).At(profile_factor);
}

double VelocityMadeGood(double speed_ms, double twa_rad) { return speed_ms * std::cos(twa_rad); }

double VelocityMadeOnCourse(double speed_ms, double twa_rad, double course_rad) {
  return speed_ms * std::cos(twa_rad - course_rad);
}

}  // namespace orc::aero
