#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "lib/hydro/appendage_residuary.h"
#include "lib/hydro/gyradius.h"
#include "lib/hydro/induced.h"
#include "lib/hydro/parameters.h"
#include "lib/hydro/rr_network.h"
#include "lib/hydro/rr_surfaces.h"
#include "lib/hydro/transom.h"
#include "lib/hydro/waves.h"
#include "proto/rules.pb.h"

// The hydrodynamic force model of chapter 6 for the equilibrium solver:
// built once per boat from its parameters and the rules (everything that
// does not depend on the sailing state is computed then), evaluated at every
// iteration.

namespace orc::hydro {

// The sailing state the drag depends on (SI; TWS and TWA as the environment
// of chapter 7 gives them).
struct HydroState {
  double speed_ms = 0;  // Vs
  double heel_rad = 0;  // phi, leeward side down
  // Hydrodynamic side force the hull, appendages and foils must carry: the
  // aerodynamic heeling force FHA (eq 3.7, 5.54), N.
  double side_force_n = 0;
  // Aerodynamic driving force (eq 3.3), N: its ratio to side_force_n sets
  // the multiplier of Figure 6.10.
  double drive_force_n = 0;
  double tws_ms = 0;    // true wind speed (eqs 6.46-6.48, 6.66)
  double twa_rad = 0;   // true wind angle (eq 6.73)
  bool upwind = false;  // upwind sail set: the material length factor of 6.9
  double foil_cl = 0;   // foil lift coefficient, optimised by the solver (3.5)

  // The first thing wrong ("" when usable): negative or non-finite values.
  std::string Problem() const;
};

// Every component of the resistance (N) and the side-force model's results.
struct HydroForces {
  double viscous_canoe_n = 0;         // eq 6.2 at the heeled wetted area (6.4)
  double viscous_appendages_n = 0;    // eqs 6.3-6.9, 6.13-6.15, boards, foils
  double centreboard_n = 0;           // eqs 6.10-6.12
  double propeller_n = 0;             // eq 6.16, with a strut drive's skeg
  double transom_n = 0;               // 6.6
  double residuary_canoe_n = 0;       // 6.3: blend of the two below
  double residuary_surfaces_n = 0;    // 6.3.1
  double residuary_network_n = 0;     // 6.3.2; 0 where the network has no share
  double network_share = 0;           // the network's share in residuary_canoe_n
  double residuary_appendages_n = 0;  // 6.3.3
  double induced_n = 0;               // 6.5 (hull and appendages)
  double induced_foils_n = 0;         // eq 3.12
  double rail_under_n = 0;            // 6.7
  double added_waves_n = 0;           // 6.8
  double total_n = 0;                 // FRW of eq 3.2

  InducedResult induced;         // leeway, side-force shares, corrections
  double foil_side_force_n = 0;  // to windward
  double foil_vertical_force_n = 0;
  double foil_roll_moment_nm = 0;  // righting positive
  double buoyancy_fraction = 1;    // of the conditions used (3.5.2)
  // F_z_hydrostatic of eq 3.17: rho g times the immersed volume of the hull
  // condition used (0 flying; 0 too where lpp gave no volumes).
  double hydrostatic_lift_n = 0;
  double foil_cl = 0;   // the lift coefficient the foils work at (eqs 3.16, 3.19)
  bool flying = false;  // full foiling, the foils carry the whole weight (3.5.3)
};

// The parts of the rules data the hydro model and HydroParametersFrom read.
inline constexpr std::string_view kRulesRead[] = {"hydro", "lpp.lengths.imsl_coefficient"};

class HydroModel {
 public:
  // InputError naming the parameter (or the rules field) when unusable.
  HydroModel(const HydroParameters& parameters, const orc::v1::Rules& rules);

  // Never NaN for a state without a Problem(); speeds below 1 cm/s are
  // taken as 1 cm/s.
  HydroForces Evaluate(const HydroState& state) const;

  const GyradiusTerms& gyradius() const { return gyradius_; }
  double pipa_m2() const { return pipa_m2_; }
  double centreboard_area_m2() const { return centreboard_area_m2_; }
  const TransomModel& transom() const { return transom_; }
  // Eq 3.18 (infinite without foils).
  double takeoff_speed_ms() const { return takeoff_speed_ms_; }
  // Eq 3.19: the foil lift coefficient that carries the weight at this
  // speed and heel (the full-foiling CL; infinite without foils).
  double FlyingCl(double speed_ms, double heel_rad) const;
  const HydroParameters& parameters() const { return p_; }
  // The heels in [lo, hi] at which, at this speed and wind and the hull at
  // this buoyancy fraction (not flying), the keel root meets the trough or
  // the crest of eq 6.46's wave: tratio reaches its bound of 0 (eqs
  // 6.41-6.42) and the induced drag kinks, its growth with heel slowing
  // past it, so that an optimum may lie on either side.
  std::vector<double> RootKinkHeels(double speed_ms, double tws_ms, double fraction, double lo,
                                    double hi) const;

  // Speeds are taken at least this large (1 cm/s).
  static constexpr double kMinSpeed = 0.01;
  // Strips of all appendages together, at most.
  static constexpr size_t kMaxStrips = 64;

 private:
  // Up to eight conditions (four heels of the C1 cubic x two buoyancy
  // fractions) and their weights.
  struct Blend {
    std::array<size_t, 8> node{};
    std::array<double, 8> weight{};
    int count = 0;
  };
  struct Residuary {
    double canoe_n = 0, surfaces_n = 0, network_n = 0, share = 0, appendages_n = 0;
  };
  using StripBuffer = std::array<AppendageStrip, kMaxStrips>;

  // Flying (3.5.3) on HydroParameters::flying where there are such conditions.
  Blend BlendAt(double heel_rad, double fraction, bool flying) const;
  const HullCondition& Node(size_t i) const;  // conditions, then flying
  HullCondition Scalars(const Blend& b) const;
  // The inputs of the induced-drag model that depend on the hull condition
  // and the speed alone (KeelRootFactor's).
  InducedInputs RootInputs(const HullCondition& c, double speed_ms, double tws_kt) const;
  void Strips(const Blend& b, StripBuffer& out) const;
  Residuary ResiduaryAt(const Blend& b, const HullCondition& c, const StripBuffer& strips,
                        double speed_ms, bool upwind) const;
  double AppendageViscous(const StripBuffer& strips, double q_pa, double speed_ms, double canoe_cf,
                          double lsm1_m, const InducedResult& induced, double side_force_n) const;

  HydroParameters p_;
  orc::v1::HydroRules rules_;
  double imsl_coefficient_ = 0;
  double rho_ = 0, nu_ = 0;
  double length_factor_ = 1;          // Table 6.4 for the hull material
  std::vector<size_t> strip_offset_;  // first strip of each appendage; back() = total
  std::vector<std::vector<AppendageStrip>> node_strips_;
  std::vector<double> node_rr_volume_m3_;  // canoe volume plus any long keel's
  std::vector<RrCurve> curves_upwind_, curves_other_;
  RrSurfaces surfaces_;
  CompositeLength composite_;
  RrNetwork network_;
  AppendageResiduary appendage_rr_;
  InducedModel induced_;
  WavesModel waves_;
  TransomModel transom_;
  GyradiusTerms gyradius_;
  double pipa_m2_ = 0;
  double centreboard_area_m2_ = 0;
  double takeoff_speed_ms_ = 0;
};

}  // namespace orc::hydro
