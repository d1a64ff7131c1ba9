#include "lib/vpp/righting_moment.h"

#include <cmath>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"

namespace orc::vpp {
namespace {

using Curve = RightingMoment::Curve;

const google::protobuf::RepeatedPtrField<orc::v1::RightingArm>& CurveField(const orc::v1::Lpp& lpp,
                                                                           Curve which,
                                                                           std::string* field) {
  const orc::v1::Stability& s = lpp.stability();
  switch (which) {
    case Curve::kBallastToWindward:
      *field = "stability.movable_ballast.curve";
      return s.movable_ballast().curve();
    case Curve::kKeelCanted:
      *field = "stability.movable_ballast.keel_canted_curve";
      return s.movable_ballast().keel_canted_curve();
    case Curve::kWaterToWindward:
      *field = "stability.water_ballast.curve";
      return s.water_ballast().curve();
    case Curve::kWaterOnCentreline:
    case Curve::kWaterOnCentrelineKeelCanted:
      *field = "stability.water_ballast.centreline_curve";
      return s.water_ballast().centreline_curve();
    case Curve::kSailing: break;
  }
  *field = "stability.curve";
  return s.curve();
}

CubicSpline SplineOf(const google::protobuf::RepeatedPtrField<orc::v1::RightingArm>& curve,
                     const std::string& field, const CubicSpline* minus = nullptr) {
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
    moments.push_back(r.righting_moment_nm() - (minus ? (*minus)(r.heel_rad()) : 0.0));
  }
  if (heels.size() < 4 || heels.front() != 0 || heels.back() < units::Radians(60)) {
    throw InputError(field + ": " + std::to_string(heels.size()) +
                     " points — expected the curve from 0 to at least 60 degrees of heel");
  }
  return CubicSpline(heels, moments);
}

CubicSpline CurveOf(const orc::v1::Lpp& lpp, Curve which, const std::string& where) {
  std::string field;
  const auto& curve = CurveField(lpp, which, &field);
  return SplineOf(curve, where + ": " + field);
}

}  // namespace

RightingMoment::RightingMoment(const orc::v1::Lpp& lpp, Curve curve, const std::string& where,
                               bool water_ballast)
    : curve_(CurveOf(lpp, curve, where)),
      rmv_coefficient_nm_(water_ballast ? lpp.stability().water_ballast().rmv().coefficient_nm()
                                        : lpp.stability().rmv().coefficient_nm()),
      crew_upright_nm_(lpp.stability().crew().crew_rm_upright_nm()),
      crew_arm_m_(lpp.stability().crew().crew_arm_m()) {
  if (curve == Curve::kWaterOnCentrelineKeelCanted) {
    const CubicSpline dry = CurveOf(lpp, Curve::kSailing, where);
    delta_ = SplineOf(lpp.stability().movable_ballast().keel_canted_curve(),
                      where + ": stability.movable_ballast.keel_canted_curve", &dry);
  }
  const double lsm1 = water_ballast
                          ? lpp.stability().water_ballast().sailing_trim().lengths().lsm1_m()
                          : lpp.sailing_trim().lengths().lsm1_m();
  const std::string lsm1_field =
      water_ballast ? "stability.water_ballast.sailing_trim" : "sailing_trim";
  if (!(lsm1 > 0))
    throw InputError(where + ": " + lsm1_field + ".lengths.lsm1_m: not positive — expected LSM1");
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
