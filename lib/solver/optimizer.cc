#include "lib/solver/optimizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>

#include "lib/core/units.h"

namespace orc::solver {
namespace {

// Typical magnitudes of the variables, which scale them to order one for
// the SQP (its quasi-Newton start and its tolerances).
constexpr double kSpeedScale = 4.0;  // m/s
constexpr double kHeelScale = 0.3;   // rad
constexpr double kAngleScale = 0.5;  // rad
// A heel this small is zero heel (a heeled optimum on its bound ends at 0).
constexpr double kZeroHeelRad = 1e-6;

// How the moment equation is met (3.1): by a heel of zero or more, or
// upright, the boat's righting moment to spare taken up by a slack (when
// the crew cannot balance it at zero heel, e.g. a keel canted to windward
// in light air), the heel fixed at zero.
enum class Mode { kHeeled, kUpright };

// The variables of the problem: speed, heel (or the upright slack, as the
// heel that would balance to windward), the controls and, for the VMG
// objectives, the true wind angle, with their bounds and scales.
struct Layout {
  Mode mode = Mode::kHeeled;
  size_t controls = 0;
  bool angle = false;
  Eigen::VectorXd scale, lower, upper;  // physical units
  long n() const { return scale.size(); }
  long angle_index() const { return n() - 1; }
};

Layout MakeLayout(const BoatModel& model, const Request& request,
                  std::span<const ControlSpec> bounds, const OptimizerOptions& options, Mode mode) {
  Layout l;
  l.mode = mode;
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
  // The upright slack may have to take up many moment scales: a keel canted
  // to windward in a zephyr rights the boat with a moment far above the
  // sails' heeling moment (ForceScale follows the wind).
  l.lower(1) = mode == Mode::kHeeled ? std::max(request.heel_min_rad, 0.0) : 0.0;
  l.upper(1) = mode == Mode::kHeeled ? std::min(request.heel_max_rad, model.MaxHeel())
                                     : 1e4 * kUprightHeelScale;
  l.upper(1) = std::max(l.upper(1), l.lower(1));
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
    return {request_.wind.tws_ms,
            layout_.angle ? phys(layout_.angle_index()) : request_.wind.twa_rad};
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
      Residuals r = model_.Evaluate(wind, MotionAt(phys), ControlsAt(phys));
      auto& [at, residuals] = recent_[stored_++ % kRecent];
      at = x;  // no allocation once the slot has the size
      residuals = r;
      if (layout_.mode == Mode::kUpright)
        r.moment_nm += phys(1) / kUprightHeelScale * model_.MomentScale(wind);  // the slack
      (*c)(0) = r.drive_n / model_.ForceScale(wind);
      (*c)(1) = r.moment_nm / model_.MomentScale(wind);
      return std::isfinite((*c)(0)) && std::isfinite((*c)(1));
    };
    p.column = [this](const Eigen::VectorXd& x, long i, Eigen::VectorXd* dc) {
      if (i < 2 || i >= 2 + long(layout_.controls)) return false;
      const Eigen::VectorXd phys = x.cwiseProduct(layout_.scale);
      const Wind wind = WindAt(phys);
      Residuals d;
      if (!model_.ControlDerivative(wind, MotionAt(phys), ControlsAt(phys), size_t(i - 2), &d))
        return false;
      (*dc)(0) = d.drive_n / model_.ForceScale(wind) * layout_.scale(i);
      (*dc)(1) = d.moment_nm / model_.MomentScale(wind) * layout_.scale(i);
      return true;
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

  // The model's residuals (without the upright slack) at a point the SQP
  // evaluated: it ends at one, and the model is a function of its
  // arguments, so Finish need not evaluate it again.
  std::optional<Residuals> EvaluatedAt(const Eigen::VectorXd& x) const {
    for (size_t k = stored_; k-- > 0 && k + kRecent >= stored_;) {
      const auto& [at, r] = recent_[k % kRecent];
      // Bit for bit (0 and -0 are different arguments).
      if (at.size() == x.size() &&
          std::memcmp(at.data(), x.data(), sizeof(double) * size_t(x.size())) == 0)
        return r;
    }
    return std::nullopt;
  }

  Motion MotionAt(const Eigen::VectorXd& phys) const {
    return {phys(0), layout_.mode == Mode::kHeeled ? phys(1) : 0.0};
  }

 private:
  const BoatModel& model_;
  const Request& request_;
  const Layout& layout_;
  std::vector<double> controls_;
  // The last points evaluated (scaled) and their residuals, newest at
  // stored_ - 1: enough for the SQP's last point to be among them (after
  // it, the difference columns, a step, its backtracks and its second-order
  // correction).
  static constexpr size_t kRecent = 24;
  std::array<std::pair<Eigen::VectorXd, Residuals>, kRecent> recent_;
  size_t stored_ = 0;
};

// The optimum an SQP run reached, re-evaluated and classified.
// A balanced state the model says no boat sails in (BoatModel::Unsailable,
// a stalled keel) is no equilibrium: failed, with the reason.
void RejectUnsailable(const BoatModel& model, const Wind& wind, Optimum* o) {
  if (!o->ok()) return;
  o->unsailable = model.Unsailable(wind, o->equilibrium.motion, o->controls);
  if (o->unsailable.empty()) return;
  o->equilibrium.status = EquilibriumStatus::kFailed;
  o->optimal = false;
}

Optimum Finish(const BoatModel& model, const Request& request, const Layout& layout,
               const Problem& problem, const SqpResult& r, const OptimizerOptions& options) {
  Optimum o;
  o.evaluations = r.evaluations;
  const Eigen::VectorXd phys = r.x.cwiseProduct(layout.scale);
  o.controls.resize(layout.controls);
  for (size_t i = 0; i < layout.controls; ++i) o.controls[i] = phys(2 + long(i));
  o.twa_rad = layout.angle ? phys(layout.angle_index()) : request.wind.twa_rad;
  const Wind wind{request.wind.tws_ms, o.twa_rad};
  const bool upright = layout.mode == Mode::kUpright;
  const Motion motion{phys(0), upright ? 0.0 : phys(1)};
  o.upright = upright;
  Equilibrium& e = o.equilibrium;
  e.motion = motion;
  if (const std::optional<Residuals> known = problem.EvaluatedAt(r.x)) {
    e.residuals = *known;
  } else {
    ++o.evaluations;
    e.residuals = model.Evaluate(wind, e.motion, o.controls);
  }
  e.status = Classify(model, wind, e.motion, e.residuals, options.equilibrium);
  if (!e.ok() && r.status != SqpStatus::kInfeasible && !upright) {
    // Stopped short of the tolerance (stalled, or out of iterations), near
    // a neighbour's optimum: the equilibrium at these controls, which are
    // often worth more than a cold start's.
    const Equilibrium polished =
        SolveEquilibrium(model, wind, o.controls, motion, options.equilibrium);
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
  RejectUnsailable(model, wind, &o);
  o.warm = {r.x, r.hessian, r.multipliers};
  return o;
}

}  // namespace

bool OptimizerOptions::IsValid(std::string* why) const {
  std::string problem;
  if (!sqp.IsValid(&problem))
    problem = "sqp: " + problem;
  else if (!equilibrium.IsValid(&problem))
    problem = "equilibrium: " + problem;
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

// How definite an answer is: balanced, then a verdict (no drive,
// overpowered at full de-powering), then a failure.
int Rank(const Optimum& o) {
  if (o.ok()) return 2;
  const EquilibriumStatus s = o.equilibrium.status;
  return s == EquilibriumStatus::kNoDrive || s == EquilibriumStatus::kOverpowered ? 1 : 0;
}

// The better of two answers: the more definite, then by objective.
const Optimum& Better(const Request& request, const Optimum& a, const Optimum& b) {
  if (Rank(a) != Rank(b)) return Rank(a) > Rank(b) ? a : b;
  if (a.optimal != b.optimal && std::fabs(ObjectiveOf(request, a) - ObjectiveOf(request, b)) <
                                    1e-6 * std::fabs(ObjectiveOf(request, a))) {
    return a.optimal ? a : b;
  }
  return ObjectiveOf(request, a) >= ObjectiveOf(request, b) ? a : b;
}

// Infeasible at zero heel with righting moment to spare: the boat is upright.
bool LooksUpright(const SqpResult& r) {
  return r.status == SqpStatus::kInfeasible && r.x.size() > 1 && r.x(1) <= 1e-6 &&
         r.c.size() == 2 && r.c(1) < 0;
}

// How near a breakpoint (a fraction of the control's range) a solution of
// the whole range counts as ended at it, the kink perhaps having stopped
// the SQP: a stall a few thousandths of the range short of it is common.
constexpr double kBreakpointWindow = 0.02;

// Whether breakpoint bp lies strictly inside c's bounds (a side narrowed to
// it has it on a bound).
bool Interior(const ControlSpec& c, double bp) { return bp > c.lower && bp < c.upper; }

// Whether bp is interior and x within `window` (a fraction of the control's
// range) of it.
bool NearBreakpoint(const ControlSpec& c, double bp, double x, double window) {
  return Interior(c, bp) && std::fabs(x - bp) <= window * (c.upper - c.lower);
}

// A control within this fraction of its range of a value sits on it.
constexpr double kOnValueWindow = 1e-3;

// The control of `o` that sits on a breakpoint of `bounds` (within a
// thousandth of its range), or -1; its breakpoint in *at.
long AtBreakpoint(const Optimum& o, std::span<const ControlSpec> bounds, double* at) {
  for (size_t i = 0; i < bounds.size() && i < o.controls.size(); ++i) {
    const ControlSpec& c = bounds[i];
    for (double bp : c.breakpoints) {
      if (NearBreakpoint(c, bp, o.controls[i], kOnValueWindow)) {
        *at = bp;
        return long(i);
      }
    }
  }
  return -1;
}

// Whether `side` narrows `bounds` to one side of one of their breakpoints.
bool IsSideOf(std::span<const ControlSpec> side, std::span<const ControlSpec> bounds) {
  if (side.size() != bounds.size()) return false;
  int narrowed = 0;
  for (size_t i = 0; i < bounds.size(); ++i) {
    const ControlSpec& s = side[i];
    const ControlSpec& b = bounds[i];
    if (s.lower == b.lower && s.upper == b.upper) continue;
    const bool at_bp = std::find(b.breakpoints.begin(), b.breakpoints.end(),
                                 s.lower == b.lower ? s.upper : s.lower) != b.breakpoints.end();
    if (!at_bp || (s.lower != b.lower && s.upper != b.upper)) return false;
    ++narrowed;
  }
  return narrowed == 1;
}

// The equilibria of the cold starts of one Optimize call. The side of a
// breakpoint solved first, the whole range after it, and the other mode
// (OptimizeModes) start cold from the same controls and guess where the
// side's bounds leave the controls' starts as they are (the mode does not
// enter the equilibrium), and SolveEquilibrium is a function of its
// arguments: each is solved once (on ck15, one no-drive verdict in eight
// solved its cold starts twice).
class ColdStarts {
 public:
  // The equilibrium at these controls from this guess; what it cost now
  // added to *spent.
  Equilibrium Solve(const BoatModel& model, const Wind& wind, const std::vector<double>& controls,
                    const Motion& guess, const EquilibriumOptions& options, int* spent) {
    for (const Entry& e : solved_) {
      if (SameBits(e.twa_rad, wind.twa_rad) && SameBits(e.guess.speed_ms, guess.speed_ms) &&
          SameBits(e.guess.heel_rad, guess.heel_rad) && e.controls.size() == controls.size() &&
          std::equal(controls.begin(), controls.end(), e.controls.begin(), SameBits)) {
        return e.equilibrium;
      }
    }
    const Equilibrium e = SolveEquilibrium(model, wind, controls, guess, options);
    *spent += e.evaluations;
    solved_.push_back({wind.twa_rad, controls, guess, e});
    return e;
  }

 private:
  struct Entry {
    double twa_rad;
    std::vector<double> controls;
    Motion guess;
    Equilibrium equilibrium;
  };
  std::vector<Entry> solved_;
};

// cold: from the controls' starts where the start does not converge (else
// the start's answer, whatever it is); their equilibria from cold_starts.
Optimum OptimizeOnce(const BoatModel& model, const Request& request,
                     std::span<const ControlSpec> bounds, const Optimum* start,
                     const OptimizerOptions& options, Mode mode, bool* upright_hint,
                     ColdStarts* cold_starts, bool cold = true);

// The neighbour was solved on one side of a breakpoint: that side first, a
// smooth problem. Its optimum inside the side is the answer; on the
// breakpoint, the other side is solved from it too and the better taken.
// Empty where the side did not converge (the whole problem is solved then),
// what the attempt cost added to *spent and *runs.
std::optional<Optimum> OptimizeSideFirst(const BoatModel& model, const Request& request,
                                         std::span<const ControlSpec> bounds, const Optimum& start,
                                         const OptimizerOptions& options, Mode mode,
                                         bool* upright_hint, ColdStarts* cold_starts, int* spent,
                                         int* runs) {
  Optimum from = start;
  from.side.clear();
  Optimum o =
      OptimizeOnce(model, request, start.side, &from, options, mode, upright_hint, cold_starts);
  o.side = start.side;
  if (!o.optimal) {
    *spent += o.evaluations;
    *runs += o.sqp_runs;
    return std::nullopt;
  }
  double bp = 0;
  const long i = AtBreakpoint(o, bounds, &bp);
  if (i < 0) return o;
  std::vector<ControlSpec> other(bounds.begin(), bounds.end());
  (start.side[size_t(i)].upper == bp ? other[size_t(i)].lower : other[size_t(i)].upper) = bp;
  Optimum across = o;
  across.side.clear();
  across.warm.hessian.resize(0, 0);  // the variable's scale changes
  bool hint = false;
  Optimum p = OptimizeOnce(model, request, other, &across, options, mode, &hint, cold_starts);
  p.side = other;
  Optimum out = Better(request, o, p);
  out.evaluations = o.evaluations + p.evaluations;
  out.sqp_runs = o.sqp_runs + p.sqp_runs;
  return out;
}

Optimum OptimizeOnce(const BoatModel& model, const Request& request,
                     std::span<const ControlSpec> bounds, const Optimum* start,
                     const OptimizerOptions& options, Mode mode, bool* upright_hint,
                     ColdStarts* cold_starts, bool cold) {
  // What the answer cost in all (a side tried first included).
  int spent = 0;
  int runs = 0;
  if (start && start->ok() && (start->upright == (mode == Mode::kUpright)) &&
      IsSideOf(start->side, bounds)) {
    if (std::optional<Optimum> o = OptimizeSideFirst(model, request, bounds, *start, options, mode,
                                                     upright_hint, cold_starts, &spent, &runs)) {
      return *o;
    }
  }
  const Layout layout = MakeLayout(model, request, bounds, options, mode);
  Problem problem(model, request, layout);
  const SqpProblem sqp = problem.Sqp();
  const long n = layout.n();
  auto scaled = [&](double speed, double heel, std::span<const double> controls, double twa) {
    Eigen::VectorXd phys(n);
    phys(0) = speed;
    phys(1) = heel;
    for (size_t i = 0; i < layout.controls; ++i) phys(2 + long(i)) = controls[i];
    if (layout.angle) phys(layout.angle_index()) = twa;
    return Eigen::VectorXd(
        phys.cwiseMax(layout.lower).cwiseMin(layout.upper).cwiseQuotient(layout.scale));
  };
  const double twa0 =
      layout.angle ? std::clamp(request.wind.twa_rad, request.twa_min_rad, request.twa_max_rad)
                   : request.wind.twa_rad;
  std::optional<Optimum> best;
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
    if (warm.hessian.rows() != n || start->upright != (mode == Mode::kUpright))
      warm = {warm.x, {}, {}};
    const SqpResult r = SolveSqp(sqp, warm, options.sqp);
    if (mode == Mode::kHeeled && LooksUpright(r)) {
      // No cold start: the upright problem is the one to solve.
      *upright_hint = true;
      Optimum o = Finish(model, request, layout, problem, r, options);
      o.evaluations += spent;
      o.sqp_runs = runs + 1;
      return o;
    }
    consider(Finish(model, request, layout, problem, r, options));
  }
  if (!best || (!best->optimal && cold)) {
    // Cold start: the equilibrium at the controls' starts (full power), on
    // the stable branch; overpowered there, at trims towards full
    // de-powering.
    const Motion guess = start && start->ok() ? start->equilibrium.motion : Motion{1.0, 0.1};
    bool depowerable = false;
    for (const ControlSpec& c : bounds)
      depowerable |= !std::isnan(c.depowered) && c.depowered != c.start;
    std::optional<Optimum> first;
    for (double t : {0.0, 0.5, 1.0}) {
      if (t > 0 && !depowerable) break;
      std::vector<double> controls(layout.controls);
      for (size_t i = 0; i < layout.controls; ++i) {
        const ControlSpec& c = bounds[i];
        const double target = std::isnan(c.depowered) ? c.start : c.depowered;
        controls[i] = std::clamp(c.start + t * (target - c.start), c.lower, c.upper);
      }
      const Equilibrium e = cold_starts->Solve(model, {request.wind.tws_ms, twa0}, controls, guess,
                                               options.equilibrium, &spent);
      if (!first) {
        first = Optimum();
        first->equilibrium = e;
        first->controls = controls;
        first->twa_rad = twa0;
      }
      if (e.status == EquilibriumStatus::kUpright && mode == Mode::kHeeled) *upright_hint = true;
      if (e.ok() || (t == 0 && e.status == EquilibriumStatus::kOverpowered && !depowerable)) {
        // From a balanced start, or, with nothing to de-power, from the
        // overpowered state itself (the SQP's restoration takes it on).
        const double heel = mode == Mode::kUpright ? 0.0 : e.motion.heel_rad;
        const SqpStart from_rest{scaled(e.motion.speed_ms, heel, controls, twa0), {}, {}};
        const SqpResult r = SolveSqp(sqp, from_rest, options.sqp);
        consider(Finish(model, request, layout, problem, r, options));
        if (mode == Mode::kHeeled && LooksUpright(r)) {
          // Righting moment to spare at zero heel, whatever the crew does:
          // the upright problem is the one to solve, and de-powering would
          // only add to the surplus.
          *upright_hint = true;
          break;
        }
        if (best->ok()) break;
      }
    }
    // Nowhere balanced: the full-power state says why (no drive ends the
    // configuration's range).
    if (!best || !best->ok()) {
      best = first;
      RejectUnsailable(model, {request.wind.tws_ms, twa0}, &*best);
    }
  }
  // Ended at a control's breakpoint, where the forces kink: the optimum of
  // each side, each a smooth problem, and the better of them. Also where
  // the SQP claims convergence there: a step across the kink teaches the
  // quasi-Newton Hessian a curvature the forces do not have, its steps
  // shrink and the predicted gain falls below the tolerance a few
  // thousandths of RED past the breakpoint, short of an optimum inside
  // the side by up to 3e-4 of the speed (cb11 at 24 kt, 36 degrees). The
  // breakpoint of a side solved alone is on its bound and is not tried
  // again.
  if (best->ok()) {
    for (size_t i = 0; i < layout.controls; ++i) {
      const ControlSpec& c = bounds[i];
      for (double bp : c.breakpoints) {
        if (!NearBreakpoint(c, bp, best->controls[i], kBreakpointWindow)) continue;
        const Optimum here = *best;
        for (int side = 0; side < 2; ++side) {
          std::vector<ControlSpec> narrow(bounds.begin(), bounds.end());
          (side == 0 ? narrow[i].upper : narrow[i].lower) = bp;
          Optimum from = here;
          from.warm.hessian.resize(0, 0);  // the variable's scale changes
          from.side.clear();
          bool hint = false;
          Optimum o =
              OptimizeOnce(model, request, narrow, &from, options, mode, &hint, cold_starts);
          o.side = narrow;
          consider(o);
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

namespace {

// A heeled optimum at zero heel with the crew at its leeward end: the boat
// would heel to windward (dss10 downwind, its foil's lift righting it), and
// the heeled problem, whose moments must balance at a heel of zero or more,
// can give the foil no more lift; the upright problem, with righting moment
// to spare, can (dss10 at 22 kt, 134 deg: 9.34 m/s at the foil's largest
// CL, against 8.90 with the CL cut to 0.80 to keep the balance).
bool HeldUpright(std::span<const ControlSpec> bounds, const Optimum& o) {
  if (o.upright || !o.ok() || !(o.equilibrium.motion.heel_rad <= kZeroHeelRad)) return false;
  for (size_t i = 0; i < bounds.size() && i < o.controls.size(); ++i) {
    const ControlSpec& c = bounds[i];
    if (c.leeward_at_lower && o.controls[i] <= c.lower + kOnValueWindow * (c.upper - c.lower))
      return true;
  }
  return false;
}

// Optimize in the mode of the neighbour, then the other where that one
// did not settle it.
Optimum OptimizeModes(const BoatModel& model, const Request& request,
                      std::span<const ControlSpec> bounds, const Optimum* start,
                      const OptimizerOptions& options, ColdStarts* cold_starts) {
  // A neighbour sailed upright starts upright; an upright answer whose slack
  // vanished, a heeled one that met no moment balance at zero heel, or one
  // held there by the crew to leeward (HeldUpright), is tried the other way
  // too.
  const Mode first = start && start->ok() && start->upright ? Mode::kUpright : Mode::kHeeled;
  bool hint = false;
  Optimum o = OptimizeOnce(model, request, bounds, start, options, first, &hint, cold_starts);
  const bool slack_left = o.upright && o.warm.x.size() > 1 && o.warm.x(1) > 1e-9;
  const bool held = HeldUpright(bounds, o);
  if (o.optimal && (first == Mode::kHeeled || slack_left) && !held) return o;
  if (first == Mode::kHeeled && !hint && o.ok() && !held) return o;
  // A verdict of the cold start's equilibrium (which searches every heel
  // from upright to MaxHeel) holds for the upright problem too.
  const EquilibriumStatus s = o.equilibrium.status;
  if (first == Mode::kHeeled && !hint &&
      (s == EquilibriumStatus::kNoDrive || s == EquilibriumStatus::kOverpowered)) {
    return o;
  }
  const Mode other = first == Mode::kHeeled ? Mode::kUpright : Mode::kHeeled;
  bool unused = false;
  const Optimum p =
      OptimizeOnce(model, request, bounds, start, options, other, &unused, cold_starts);
  // Met no moment balance heeled: the upright problem's answer is the one.
  // A heeled answer that did balance is a sailing state too, and the hint
  // (an upright equilibrium at the controls' starts, the crew to windward)
  // says nothing against it: the crew to leeward may balance the boat
  // heeled, faster than upright (a spinnaker run heeled by a few degrees).
  // The better of the two is taken then, so that the answer does not depend
  // on whether the heeled run happened to fall back on a cold start.
  Optimum out = hint && other == Mode::kUpright && p.ok() && !o.ok() ? p : Better(request, o, p);
  out.evaluations = o.evaluations + p.evaluations;
  out.sqp_runs = o.sqp_runs + p.sqp_runs;
  return out;
}

// Of a neighbour whose other side was this much slower (a fraction of its
// objective), the other side is not solved again: the optima of both sides
// change smoothly with the angle and the wind, as the runs' speeds do
// (PolarOptions::run_margin). The point after is checked again, so a side
// closing in is seen within two points.
constexpr double kOtherSideMargin = 0.02;

// OptimizerOptions::every_side: the optimum of the side of each breakpoint
// that `o` does not lie on (nor near), from `o` with the control moved
// onto the breakpoint, and the better of the two.
Optimum OtherSides(const BoatModel& model, const Request& request,
                   std::span<const ControlSpec> bounds, const Optimum* start, Optimum o,
                   const OptimizerOptions& options, ColdStarts* cold_starts) {
  if (start && start->other_side_deficit > kOtherSideMargin) {
    o.other_side_deficit = 0;
    return o;
  }
  for (size_t i = 0; i < bounds.size() && i < o.controls.size(); ++i) {
    const ControlSpec& c = bounds[i];
    for (double bp : c.breakpoints) {
      // Inside the bounds, and o not already at it (that case is solved on
      // both sides by OptimizeOnce).
      if (!Interior(c, bp) || NearBreakpoint(c, bp, o.controls[i], kBreakpointWindow)) continue;
      std::vector<ControlSpec> other(bounds.begin(), bounds.end());
      (o.controls[i] > bp ? other[i].upper : other[i].lower) = bp;
      Optimum from = o;
      from.side.clear();
      from.warm.hessian.resize(0, 0);  // the variable's scale changes
      from.controls[i] = bp;
      // From o only, in its mode, no cold start where that does not
      // converge (it costs ten times as much; on the sample fleet it moved
      // no point by 1e-5).
      bool hint = false;
      Optimum p =
          OptimizeOnce(model, request, other, &from, options,
                       o.upright ? Mode::kUpright : Mode::kHeeled, &hint, cold_starts, false);
      p.side = other;
      const int evaluations = o.evaluations + p.evaluations;
      const int runs = o.sqp_runs + p.sqp_runs;
      const double deficit = p.ok() ? 1 - ObjectiveOf(request, p) / ObjectiveOf(request, o) : 1.0;
      o = Better(request, o, p);
      o.other_side_deficit = std::max(o.other_side_deficit, deficit);
      o.evaluations = evaluations;
      o.sqp_runs = runs;
    }
  }
  return o;
}

// How far from an optimum's heel a kink of the forces in heel is looked
// for (BoatModel::HeelKinks). rc12's Code 0 at 16 kt and 90-96 degrees has
// an optimum on each side of the heel where its keel root meets the wave's
// trough (about 24 degrees), 0.5 to 1.5 degrees from it, the faster one
// changing sides at 93 degrees. Over the sample fleet's polars, every
// optimum beaten by the one across a kink lay within 1.5 degrees of the
// kink (of 1,347 solves across a kink within 3 degrees, 152 won).
constexpr double kHeelKinkWindowRad = orc::units::Radians(2);

// The optimum across each kink of the forces in heel near o's heel, from o
// with the heel moved onto the kink, and the better of the two: a kink
// where the drag's growth with heel slows holds an optimum on either side,
// and a march along the angles stays on whichever it started on.
Optimum OtherHeelSides(const BoatModel& model, const Request& request,
                       std::span<const ControlSpec> bounds, Optimum o,
                       const OptimizerOptions& options, ColdStarts* cold_starts) {
  if (!o.ok() || o.upright) return o;
  const double heel = o.equilibrium.motion.heel_rad;
  const Wind wind{request.wind.tws_ms, o.twa_rad};
  const std::vector<double> kinks = model.HeelKinks(
      wind, o.equilibrium.motion, o.controls, heel - kHeelKinkWindowRad, heel + kHeelKinkWindowRad);
  for (double kink : kinks) {
    Request side = request;
    (kink > heel ? side.heel_min_rad : side.heel_max_rad) = kink;
    Optimum from = o;
    from.side.clear();
    from.equilibrium.motion.heel_rad = kink;  // the scales stay: the Hessian holds
    bool hint = false;
    const Optimum p =
        OptimizeOnce(model, side, bounds, &from, options, Mode::kHeeled, &hint, cold_starts, false);
    const int evaluations = o.evaluations + p.evaluations;
    const int runs = o.sqp_runs + p.sqp_runs;
    o = Better(request, o, p);
    o.evaluations = evaluations;
    o.sqp_runs = runs;
  }
  return o;
}

}  // namespace

Optimum Optimize(const BoatModel& model, const Request& request,
                 std::span<const ControlSpec> bounds, const Optimum* start,
                 const OptimizerOptions& options) {
  ColdStarts cold_starts;
  Optimum o = OptimizeModes(model, request, bounds, start, options, &cold_starts);
  if (options.every_side && o.ok()) {
    o.other_side_deficit = 0;
    o = OtherSides(model, request, bounds, start, std::move(o), options, &cold_starts);
  }
  return OtherHeelSides(model, request, bounds, std::move(o), options, &cold_starts);
}

Optimum MaximizeSpeed(const BoatModel& model, const Wind& wind, std::span<const ControlSpec> bounds,
                      const Optimum* start, const OptimizerOptions& options) {
  return Optimize(model, {wind, Objective::kSpeed, 0, 0}, bounds, start, options);
}

Optimum MaximizeSpeed(const BoatModel& model, const Wind& wind, const Optimum* start,
                      const OptimizerOptions& options) {
  return MaximizeSpeed(model, wind, model.Controls(), start, options);
}

}  // namespace orc::solver
