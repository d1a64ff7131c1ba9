#pragma once

#include <string>

#include "lib/certificate/certificate_view.h"

namespace orc::certificate {

// The righting arm curve as a small plot: GZ (m) against heel 0-180 deg,
// the limit of positive stability marked; inline SVG. Empty for no curve.
std::string RightingArmSvg(const RightingCurve& curve, int width, int height);

}  // namespace orc::certificate
