#include "lib/solver/equilibrium.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "lib/core/solve1d.h"

namespace orc::solver {
namespace {

// Speeds tried from MaxSpeed down when bracketing the sailing speed.
constexpr double kScanFactor = 0.8;
// Scans need only the sign of the drive at the balancing heel, so their
// heels are found to this tolerance (rad); roots to full precision.
constexpr double kScanHeelTolerance = 1e-6;

struct EquilibriumProblem {
  const BoatModel& model;
  const Wind& wind;
  std::span<const double> controls;
  const EquilibriumOptions& options;
  int evaluations = 0;

  // The last states evaluated, newest last: Brent's method may answer with a
  // point it evaluated a few steps before the last (HeelFor evaluates the
  // root again), and the state a search ends at is evaluated again to
  // classify it. The model is a function of its arguments, so those are
  // looked up, bit for bit, instead.
  static constexpr size_t kRecent = 16;
  struct Evaluated {
    double speed, heel;
    Residuals residuals;
  };
  std::array<Evaluated, kRecent> recent{};
  size_t stored = 0;  // evaluations stored in all; recent[i % kRecent]

  Residuals At(double speed, double heel) {
    for (size_t k = stored; k-- > 0 && k + kRecent >= stored;) {
      const Evaluated& e = recent[k % kRecent];
      if (SameBits(e.speed, speed) && SameBits(e.heel, heel)) return e.residuals;
    }
    ++evaluations;
    const Residuals r = ExtendedResiduals(model, wind, {speed, heel}, controls);
    recent[stored++ % kRecent] = {speed, heel, r};
    return r;
  }
  double Fs() const { return model.ForceScale(wind); }
  double Ms() const { return model.MomentScale(wind); }
};

bool Finite(const Residuals& r) { return std::isfinite(r.drive_n) && std::isfinite(r.moment_nm); }

// Newton's method on (speed, heel) with a forward-difference Jacobian and
// backtracking on the scaled residual norm. True when it ends balanced on
// the stable branch (drive falling with speed).
bool Newton(EquilibriumProblem& p, const Motion& guess, Motion* out) {
  const double max_heel = p.model.MaxHeel();
  const double min_heel = -kUprightHeelScale;
  double v = std::clamp(guess.speed_ms, p.options.min_speed_ms, p.model.MaxSpeed());
  double h = std::clamp(guess.heel_rad, min_heel, max_heel);
  Residuals r = p.At(v, h);
  auto norm = [&](const Residuals& q) {
    return std::hypot(q.drive_n / p.Fs(), q.moment_nm / p.Ms());
  };
  for (int it = 0; it <= p.options.max_newton_iterations && Finite(r); ++it) {
    const double dv = 1e-7 * std::max(v, 1.0), dh = 1e-7;
    const Residuals rv = p.At(v + dv, h);
    const double h2 = h + dh <= max_heel ? h + dh : h - dh;
    const Residuals rh = p.At(v, h2);
    const double a = (rv.drive_n - r.drive_n) / dv, b = (rh.drive_n - r.drive_n) / (h2 - h);
    const double c = (rv.moment_nm - r.moment_nm) / dv, d = (rh.moment_nm - r.moment_nm) / (h2 - h);
    if (std::fabs(r.drive_n) <= p.options.force_tolerance * p.Fs() &&
        std::fabs(r.moment_nm) <= p.options.moment_tolerance * p.Ms()) {
      *out = {v, h};
      return a < 0;
    }
    if (it == p.options.max_newton_iterations) break;
    const double det = a * d - b * c;
    if (!std::isfinite(det) || det == 0) return false;
    const double step_v = -(d * r.drive_n - b * r.moment_nm) / det;
    const double step_h = -(-c * r.drive_n + a * r.moment_nm) / det;
    const double n0 = norm(r);
    bool improved = false;
    for (double lambda = 1.0; lambda > 1e-3; lambda *= 0.5) {
      const double nv = std::clamp(v + lambda * step_v, p.options.min_speed_ms, p.model.MaxSpeed());
      const double nh = std::clamp(h + lambda * step_h, min_heel, max_heel);
      const Residuals nr = p.At(nv, nh);
      if (Finite(nr) && norm(nr) < n0) {
        v = nv;
        h = nh;
        r = nr;
        improved = true;
        break;
      }
    }
    if (!improved) return false;
  }
  return false;
}

// The heel that balances the moments at a speed: zero when upright, MaxHeel
// when overpowered.
struct AtSpeed {
  double heel = 0;
  Residuals residuals;
};

AtSpeed HeelFor(EquilibriumProblem& p, double speed, double tolerance = 1e-12) {
  const Residuals upright = p.At(speed, 0.0);
  if (!(upright.moment_nm > 0)) return {0.0, upright};
  const double max_heel = p.model.MaxHeel();
  const Residuals over = p.At(speed, max_heel);
  if (!(over.moment_nm < 0)) return {max_heel, over};
  AtSpeed last;
  auto moment = [&](double heel) {
    last = {heel, p.At(speed, heel)};
    return last.residuals.moment_nm;
  };
  const Root1D root = FindRoot(moment, 0.0, upright.moment_nm, max_heel, over.moment_nm, tolerance);
  if (last.heel != root.x) last = {root.x, p.At(speed, root.x)};
  return last;
}

// The drive at the balancing heel as a function of speed, for Brent's
// method, keeping the balancing heels it found: Brent's answer is a speed it
// tried, often not the last one, whose heel need not be found again.
class SpeedRoot {
 public:
  explicit SpeedRoot(EquilibriumProblem& p) : p_(p) {}
  double operator()(double speed) {
    tried_.push_back({speed, HeelFor(p_, speed)});
    return tried_.back().second.residuals.drive_n;
  }
  // The balancing heel at the root: the last speed tried where its drive is
  // the root's (Brent's last evaluation usually is the root), else the
  // root's speed where it was tried, else found afresh (an end of the
  // bracket, known only to the scan's tolerance).
  AtSpeed HeelAt(const Root1D& root) {
    const AtSpeed last = tried_.empty() ? AtSpeed() : tried_.back().second;
    if (last.residuals.drive_n == root.f) return last;
    for (auto it = tried_.rbegin(); it != tried_.rend(); ++it) {
      if (SameBits(it->first, root.x)) return it->second;
    }
    return HeelFor(p_, root.x);
  }

 private:
  EquilibriumProblem& p_;
  std::vector<std::pair<double, AtSpeed>> tried_;
};

// The largest speed at which the drive (at the balancing heel) vanishes,
// bracketed by stepping down from MaxSpeed.
Motion Bracketed(EquilibriumProblem& p) {
  double hi = p.model.MaxSpeed();
  AtSpeed at_hi = HeelFor(p, hi, kScanHeelTolerance);
  if (!(at_hi.residuals.drive_n < 0)) return {hi, at_hi.heel};  // faster than MaxSpeed
  double lo = hi;
  AtSpeed at_lo = at_hi;
  while (lo > p.options.min_speed_ms) {
    lo = std::max(lo * kScanFactor, p.options.min_speed_ms);
    at_lo = HeelFor(p, lo, kScanHeelTolerance);
    if (at_lo.residuals.drive_n > 0) break;
    hi = lo;
    at_hi = at_lo;
  }
  if (!(at_lo.residuals.drive_n > 0)) return {lo, at_lo.heel};  // no drive at any speed
  SpeedRoot drive(p);
  const Root1D root = FindRoot([&](double v) { return drive(v); }, lo, at_lo.residuals.drive_n, hi,
                               at_hi.residuals.drive_n, 1e-12 * hi);
  return {root.x, drive.HeelAt(root).heel};
}

// Where drag dips with speed (the RR blending zone of 6.3.2 may), thrust
// meets drag more than once close together, and a root found by Newton or
// inside a bracket need not be the largest. Probes the drive at the
// balancing heel every 2 % up to 10 % above the root; where it drives
// again, the root beyond (and again from there) is the sailing speed.
Motion LargestNearby(EquilibriumProblem& p, Motion m) {
  constexpr double kProbeStep = 0.02, kProbeReach = 0.1;
  const double top = std::min(p.model.MaxSpeed(), (1 + kProbeReach) * m.speed_ms);
  double v = m.speed_ms;
  for (int guard = 0; guard < 100; ++guard) {
    double driving = 0;
    AtSpeed at_driving;
    for (double s = v * (1 + kProbeStep); s <= top; s += kProbeStep * v) {
      const AtSpeed a = HeelFor(p, s, kScanHeelTolerance);
      if (a.residuals.drive_n > 0) {
        driving = s;
        at_driving = a;
        break;
      }
    }
    if (!(driving > 0)) return m;
    // Drive again at `driving`: the next speed where it stops, by doubling
    // the step, then Brent's method.
    double hi = driving, step = kProbeStep * v;
    AtSpeed at_hi = at_driving;
    while (at_hi.residuals.drive_n > 0 && hi < p.model.MaxSpeed()) {
      hi = std::min(hi + step, p.model.MaxSpeed());
      step *= 2;
      at_hi = HeelFor(p, hi, kScanHeelTolerance);
    }
    if (at_hi.residuals.drive_n > 0) return {hi, at_hi.heel};  // faster than MaxSpeed
    SpeedRoot drive(p);
    const Root1D root =
        FindRoot([&](double speed) { return drive(speed); }, driving, at_driving.residuals.drive_n,
                 hi, at_hi.residuals.drive_n, 1e-12 * hi);
    m = {root.x, drive.HeelAt(root).heel};
    v = root.x;
  }
  return m;
}

}  // namespace

Residuals ExtendedResiduals(const BoatModel& model, const Wind& wind, const Motion& motion,
                            std::span<const double> controls) {
  if (motion.heel_rad >= 0) return model.Evaluate(wind, motion, controls);
  Residuals r = model.Evaluate(wind, {motion.speed_ms, 0.0}, controls);
  const double x = motion.heel_rad / kUprightHeelScale;
  r.moment_nm -= x * model.MomentScale(wind);
  r.drive_n += x * model.ForceScale(wind);
  return r;
}

double UprightSpeed(const BoatModel& model, const Wind& wind, std::span<const double> controls,
                    double speed, const EquilibriumOptions& options, int* evaluations) {
  auto drive = [&](double v) {
    ++*evaluations;
    return model.Evaluate(wind, {v, 0.0}, controls).drive_n;
  };
  // Bracket from the given speed outward, then Brent's method.
  double lo = std::max(speed, options.min_speed_ms), hi = lo;
  double flo = drive(lo), fhi = flo;
  if (!std::isfinite(flo)) return speed;
  for (int k = 0; k < 60 && (flo > 0) == (fhi > 0); ++k) {
    if (flo > 0) {
      lo = hi;
      flo = fhi;
      hi = std::min(hi * 1.05 + 1e-3, model.MaxSpeed());
      fhi = drive(hi);
      if (hi >= model.MaxSpeed()) break;
    } else {
      hi = lo;
      fhi = flo;
      lo = std::max(lo / 1.05, options.min_speed_ms);
      flo = drive(lo);
      if (lo <= options.min_speed_ms) break;
    }
    if (!std::isfinite(flo) || !std::isfinite(fhi)) return speed;
  }
  if ((flo > 0) == (fhi > 0)) return flo > 0 ? hi : lo;
  const Root1D root = FindRoot(drive, lo, flo, hi, fhi, 1e-12 * hi);
  return root.x;
}

bool EquilibriumOptions::IsValid(std::string* why) const {
  std::string problem;
  if (!(force_tolerance > 0 && moment_tolerance > 0))
    problem = "tolerances must be > 0";
  else if (max_newton_iterations < 0)
    problem = "max_newton_iterations must be >= 0";
  else if (!(min_speed_ms > 0))
    problem = "min_speed_ms must be > 0";
  if (why) *why = problem;
  return problem.empty();
}

const char* StatusName(EquilibriumStatus status) {
  switch (status) {
    case EquilibriumStatus::kBalanced: return "balanced";
    case EquilibriumStatus::kUpright: return "upright";
    case EquilibriumStatus::kOverpowered: return "overpowered";
    case EquilibriumStatus::kNoDrive: return "no drive";
    case EquilibriumStatus::kFailed: return "failed";
  }
  return "?";
}

EquilibriumStatus Classify(const BoatModel& model, const Wind& wind, const Motion& motion,
                           const Residuals& r, const EquilibriumOptions& options) {
  if (!Finite(r)) return EquilibriumStatus::kFailed;
  const double ftol = options.force_tolerance * model.ForceScale(wind);
  const double mtol = options.moment_tolerance * model.MomentScale(wind);
  if (std::fabs(r.drive_n) <= ftol) {
    if (std::fabs(r.moment_nm) <= mtol) return EquilibriumStatus::kBalanced;
    if (motion.heel_rad == 0 && r.moment_nm < 0) return EquilibriumStatus::kUpright;
  }
  if (motion.heel_rad >= model.MaxHeel() && r.moment_nm > mtol)
    return EquilibriumStatus::kOverpowered;
  if (motion.speed_ms <= options.min_speed_ms && r.drive_n < 0) return EquilibriumStatus::kNoDrive;
  return EquilibriumStatus::kFailed;
}

Equilibrium SolveEquilibrium(const BoatModel& model, const Wind& wind,
                             std::span<const double> controls, const Motion& guess,
                             const EquilibriumOptions& options) {
  EquilibriumProblem p{model, wind, controls, options};
  Motion m;
  if (!Newton(p, guess, &m)) {
    m = Bracketed(p);
    // No drive at any speed of the scan: nothing for Newton to polish.
    Motion polished;
    if (m.speed_ms > options.min_speed_ms && Newton(p, m, &polished)) m = polished;
  }
  if (m.heel_rad >= 0 && m.speed_ms > options.min_speed_ms) {
    const Motion larger = LargestNearby(p, m);
    if (larger.speed_ms > m.speed_ms) {
      Motion polished;
      m = Newton(p, larger, &polished) && polished.speed_ms >= larger.speed_ms * (1 - 1e-6)
              ? polished
              : larger;
    }
  }
  Equilibrium e;
  if (m.heel_rad < 0)
    m = {UprightSpeed(model, wind, controls, m.speed_ms, options, &p.evaluations), 0.0};
  e.motion = {m.speed_ms, std::max(m.heel_rad, 0.0)};
  e.residuals = p.At(e.motion.speed_ms, e.motion.heel_rad);  // the model's own at a heel >= 0
  e.status = Classify(model, wind, e.motion, e.residuals, options);
  e.evaluations = p.evaluations;
  return e;
}

}  // namespace orc::solver
