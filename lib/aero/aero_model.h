#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "lib/aero/aero_constants.h"
#include "lib/aero/configuration.h"
#include "lib/aero/depowering.h"
#include "lib/aero/environment.h"
#include "lib/aero/lookup.h"
#include "lib/aero/sin_cos.h"
#include "lib/aero/windage.h"
#include "proto/rules.pb.h"

namespace orc::aero {

// The sailing state the aerodynamic force model is asked about (3.2):
// wind, boat speed, heel and the two trim parameters.
struct AeroState {
  double tws_ms = 0;    // V_T at the reference height (eq 7.1)
  double twa_rad = 0;   // beta_T in [0, pi]
  double speed_ms = 0;  // V_s, at least 0
  double heel_rad = 0;  // phi in [0, pi/2]
  double flat = 1;      // in [0, 1] (5.1.3, eq 5.48)
  // The configuration's de-powering parameter (5.1.3): RED in [0, 2] with the
  // jib scheme (2 is full sail), reef in [0, 1] with the reef scheme (1 is
  // full sail). AeroModel::Limits gives the range the optimiser may use.
  double reef = 0;
};

// The ranges of the trim parameters (5.1.3).
struct TrimLimits {
  double flat_min = 0;
  double flat_max = 1;
  double reef_min = 0;
  double reef_max = 1;  // full sail
};

// The sails' forces before windage (5.4, 5.5).
struct SailForces {
  double awa_rad = 0;  // apparent wind at the centre of effort (7.1)
  double aws_ms = 0;
  double wind_height_m = 0;      // where it is taken: (HBI + Z_CE) cos(heel) above the water
  double zce_m = 0;              // Z_CE above the base of I, reduced and twisted (eqs 5.39, 5.40)
  double area_m2 = 0;            // the sails' current area, with the Power and SHAPE functions
  double cl_max = 0;             // eq 5.36
  double cd0_max = 0;            // eq 5.37
  double kpp = 0;                // eq 5.41
  double fcdj = 0;               // eq 5.47
  double heff_m = 0;             // eqs 5.43-5.45
  double efficiency = 0;         // CE, eq 5.46
  double fcdmult = 0;            // eq 5.47
  double cl = 0;                 // eq 5.48
  double cd = 0;                 // eq 5.47
  double thrust_n = 0;           // FRA_B4_Windage, eqs 5.49, 5.51
  double heeling_force_n = 0;    // FHA_B4_Windage, eqs 5.50, 5.52
  double heeling_moment_nm = 0;  // HMA_B4_Windage, eq 5.56
};

struct AeroForces {
  ReducedPlan plan;
  SailForces sails;
  std::array<WindageForces, kWindageKinds> windage{};  // by WindageKind, elements of a kind summed
  double thrust_n = 0;                                 // FRA, eq 5.53
  double heeling_force_n = 0;    // FHA, eq 5.54 (with the rigging, which eq 3.7 omits)
  double heeling_moment_nm = 0;  // HMA about the water plane, eq 5.55
  // Evaluations of the sail set it took to find the centre of effort's wind.
  int wind_evaluations = 0;
};

// The parts of the rules data the aero model and ConfigurationFromRig read.
inline constexpr std::string_view kRulesRead[] = {"aero", "rig.spinnaker"};

// The aerodynamic force model of one sail configuration (chapter 5 in the
// VPP loop, with the environment of chapter 7): built once per
// configuration, evaluated at every iteration of the solver.
//
// The sails see the apparent wind at their centre of effort (7.1), whose
// height depends, through the weights of eq 5.39, on the apparent wind
// angle: Evaluate finds the consistent height by the secant method (Brent's
// method if that stalls), in three or four evaluations of the sail set.
// Each windage element sees the wind at its own height (5.3). One
// evaluation costs about 0.7 us (tests/aero/aero_bench.cc), half of it in
// the atan2, hypot, log and sin/cos of the wind triangles.
class AeroModel {
 public:
  // Checks the configuration (InputError naming `where`) and the aero rules
  // (InputError naming the field), and prepares the sails' tables.
  AeroModel(AeroConfiguration config, const orc::v1::Rules& rules,
            const std::string& where = "configuration");

  // Forces and moment at a state; InternalError for a state outside the
  // documented ranges (the caller's bug). Thread-safe; allocates nothing but
  // in the rare Brent fallback.
  AeroForces Evaluate(const AeroState& state) const;

  // flat8: Flat_8 of 5.1.3 (the flat sailed with the jib upwind at 8 kt and
  // 52 degrees; 1 until it is known), which scales Flat_MIN with the jib.
  TrimLimits Limits(double flat8 = 1) const;

  const AeroConfiguration& configuration() const { return config_; }
  const AeroConstants& constants() const { return constants_; }

  // Sails a configuration may hold.
  static constexpr size_t kMaxSails = 8;

 private:
  // A sail's coefficient tables on one grid of angles (the union of its own
  // and its roller-furling table), so that one search serves all three:
  // values and the monotone cubic's slopes there.
  struct PreparedSail {
    std::vector<double> awa_rad, cl, cd, dcd0_max, cl_slope, cd_slope, dcd0_slope;
  };
  struct Solved;

  Solved SolveAtHeight(const TrueWind& wind, const ReducedPlan& plan,
                       const std::array<double, kMaxSails>& areas,
                       const std::array<double, kMaxSails>& heights, double twist, double cos_heel,
                       double wind_height_m) const;
  WindageForces ElementForces(size_t index, const TrueWind& wind, double heel_rad, SinCos heel,
                              double rfm) const;

  AeroConfiguration config_;
  AeroConstants constants_;
  orc::v1::SpinnakerRules spinnaker_rules_;
  std::vector<PreparedSail> prepared_;
  SharedGrid sail_grid_;  // the prepared sails' angles, searched once per AWA
  // A windage element's side area against heel (an empty table: constant)
  // and whether its height is measured along the mast (AlongMast).
  struct PreparedElement {
    Table1D side_area;
    bool along_mast = false;
  };
  std::vector<PreparedElement> elements_;  // one per windage element
};

}  // namespace orc::aero
