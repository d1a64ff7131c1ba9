#pragma once

#include <cmath>

#include "lib/aero/sin_cos.h"

namespace orc::aero {

// The environment of chapter 7: the wind profile, the wind triangle with
// heel, and the speeds made good. Angles in radians, speeds in m/s, heights
// in m above the water plane.

// Eq 7.1: the true wind speed at height z is V_T(z_ref) log(z / z0) /
// log(z_ref / z0). Factor(z) is that ratio; 0 at and below z0 (no wind
// below the roughness height, where the logarithm would turn negative).
class WindProfile {
 public:
  WindProfile(double z0_m = 0.005, double zref_m = 10);
  // Inline: evaluated for every windage element and sail set at every
  // iteration of the solver.
  double Factor(double z_m) const {
    if (!(z_m > z0_m_)) return 0;
    return std::log(z_m / z0_m_) * inverse_log_ref_;  // eq 7.1
  }
  double z0_m() const { return z0_m_; }
  double zref_m() const { return zref_m_; }

 private:
  double z0_m_, zref_m_, inverse_log_ref_;
};

struct ApparentWind {
  double awa_rad = 0;  // beta_A, 0 ahead .. pi astern
  double aws_ms = 0;   // V_A
};

// Eqs 7.2-7.3: the true wind (speed tws_ms at the reference height, angle
// twa_rad in [0, pi]) resolved along and across the boat's velocity, the
// cross component multiplied by cos(heel) (7.1), for evaluation at the
// heights of the sails and windage elements: At(factor) scales both
// components by the profile factor of the height and adds the boat speed
// to the along component.
class TrueWind {
 public:
  TrueWind(double tws_ms, double twa_rad, double speed_ms, double heel_rad);
  // The same with the angles' sines and cosines given (the same result).
  TrueWind(double tws_ms, SinCos twa, double speed_ms, SinCos heel);
  // Inline, as Factor.
  ApparentWind At(double profile_factor) const {
    const double along = profile_factor * along_ + speed_ms_;  // eq 7.2 denominator
    const double across = profile_factor * across_;            // eq 7.2 numerator
    // atan2 keeps beta_A in [0, pi] when the along component turns negative.
    return {std::atan2(across, along), std::hypot(across, along)};  // eqs 7.2, 7.3
  }

 private:
  double along_, across_, speed_ms_;
};

// The same at one height.
ApparentWind WindTriangle(double tws_ms, double twa_rad, double speed_ms, double heel_rad,
                          double profile_factor);

// Velocity made good to windward (positive) or to leeward (negative) at a
// true wind angle: Vs cos(beta_T) (7.2).
double VelocityMadeGood(double speed_ms, double twa_rad);

// Velocity made along a course at course_rad from the true wind, sailing a
// heading at twa_rad from it (7.2.1): Vs cos(beta_T - course).
double VelocityMadeOnCourse(double speed_ms, double twa_rad, double course_rad);

}  // namespace orc::aero
