#pragma once

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "proto/polar.pb.h"

namespace orc::solver {

// The solution method of chapter 3 sees the boat model as a black box (3.2):
// given the wind, the boat speed, the heel and the trim controls (flat, RED,
// crew position, ...), it returns the two equilibrium residuals, net force
// along the track and net heeling moment. vpp-solve builds one model per
// sail configuration from the aero, hydro and stability libraries; the tests
// use analytic models whose equilibria are known.

// One optimisation parameter of the model (5.1.3, 3.1): its name, its range
// and where the optimiser starts.
struct ControlSpec {
  std::string name;  // e.g. "flat", "red", "crew"
  double lower = 0;
  double upper = 1;
  double start = 1;  // full power
  // The optimiser stops refining this control at this resolution.
  double tolerance = 1e-3;
  // The value that heels the boat least (full de-powering), where a cold
  // start tries when the start is overpowered; NaN: the start.
  double depowered = std::numeric_limits<double>::quiet_NaN();
  // Values inside the range where the model switches regime and its
  // forces kink (RED = 1 of 5.1.3: the jib stops shrinking and the
  // mainsail starts): the optimiser solves either side of one separately.
  std::vector<double> breakpoints;
  // The control moves weight across the boat (the crew), and its lower
  // bound is the leeward end: a heeled optimum at zero heel with it there
  // is held upright, and the optimiser solves the upright problem too.
  bool leeward_at_lower = false;
};

// The wind the boat sails in: true wind speed at the reference height and
// true wind angle (7.1).
struct Wind {
  double tws_ms = 0;
  double twa_rad = 0;
};

// The unknowns of the equilibrium (3.1).
struct Motion {
  double speed_ms = 0;  // Vs
  double heel_rad = 0;  // phi
};

// The residuals of the two equilibrium equations (3.1, 3.4).
struct Residuals {
  double drive_n = 0;    // FRA - FRW (eq 3.1): thrust less drag
  double moment_nm = 0;  // HM_total - RM_total (eq 3.4): heeling less righting
};

class BoatModel {
 public:
  virtual ~BoatModel() = default;

  virtual const std::vector<ControlSpec>& Controls() const = 0;
  virtual Residuals Evaluate(const Wind& wind, const Motion& motion,
                             std::span<const double> controls) const = 0;

  // Scales that make the residuals comparable at a wind (a force, a
  // moment), such as the sails' force at the true wind speed and its
  // moment: the tolerances are fractions of them, so that light air is
  // solved as finely as a breeze.
  virtual double ForceScale(const Wind& wind) const = 0;
  virtual double MomentScale(const Wind& wind) const = 0;
  // Largest heel the equilibrium may take.
  virtual double MaxHeel() const = 0;
  // Largest speed worth searching (well above any yacht's).
  virtual double MaxSpeed() const = 0;

  // Fills what the model knows of an equilibrium beyond speed and heel: trim
  // parameters in the ORC names (flat, reef, crew arm), apparent wind, forces
  // and the drag components.
  virtual void Describe(const Wind& wind, const Motion& motion, std::span<const double> controls,
                        orc::v1::PolarPoint* point) const = 0;

  // The residuals' partial derivatives in one control where the model has
  // them in closed form (a control that enters one term linearly, such as
  // the crew position in the righting moment), so that the solver need not
  // evaluate the whole model to difference it; false where it has not.
  virtual bool ControlDerivative(const Wind&, const Motion&, std::span<const double>, size_t,
                                 Residuals*) const {
    return false;
  }

  // Whether an equilibrium is in the regime the model describes (the
  // full-foiling run of 3.5.3 flying): points out of it are not sailed by
  // this run, which is no failure (another run sails them).
  virtual bool InRegime(const Wind&, const Motion&, std::span<const double>) const { return true; }

  // The heels in [lo, hi] at which the model's forces kink at this speed
  // and these controls (a drag whose growth with heel changes abruptly, as
  // the keel root meets the wave's trough in eqs 6.41-6.44): an optimum may
  // lie on either side of one, and the optimiser solves the other side too.
  virtual std::vector<double> HeelKinks(const Wind&, const Motion&, std::span<const double>,
                                        double /*lo*/, double /*hi*/) const {
    return {};
  }

  // Why an equilibrium the solver found is no sailing state (a stalled
  // keel, say), or "" when it is one.
  virtual std::string Unsailable(const Wind&, const Motion&, std::span<const double>) const {
    return "";
  }
};

// The residuals with the heel continued below zero, as if the boat could
// heel to windward: a heel of -x evaluates the model upright, adds x /
// kUprightHeelScale moment scales of righting moment and takes as many
// force scales off the drive. An upright boat with righting moment to
// spare (3.1) is then a smooth root of the moment equation at a negative
// heel, and the optimiser always sees a gradient towards a real heel (the
// crew moving in or to leeward). Such a root is reported upright at the
// speed where the drive vanishes at zero heel (UprightSpeed).
inline constexpr double kUprightHeelScale = 0.1;  // rad
Residuals ExtendedResiduals(const BoatModel& model, const Wind& wind, const Motion& motion,
                            std::span<const double> controls);

}  // namespace orc::solver
