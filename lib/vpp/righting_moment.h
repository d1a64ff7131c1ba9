#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/core/interpolation.h"
#include "proto/lpp.pb.h"
#include "proto/rules_lpp.pb.h"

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
//
// Semi-foiling (3.5.2) the foils carry part of the weight and the hull
// floats at a smaller volume (eq 3.17), a buoyancy fraction of the sailing
// displacement's: its RM_phi is then the curve moved by what lpp's heel
// table at that volume (heel_volume_table, the sailing centre of gravity,
// free trim) loses against the one at the sailing volume, linear in the
// fraction between volume rows as the hydro model blends them; and RMV's
// DSPL and LSM1 are those of the volume row (eq 4.32's bracket is kept at
// the sailing trim's: lpp.pb does not carry it per volume).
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
  // hull_volumes: the semi-foiling hull at the volumes of lpp.pb's volume
  // table (hydro::VolumeRowsOf); InputError naming heel_volume_table when
  // it does not hold them.
  // The stability rules give RMV's coefficient at each volume (eq 4.32);
  // needed with hull_volumes only.
  RightingMoment(const orc::v1::Lpp& lpp, Curve curve, const std::string& where,
                 bool water_ballast = false, bool hull_volumes = false,
                 const orc::v1::StabilityRules* stability = nullptr);

  // RM_phi, N m: the curve (natural cubic spline through its points), at a
  // buoyancy fraction (1: the sailing displacement; the volume rows' range
  // bounds it).
  double Hull(double heel_rad, double fraction = 1) const;
  // RMV of eq 4.32, N m: coefficient x SLR x heel in degrees, SLR the
  // speed-length ratio V [kn] / sqrt(LSM1 [ft]).
  double Rmv(double speed_ms, double heel_rad, double fraction = 1) const;
  // The crew's moment at a heel for a position in [-1, 1] (1: full to
  // windward), N m: eq 4.30 is position x crew_rm_upright x cos(heel).
  double Crew(double heel_rad, double position) const;
  double Total(double heel_rad, double speed_ms, double crew_position, double fraction = 1) const {
    return Hull(heel_rad, fraction) - Rmv(speed_ms, heel_rad, fraction) +
           Crew(heel_rad, crew_position);
  }

  double crew_rm_upright_nm() const { return crew_upright_nm_; }
  double crew_arm_m() const { return crew_arm_m_; }

 private:
  // A volume row: its buoyancy fraction, RM_phi's change from the sailing
  // volume's at every heel, and RMV's coefficient there (eq 4.32 with the
  // volume's DSPL, LSM1, B and AMS1, times sqrt(LSM1 sailing / LSM1 there)
  // for SLR, which Rmv takes on the sailing LSM1).
  struct VolumeCurve {
    double fraction = 1;
    CubicSpline delta;
    double rmv_coefficient_nm = 0;
  };
  // The volume rows' weights at a fraction: the two rows around it (index
  // into volumes_, -1 for the sailing volume) and the second's weight.
  struct VolumeBlend {
    int lower = -1, upper = -1;
    double t = 0;
  };
  VolumeBlend BlendAt(double fraction) const;

  CubicSpline curve_;
  std::optional<CubicSpline> delta_;  // kWaterOnCentrelineKeelCanted
  std::vector<VolumeCurve> volumes_;  // fraction decreasing, below 1
  double rmv_coefficient_nm_ = 0;
  double sqrt_lsm1_ft_ = 1;
  double crew_upright_nm_ = 0;
  double crew_arm_m_ = 0;
};

}  // namespace orc::vpp
