#pragma once

#include <string>
#include <vector>

#include "lib/aero/aero_model.h"
#include "lib/hydro/hydro_model.h"
#include "lib/solver/boat_model.h"
#include "lib/vpp/righting_moment.h"
#include "proto/rules_vpp.pb.h"

namespace orc::vpp {

// What one yacht model composes: the aero model of a sail configuration,
// the hydro model and righting moment of a VPP run, and how they meet.
struct YachtParts {
  const aero::AeroModel* aero = nullptr;
  const hydro::HydroModel* hydro = nullptr;
  const RightingMoment* righting = nullptr;
  double rm4_m = 0;         // eq 4.29: vertical centre of lateral resistance below the water
  bool upwind = false;      // the upwind sail set (material length factor of 6.9)
  bool heel_limit = false;  // spinnaker set: the soft heel limit of 5.2.3
  double flat8 = 1;         // Flat_8 of 5.1.3 (jib configurations scale Flat_MIN by it)
  double foil_cl_max = 0;   // 3.5.2: the foils' lift coefficient is at most this
};

// The boat model of chapter 3 for one sail configuration and one VPP run:
// at a wind, speed, heel and trim it returns the two residuals of eqs 3.1
// and 3.4,
//
//   drive  = FRA - FRW                    (eqs 3.1-3.3, 5.53)
//   moment = HMA + RM4 FHA - RM_total     (eqs 3.4-3.8, 5.55)
//
// with FRA, FHA, HMA from the aero model (sails and windage, eqs 5.49-5.56),
// FRW from the hydro model at the side force FHA (chapter 6) plus the soft
// heel limit under spinnaker (5.2.3), and RM_total from the righting moment
// (eq 3.8) and the foils' roll moment (3.5). Heel is positive to leeward in
// all three. The controls (3.1, 5.1.3, 4.4.3, 3.5.1): flat in [Flat_MIN, 1],
// the reef parameter (RED in [0, 2] with the jib, reef in [min, 1] with a
// spinnaker or headsail set flying), the crew position, and the foils' lift
// coefficient where there are foils.
class YachtModel : public solver::BoatModel {
 public:
  enum Control { kFlat = 0, kReef = 1, kCrew = 2, kFoilCl = 3 };

  YachtModel(const YachtParts& parts, const orc::v1::VppRules& rules, const std::string& name);

  const std::vector<solver::ControlSpec>& Controls() const override { return controls_; }
  solver::Residuals Evaluate(const solver::Wind& wind, const solver::Motion& motion,
                             std::span<const double> controls) const override;
  // The sails' force at the true wind (0.5 rho TWS^2 A_ref, TWS at least 1
  // m/s) and its moment about the water at the sails' centre of effort.
  double ForceScale(const solver::Wind& wind) const override;
  double MomentScale(const solver::Wind& wind) const override {
    return ForceScale(wind) * force_arm_m_;
  }
  double MaxHeel() const override { return max_heel_rad_; }
  double MaxSpeed() const override { return max_speed_ms_; }
  void Describe(const solver::Wind& wind, const solver::Motion& motion,
                std::span<const double> controls, orc::v1::PolarPoint* point) const override;
  // A state beyond the leeway bound (vpp.max_leeway_deg), where only the
  // false low-speed equilibria of the induced drag lie.
  // The crew position enters only the crew's righting moment (eq 4.30),
  // linearly, on a boat that cannot fly.
  bool ControlDerivative(const solver::Wind& wind, const solver::Motion& motion,
                         std::span<const double> controls, size_t control,
                         solver::Residuals* d) const override;
  std::string Unsailable(const solver::Wind& wind, const solver::Motion& motion,
                         std::span<const double> controls) const override;
  // The keel root at the wave's trough or crest (HydroModel::RootKinkHeels),
  // the hull at the volume it floats at; none flying.
  std::vector<double> HeelKinks(const solver::Wind& wind, const solver::Motion& motion,
                                std::span<const double> controls, double lo,
                                double hi) const override;
  // The full-foiling run (3.5.3) is in its regime only flying: where the
  // foils cannot carry the weight the boat is semi-foiling, another run.
  bool InRegime(const solver::Wind& wind, const solver::Motion& motion,
                std::span<const double> controls) const override;

  // Every force and moment at a state, for reports and tests.
  struct State {
    aero::AeroForces aero;
    hydro::HydroForces hydro;
    double heel_limit_n = 0;        // 5.2.3
    double drag_n = 0;              // FRW with the heel limit
    double heeling_moment_nm = 0;   // HM_total, eq 3.5
    double righting_moment_nm = 0;  // RM_total, eq 3.8, with the foils' roll moment
    double flying_windage_n = 0;    // the emerged hull's windage flying (3.5.3), in the thrust
    solver::Residuals residuals;
  };
  State Compute(const solver::Wind& wind, const solver::Motion& motion,
                std::span<const double> controls) const;

  const std::string& name() const { return name_; }
  double max_leeway_rad() const { return max_leeway_rad_; }

 private:
  YachtParts parts_;
  std::string name_;
  std::vector<solver::ControlSpec> controls_;
  double weight_n_ = 0;
  double force_per_q_m2_ = 0;  // A_ref
  double force_arm_m_ = 0;     // HBI + the sails' centre of effort at full size
  double max_heel_rad_ = 0;
  double max_speed_ms_ = 0;
  double max_leeway_rad_ = 0;
  double heel_onset_rad_ = 0;
  double heel_drag_per_deg2_ = 0;
  double flying_windage_factor_ = 0;
};

}  // namespace orc::vpp
