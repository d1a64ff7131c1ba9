#include "lib/vpp/righting_moment.h"

#include <cmath>
#include <vector>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/hydro/adapter.h"
#include "lib/lpp/stability.h"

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

// What the hull's RM_phi loses at volume row `row` of lpp's heel table at
// every volume against the sailing volume's (row 0), heel by heel.
CubicSpline VolumeDelta(const orc::v1::Lpp& lpp, int row, const std::string& where) {
  const int nh = lpp.heel_table_size();
  const std::string field = where + ": heel_volume_table";
  if (lpp.heel_volume_table_size() != nh * lpp.volume_table_size()) {
    throw InputError(field + ": " + std::to_string(lpp.heel_volume_table_size()) +
                     " rows — expected " + std::to_string(nh * lpp.volume_table_size()) +
                     ", the heel table at every volume of volume_table (3.5.2)");
  }
  std::vector<double> heels, deltas;
  for (int h = 0; h < nh; ++h) {
    const orc::v1::Hydrostatics& at = lpp.heel_volume_table(row * nh + h);
    const orc::v1::Hydrostatics& full = lpp.heel_volume_table(h);
    const double heel = at.plane().heel_rad();
    if (!(std::isfinite(at.righting_moment_nm()) && std::isfinite(full.righting_moment_nm())) ||
        (!heels.empty() && !(heel > heels.back())) || heel != full.plane().heel_rad()) {
      throw InputError(field + "[" + std::to_string(row * nh + h) +
                       "]: expected finite righting moments at the heels of heel_table");
    }
    heels.push_back(heel);
    deltas.push_back(at.righting_moment_nm() - full.righting_moment_nm());
  }
  if (heels.size() < 4 || heels.front() != 0) {
    throw InputError(field + ": " + std::to_string(heels.size()) +
                     " heels — expected at least 4 from 0 degrees");
  }
  return CubicSpline(heels, deltas);
}

}  // namespace

RightingMoment::RightingMoment(const orc::v1::Lpp& lpp, Curve curve, const std::string& where,
                               bool water_ballast, bool hull_volumes,
                               const orc::v1::StabilityRules* stability)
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
  if (!hull_volumes) return;
  Check(stability != nullptr, "RightingMoment: the hull at its volumes needs the stability rules");
  // Semi-foiling (3.5.2, eq 3.17): the hull at the volumes the hydro model
  // sails on.
  const orc::v1::Hydrostatics& full = lpp.volume_table(0);
  for (const hydro::VolumeRow& v : hydro::VolumeRowsOf(lpp)) {
    const orc::v1::Hydrostatics& at = lpp.volume_table(v.row);
    const double l0 = full.lengths().lsm1_m(), l = at.lengths().lsm1_m();
    if (!(l0 > 0 && l > 0 && at.displacement_kg() > 0 && at.ams1_m2() > 0)) {
      throw InputError(where + ": volume_table[" + std::to_string(v.row) +
                       "]: LSM1, displacement or AMS1 not positive — expected the hull at that "
                       "volume");
    }
    // Eq 4.32 at the volume: DSPL, LSM1 and the bracket's B / sqrt(AMS1)
    // there (a hull lifted by its foils is narrower at its waterline for
    // its section), and SLR on its LSM1.
    const double rmv =
        lpp::RmvTerms(at.displacement_kg(), l, at.b_m(), at.ams1_m2(), *stability).coefficient_nm();
    volumes_.push_back({v.fraction, VolumeDelta(lpp, v.row, where), rmv * std::sqrt(l0 / l)});
  }
}

RightingMoment::VolumeBlend RightingMoment::BlendAt(double fraction) const {
  VolumeBlend b;
  if (volumes_.empty() || fraction >= 1) return b;
  const double f = std::max(fraction, volumes_.back().fraction);
  // The first row at or below f (f is at least the last row's), and the
  // one above it (-1: the sailing volume).
  size_t k = 0;
  while (k + 1 < volumes_.size() && f < volumes_[k].fraction) ++k;
  const double above = k == 0 ? 1.0 : volumes_[k - 1].fraction;
  b.lower = int(k) - 1;
  b.upper = int(k);
  b.t = (above - f) / (above - volumes_[k].fraction);
  return b;
}

double RightingMoment::Hull(double heel_rad, double fraction) const {
  double rm = curve_(heel_rad) + (delta_ ? delta_->operator()(heel_rad) : 0.0);
  const VolumeBlend b = BlendAt(fraction);
  if (b.upper < 0) return rm;
  const double lower = b.lower < 0 ? 0.0 : volumes_[size_t(b.lower)].delta(heel_rad);
  return rm + (1 - b.t) * lower + b.t * volumes_[size_t(b.upper)].delta(heel_rad);
}

double RightingMoment::Rmv(double speed_ms, double heel_rad, double fraction) const {
  const double slr = units::MsToKnots(speed_ms) / sqrt_lsm1_ft_;
  double coefficient = rmv_coefficient_nm_;
  const VolumeBlend b = BlendAt(fraction);
  if (b.upper >= 0) {
    const double lower = b.lower < 0 ? coefficient : volumes_[size_t(b.lower)].rmv_coefficient_nm;
    coefficient = (1 - b.t) * lower + b.t * volumes_[size_t(b.upper)].rmv_coefficient_nm;
  }
  return coefficient * slr * units::Degrees(heel_rad);  // eq 4.32
}

double RightingMoment::Crew(double heel_rad, double position) const {
  return position * crew_upright_nm_ * std::cos(heel_rad);  // eqs 4.30, 4.31
}

}  // namespace orc::vpp
