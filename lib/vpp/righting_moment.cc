#include "lib/vpp/righting_moment.h"

#include <cmath>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::vpp {
namespace {

CubicSpline CurveOf(const orc::v1::Lpp& lpp, RightingMoment::Curve which,
                    const std::string& where) {
  const bool ballast = which == RightingMoment::Curve::kBallastToWindward;
  const auto& curve = ballast ? lpp.stability().movable_ballast().curve() : lpp.stability().curve();
  const std::string field =
      where + (ballast ? ": stability.movable_ballast.curve" : ": stability.curve");
  std::vector<double> heels, moments;
  // The ballasted curve runs from -180 to 180 degrees, the ballast to
  // windward on the positive side (4.4.1), which is the side sailed.
  for (const orc::v1::RightingArm& r : curve) {
    if (r.heel_rad() < 0) continue;
    if (!heels.empty() && !(r.heel_rad() > heels.back())) {
      throw InputError(field + ": heel " + FormatNumber(units::Degrees(r.heel_rad())) +
                       " deg — expected heels increasing");
    }
    if (!std::isfinite(r.righting_moment_nm())) {
      throw InputError(field + ": righting_moment_nm: not a finite number");
    }
    heels.push_back(r.heel_rad());
    moments.push_back(r.righting_moment_nm());
  }
  if (heels.size() < 4 || heels.front() != 0 || heels.back() < units::Radians(60)) {
    throw InputError(field + ": " + std::to_string(heels.size()) +
                     " points — expected the curve from 0 to at least 60 degrees of heel");
  }
  return CubicSpline(heels, moments);
}

}  // namespace

RightingMoment::RightingMoment(const orc::v1::Lpp& lpp, Curve curve, const std::string& where)
    : curve_(CurveOf(lpp, curve, where)),
      rmv_coefficient_nm_(lpp.stability().rmv().coefficient_nm()),
      crew_upright_nm_(lpp.stability().crew().crew_rm_upright_nm()),
      crew_arm_m_(lpp.stability().crew().crew_arm_m()) {
  const double lsm1 = lpp.sailing_trim().lengths().lsm1_m();
  if (!(lsm1 > 0))
    throw InputError(where + ": sailing_trim.lengths.lsm1_m: not positive — expected LSM1");
  if (!std::isfinite(rmv_coefficient_nm_)) {
    throw InputError(where + ": stability.rmv.coefficient_nm: not a finite number");
  }
  if (!(crew_upright_nm_ >= 0) || !std::isfinite(crew_upright_nm_)) {
    throw InputError(where + ": stability.crew.crew_rm_upright_nm: " +
                     FormatNumber(crew_upright_nm_) + " — expected zero or more");
  }
  sqrt_lsm1_ft_ = std::sqrt(units::MetresToFeet(lsm1));
}

double RightingMoment::Rmv(double speed_ms, double heel_rad) const {
  const double slr = units::MsToKnots(speed_ms) / sqrt_lsm1_ft_;
  return rmv_coefficient_nm_ * slr * units::Degrees(heel_rad);  // eq 4.32
}

double RightingMoment::Crew(double heel_rad, double position) const {
  return position * crew_upright_nm_ * std::cos(heel_rad);  // eqs 4.30, 4.31
}

}  // namespace orc::vpp
