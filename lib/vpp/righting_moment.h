#pragma once

#include <optional>
#include <string>

#include "lib/core/interpolation.h"
#include "proto/lpp.pb.h"

namespace orc::vpp {

// The righting moment of the hull and crew (eq 3.8, 4.4), heel positive to
// leeward, as the aero and hydro models take it:
//
//   RM_total = RM_phi - RMV + RM_crew
//
// RM_phi from the LPP's righting-arm curve of the sailing displacement
// (4.4.1), or from a curve of the movable ballast moved (Curve); RMV of eq
// 4.32 from lpp's coefficient at the displacement sailed; the crew's moment of eqs
// 4.30-4.31 scaled by the crew position (the optimiser's control, 4.4.3).
// The foils' roll moment (3.5) comes from the hydro model.
class RightingMoment {
 public:
  enum class Curve {
    kSailing,            // stability.curve
    kBallastToWindward,  // stability.movable_ballast.curve: every movable ballast to windward
    kKeelCanted,         // movable_ballast.keel_canted_curve: keel canted, tanks empty (3.4.4)
    kWaterToWindward,    // water_ballast.curve: the windward tank full, keel on the centreline
    kWaterOnCentreline,  // water_ballast.centreline_curve: fresh water aboard, no moment
    // Fresh water on the centreline with the keel canted: lpp has no such
    // curve; the centreline curve plus what canting adds to the dry boat
    // (keel_canted_curve - curve), the two moments adding as weights do.
    kWaterOnCentrelineKeelCanted,
  };

  // InputError "<where>: stability.curve: ..." when lpp.pb's curve cannot
  // be used (too short, heels not increasing from 0). With water_ballast,
  // RMV is that of the heavier trim of stability.water_ballast (3.4.4).
  RightingMoment(const orc::v1::Lpp& lpp, Curve curve, const std::string& where,
                 bool water_ballast = false);

  // RM_phi, N m: the curve (natural cubic spline through its points).
  double Hull(double heel_rad) const {
    return curve_(heel_rad) + (delta_ ? delta_->operator()(heel_rad) : 0.0);
  }
  // RMV of eq 4.32, N m: coefficient x SLR x heel in degrees, SLR the
  // speed-length ratio V [kn] / sqrt(LSM1 [ft]).
  double Rmv(double speed_ms, double heel_rad) const;
  // The crew's moment at a heel for a position in [-1, 1] (1: full to
  // windward), N m: eq 4.30 is position x crew_rm_upright x cos(heel).
  double Crew(double heel_rad, double position) const;
  double Total(double heel_rad, double speed_ms, double crew_position) const {
    return Hull(heel_rad) - Rmv(speed_ms, heel_rad) + Crew(heel_rad, crew_position);
  }

  double crew_rm_upright_nm() const { return crew_upright_nm_; }
  double crew_arm_m() const { return crew_arm_m_; }

 private:
  CubicSpline curve_;
  std::optional<CubicSpline> delta_;  // kWaterOnCentrelineKeelCanted
  double rmv_coefficient_nm_ = 0;
  double sqrt_lsm1_ft_ = 1;
  double crew_upright_nm_ = 0;
  double crew_arm_m_ = 0;
};

}  // namespace orc::vpp
