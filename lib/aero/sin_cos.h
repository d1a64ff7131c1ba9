#pragma once

#include <cmath>

namespace orc::aero {

// The sine and cosine of an angle, computed once where several terms of the
// model use them (the heel in the wind triangle and every windage element's
// height; an element's apparent wind angle in its drag and the drag's two
// components). The values are std::sin and std::cos of the angle, so a
// function taking a SinCos gives the same bits as its version taking the
// angle.
struct SinCos {
  double sin = 0;
  double cos = 1;
  static SinCos Of(double angle_rad) { return {std::sin(angle_rad), std::cos(angle_rad)}; }
};

}  // namespace orc::aero
