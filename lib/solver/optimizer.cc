#include "lib/solver/optimizer.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace orc::solver {
namespace {

// Typical magnitudes of the variables, which scale them to order one for
// the SQP (its quasi-Newton start and its tolerances).
constexpr double kSpeedScale = 4.0;  // m/s
constexpr double kHeelScale = 0.3;   // rad
constexpr double kAngleScale = 0.5;  // rad

// The variables of the problem: speed, heel, the controls and, for the VMG
// objectives, the true wind angle, with their bounds and scales.
struct Layout {
  size_t controls = 0;
  bool angle = false;
  Eigen::VectorXd scale, lower, upper;  // physical units
  long n() const { return scale.size(); }
  long angle_index() const { return n() - 1; }
};

// Heel is bounded below by zero, or continued to windward (ExtendedResiduals)
// when no trim balances the boat at zero heel.
Layout MakeLayout(const BoatModel& model, const Request& request,
                  std::span<const ControlSpec> bounds, const OptimizerOptions& options, bool windward_heel) {
  Layout l;
  l.controls = bounds.size();
  l.angle = request.objective != Objective::kSpeed;
  const long n = 2 + long(l.controls) + (l.angle ? 1 : 0);
  l.scale.resize(n);
  l.lower.resize(n);
  l.upper.resize(n);
  l.scale(0) = kSpeedScale;
  l.lower(0) = options.equilibrium.min_speed_ms;
  l.upper(0) = model.MaxSpeed();
  l.scale(1) = kHeelScale;
  l.lower(1) = windward_heel ? -kUprightHeelScale : 0.0;
  l.upper(1) = model.MaxHeel();
  for (size_t i = 0; i < l.controls; ++i) {
    const long k = 2 + long(i);
    l.lower(k) = bounds[i].lower;
    l.upper(k) = std::max(bounds[i].upper, bounds[i].lower);
    l.scale(k) = l.upper(k) > l.lower(k) ? l.upper(k) - l.lower(k) : 1.0;
  }
  if (l.angle) {
    l.scale(n - 1) = kAngleScale;
    l.lower(n - 1) = request.twa_min_rad;
    l.upper(n - 1) = request.twa_max_rad;
  }
  return l;
}

class Problem {
 public:
  Problem(const BoatModel& model, const Request& request, const Layout& layout)
      : model_(model), request_(request), layout_(layout), controls_(layout.controls) {}

  Wind WindAt(const Eigen::VectorXd& phys) const {
    return {request_.wind.tws_ms, layout_.angle ? phys(layout_.angle_index()) : request_.wind.twa_rad};
  }
  std::span<const double> ControlsAt(const Eigen::VectorXd& phys) {
    for (size_t i = 0; i < controls_.size(); ++i) controls_[i] = phys(2 + long(i));
    return controls_;
  }

  SqpProblem Sqp() {
    SqpProblem p;
    p.lower = layout_.lower.cwiseQuotient(layout_.scale);
    p.upper = layout_.upper.cwiseQuotient(layout_.scale);
    p.constraints = 2;
    p.evaluate = [this](const Eigen::VectorXd& x, Eigen::VectorXd* c) {
      const Eigen::VectorXd phys = x.cwiseProduct(layout_.scale);
      const Wind wind = WindAt(phys);
      const Residuals r = ExtendedResiduals(model_, wind, {phys(0), phys(1)}, ControlsAt(phys));
      (*c)(0) = r.drive_n / model_.ForceScale(wind);
      (*c)(1) = r.moment_nm / model_.MomentScale(wind);
      return std::isfinite((*c)(0)) && std::isfinite((*c)(1));
    };
    p.objective = [this](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
      g->setZero(x.size());
      if (request_.objective == Objective::kSpeed) {
        (*g)(0) = -1;
        return -x(0);
      }
      // Maximise +/- V cos(twa): upwind positive, downwind negative.
      const double sign = request_.objective == Objective::kBeatVmg ? 1.0 : -1.0;
      const long a = layout_.angle_index();
      const double twa = x(a) * layout_.scale(a);
      (*g)(0) = -sign * std::cos(twa);
      (*g)(a) = sign * x(0) * std::sin(twa) * layout_.scale(a);
      return -sign * x(0) * std::cos(twa);
    };
    return p;
  }

 private:
  const BoatModel& model_;
  const Request& request_;
  const Layout& layout_;
  std::vector<double> controls_;
};

// The optimum an SQP run reached, re-evaluated and classified.
Optimum Finish(const BoatModel& model, const Request& request, const Layout& layout,
               const SqpResult& r, const OptimizerOptions& options) {
  Optimum o;
  o.evaluations = r.evaluations;
  const Eigen::VectorXd phys = r.x.cwiseProduct(layout.scale);
  o.controls.resize(layout.controls);
  for (size_t i = 0; i < layout.controls; ++i) o.controls[i] = phys(2 + long(i));
  o.twa_rad = layout.angle ? phys(layout.angle_index()) : request.wind.twa_rad;
  const Wind wind{request.wind.tws_ms, o.twa_rad};
  Motion motion{phys(0), phys(1)};
  if (motion.heel_rad < 0) {
    motion = {UprightSpeed(model, wind, o.controls, motion.speed_ms, options.equilibrium, &o.evaluations), 0.0};
  }
  Equilibrium& e = o.equilibrium;
  e.motion = motion;
  ++o.evaluations;
  e.residuals = model.Evaluate(wind, e.motion, o.controls);
  e.status = Classify(model, wind, e.motion, e.residuals, options.equilibrium);
  if (!e.ok() && r.status != SqpStatus::kInfeasible) {
    // Near the optimum but short of the tolerance: balance at these controls.
    const Equilibrium polished = SolveEquilibrium(model, wind, o.controls, motion, options.equilibrium);
    o.evaluations += polished.evaluations;
    if (polished.ok()) e = polished;
  }
  o.optimal = r.status == SqpStatus::kConverged && e.ok();
  // The false root: drive rising with speed (induced drag of a boat barely
  // moving), not a state a boat can sail in.
  if (e.ok() && r.jacobian.rows() == 2 && !(r.jacobian(0, 0) < 0)) {
    e.status = EquilibriumStatus::kFailed;
    o.optimal = false;
  }
  if (e.ok()) {
    o.unsailable = model.Unsailable(wind, e.motion, o.controls);
    if (!o.unsailable.empty()) {
      e.status = EquilibriumStatus::kFailed;
      o.optimal = false;
    }
  }
  o.warm = {r.x, r.hessian, r.multipliers};
  return o;
}

}  // namespace

bool OptimizerOptions::IsValid(std::string* why) const {
  std::string problem;
  if (!sqp.IsValid(&problem)) problem = "sqp: " + problem;
  else if (!equilibrium.IsValid(&problem)) problem = "equilibrium: " + problem;
  if (why) *why = problem;
  return problem.empty();
}

namespace {

double ObjectiveOf(const Request& request, const Optimum& o) {
  const double v = o.equilibrium.motion.speed_ms;
  switch (request.objective) {
    case Objective::kSpeed: return v;
    case Objective::kBeatVmg: return v * std::cos(o.twa_rad);
    case Objective::kRunVmg: return -v * std::cos(o.twa_rad);
  }
  return v;
}

// The better of two answers: balanced before not, then by objective.
const Optimum& Better(const Request& request, const Optimum& a, const Optimum& b) {
  if (a.ok() != b.ok()) return a.ok() ? a : b;
  if (a.optimal != b.optimal && std::fabs(ObjectiveOf(request, a) - ObjectiveOf(request, b)) <
                                    1e-9 * std::fabs(ObjectiveOf(request, a))) {
    return a.optimal ? a : b;
  }
  return ObjectiveOf(request, a) >= ObjectiveOf(request, b) ? a : b;
}

Optimum OptimizeOnce(const BoatModel& model, const Request& request,
                     std::span<const ControlSpec> bounds, const Optimum* start,
                     const OptimizerOptions& options, bool windward_heel) {
  const Layout layout = MakeLayout(model, request, bounds, options, windward_heel);
  Problem problem(model, request, layout);
  const SqpProblem sqp = problem.Sqp();
  const long n = layout.n();
  auto scaled = [&](double speed, double heel, std::span<const double> controls, double twa) {
    Eigen::VectorXd phys(n);
    phys(0) = speed;
    phys(1) = heel;
    for (size_t i = 0; i < layout.controls; ++i) phys(2 + long(i)) = controls[i];
    if (layout.angle) phys(layout.angle_index()) = twa;
    return Eigen::VectorXd(phys.cwiseMax(layout.lower).cwiseMin(layout.upper).cwiseQuotient(layout.scale));
  };
  const double twa0 = layout.angle ? std::clamp(request.wind.twa_rad, request.twa_min_rad, request.twa_max_rad)
                                   : request.wind.twa_rad;
  int spent = 0;
  std::optional<Optimum> best;
  int runs = 0;
  auto consider = [&](Optimum o) {
    spent += o.evaluations;
    runs += std::max(o.sqp_runs, 1);
    best = best ? Better(request, *best, o) : o;
  };

  if (start && start->ok() && start->controls.size() == layout.controls) {
    SqpStart warm = start->warm;
    const double twa = layout.angle ? start->twa_rad : twa0;
    warm.x = scaled(start->equilibrium.motion.speed_ms, start->equilibrium.motion.heel_rad,
                    start->controls, twa);
    if (warm.hessian.rows() != n) warm = {warm.x, {}, {}};
    consider(Finish(model, request, layout, SolveSqp(sqp, warm, options.sqp), options));
  }
  if (!best || !best->optimal) {
    // Cold start: the equilibrium at the controls' starts (full power), on
    // the stable branch; overpowered there, at trims towards full
    // de-powering.
    const Motion guess = start && start->ok() ? start->equilibrium.motion : Motion{1.0, 0.1};
    bool depowerable = false;
    for (const ControlSpec& c : bounds) depowerable |= !std::isnan(c.depowered) && c.depowered != c.start;
    std::optional<Optimum> first;
    for (double t : {0.0, 0.5, 1.0}) {
      if (t > 0 && !depowerable) break;
      std::vector<double> controls(layout.controls);
      for (size_t i = 0; i < layout.controls; ++i) {
        const ControlSpec& c = bounds[i];
        const double target = std::isnan(c.depowered) ? c.start : c.depowered;
        controls[i] = std::clamp(c.start + t * (target - c.start), c.lower, c.upper);
      }
      const Equilibrium e = SolveEquilibrium(model, {request.wind.tws_ms, twa0}, controls, guess,
                                             options.equilibrium);
      spent += e.evaluations;
      if (!first) {
        first = Optimum();
        first->equilibrium = e;
        first->controls = controls;
        first->twa_rad = twa0;
      }
      if (e.ok() || (t == 0 && e.status == EquilibriumStatus::kOverpowered && !depowerable)) {
        // From a balanced start, or, with nothing to de-power, from the
        // overpowered state itself (the SQP's restoration takes it on).
        const SqpStart cold{scaled(e.motion.speed_ms, e.motion.heel_rad, controls, twa0), {}, {}};
        consider(Finish(model, request, layout, SolveSqp(sqp, cold, options.sqp), options));
        if (best->ok()) break;
      }
    }
    // Nowhere balanced: the full-power state says why (no drive ends the
    // configuration's range).
    if (!best || !best->ok()) best = first;
  }
  // Stopped short at a control's breakpoint, where the forces kink: the
  // optimum of each side, each a smooth problem, and the better of them.
  if (best->ok() && !best->optimal) {
    for (size_t i = 0; i < layout.controls; ++i) {
      const ControlSpec& c = bounds[i];
      for (double bp : c.breakpoints) {
        const double range = c.upper - c.lower;
        if (!(bp > c.lower && bp < c.upper) || std::fabs(best->controls[i] - bp) > 1e-3 * range) continue;
        const Optimum here = *best;
        for (int side = 0; side < 2; ++side) {
          std::vector<ControlSpec> narrow(bounds.begin(), bounds.end());
          (side == 0 ? narrow[i].upper : narrow[i].lower) = bp;
          Optimum from = here;
          from.warm.hessian.resize(0, 0);  // the variable's scale changes
          consider(OptimizeOnce(model, request, narrow, &from, options, windward_heel));
        }
        break;
      }
    }
  }
  best->evaluations = spent;
  best->sqp_runs = runs;
  return *best;
}

}  // namespace

Optimum Optimize(const BoatModel& model, const Request& request,
                 std::span<const ControlSpec> bounds, const Optimum* start,
                 const OptimizerOptions& options) {
  const Optimum o = OptimizeOnce(model, request, bounds, start, options, false);
  if (o.ok()) return o;
  // Nothing balanced at zero heel or more: an upright boat with righting
  // moment to spare at every trim.
  Optimum upright = OptimizeOnce(model, request, bounds, start, options, true);
  upright.evaluations += o.evaluations;
  upright.sqp_runs += o.sqp_runs;
  return upright.ok() ? upright : o;
}

Optimum MaximizeSpeed(const BoatModel& model, const Wind& wind,
                      std::span<const ControlSpec> bounds, const Optimum* start,
                      const OptimizerOptions& options) {
  return Optimize(model, {wind, Objective::kSpeed, 0, 0}, bounds, start, options);
}

Optimum MaximizeSpeed(const BoatModel& model, const Wind& wind, const Optimum* start,
                      const OptimizerOptions& options) {
  return MaximizeSpeed(model, wind, model.Controls(), start, options);
}

}  // namespace orc::solver
