#include "lib/lpp/flotation.h"

#include <algorithm>
#include <cmath>

namespace orc::lpp {
namespace {

using hull::Point2;
using hull::Point3;
using hull::Waterplane;

constexpr double kVolumeTolerance = 1e-10;  // relative
constexpr double kTrimTolerance = 1e-7;     // m
constexpr int kMaxIterations = 60;
// Below this relative volume error a free-trim solve leaves the sinkage to
// the coupled Newton.
constexpr double kCoupledVolume = 1e-3;

}  // namespace

HullModel::HullModel(hull::HullGeometry geometry, int mesh_samples)
    : geometry_(std::move(geometry)), sums_(geometry_) {
  for (int b = 0; b < bodies(); ++b) meshes_.emplace_back(geometry_, b, mesh_samples);
  for (const hull::SectionStation& st : geometry_.stations) {
    StationBox box{st.x, 1e300, -1e300, 1e300, -1e300};
    for (const hull::Piece& piece : st.pieces) {
      for (const hull::Point2& p : piece.contour) {
        box = {st.x, std::min(box.y_low, p.y), std::max(box.y_high, p.y), std::min(box.z_low, p.z),
               std::max(box.z_high, p.z)};
      }
    }
    if (box.y_low <= box.y_high) boxes_.push_back(box);
  }
}

void HullModel::HeightRange(double heel, double slope, double* low, double* high) const {
  const double s = std::sin(heel), c = std::cos(heel);
  *low = 1e300;
  *high = -1e300;
  for (const StationBox& b : boxes_) {
    const double z1 = c * b.z_low, z2 = c * b.z_high, y1 = -s * b.y_low, y2 = -s * b.y_high;
    *low = std::min(*low, std::min(z1, z2) + std::min(y1, y2) - slope * b.x);
    *high = std::max(*high, std::max(z1, z2) + std::max(y1, y2) - slope * b.x);
  }
}

Flotation Float(const HullModel& model, const Waterplane& plane,
                const hull::ImmersionOptions& canoe_options) {
  Flotation f;
  f.plane = plane;
  f.canoe = hull::ImmerseBody(model.geometry(), 0, plane, canoe_options, model.sums());
  hull::Immersion all = f.canoe;
  f.waterplane_area = f.canoe.waterplane_area;
  f.waterplane_x = f.canoe.waterplane_x;
  f.waterplane_xx = f.canoe.waterplane_xx;
  for (int b = 1; b < model.bodies(); ++b) {
    f.appendages.push_back(hull::ImmerseBody(model.geometry(), b, plane, {}, model.sums()));
    const hull::Immersion& a = f.appendages.back();
    all.AddVolume(a);
    f.waterplane_area += a.waterplane_area;
    f.waterplane_x += a.waterplane_x;
    f.waterplane_xx += a.waterplane_xx;
  }
  f.volume = all.volume;
  f.centre = all.Centroid();
  return f;
}

double RightingArm(const Flotation& f, const Point3& g) {
  const double s = f.plane.Sin(), c = f.plane.Cos();
  return c * (f.centre.y - g.y) + s * (f.centre.z - g.z);
}

double TrimResidual(const Flotation& f, const Point3& g) {
  const double s = f.plane.Sin(), c = f.plane.Cos();
  const double dx = f.centre.x - g.x, dy = f.centre.y - g.y, dz = f.centre.z - g.z;
  return dx - f.plane.slope * (s * dy - c * dz);
}

namespace {

// The sinkage to a relative volume tolerance.
Equilibrium Sink(const HullModel& model, const Waterplane& start, double volume, double tolerance) {
  Equilibrium eq;
  double low, high;
  model.HeightRange(start.heel_rad, start.slope, &low, &high);
  Waterplane plane = start;
  plane.height_m = std::clamp(start.height_m, low, high);
  double lo = low, hi = high;
  double last_height = 0, last_err = 0;
  for (int it = 0; it < kMaxIterations; ++it) {
    eq.flotation = Float(model, plane);
    ++eq.evaluations;
    const double err = eq.flotation.volume - volume;
    if (std::fabs(err) <= tolerance * volume) {
      eq.converged = true;
      return eq;
    }
    if (err < 0) {
      lo = plane.height_m;
    } else {
      hi = plane.height_m;
    }
    // Newton on the waterplane area, then on the secant of the last two
    // heights where it is near the area: the waterplane area is the
    // derivative of the polygons' volume, not quite of its quadrature (the
    // waterline's ends move), and the secant restores fast convergence.
    double slope = eq.flotation.waterplane_area;
    if (it > 0 && plane.height_m != last_height) {
      const double secant = (err - last_err) / (plane.height_m - last_height);
      if (secant > 0.5 * slope && secant < 2 * slope) slope = secant;
    }
    last_height = plane.height_m;
    last_err = err;
    double next = slope > 0 ? plane.height_m - err / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    plane.height_m = next;
  }
  return eq;
}

}  // namespace

Waterplane TurnedTo(const Flotation& f, double heel) {
  Waterplane p = f.plane;
  p.heel_rad = heel;
  const hull::Immersion& c = f.canoe;
  if (!(c.waterplane_area > 0)) return p;
  const double x = c.waterplane_x / c.waterplane_area;
  const Point2 centre =
      hull::SectionFrame(f.plane, x).ToStation(c.waterplane_eta / c.waterplane_area, 0);
  p.height_m = -std::sin(heel) * centre.y + std::cos(heel) * centre.z - p.slope * x;
  return p;
}

Equilibrium SolveSinkage(const HullModel& model, const Waterplane& start, double volume) {
  return Sink(model, start, volume, kVolumeTolerance);
}

Equilibrium SolveFreeTrim(const HullModel& model, const Waterplane& start, double volume,
                          const Point3& g) {
  Equilibrium eq = Sink(model, start, volume, kCoupledVolume);
  int evaluations = eq.evaluations;
  Waterplane plane = eq.flotation.plane;
  // Newton from the waterplane: dV/dh = Aw, dV/dslope = int(b x), and the
  // centre of buoyancy moves with the added layer. That Jacobian misses the
  // moving ends of the waterline and the shape of the layer, so after a
  // full step it is corrected by Broyden's update from the step taken
  // (superlinear instead of linear convergence). The slope is scaled by the
  // hull's length so that both unknowns are lengths in the update.
  const double scale =
      std::max(model.geometry().stations.back().x - model.geometry().stations.front().x, 1.0);
  double j11 = 0, j12 = 0, j21 = 0, j22 = 0;
  bool broyden = false;
  double last_ev = 0, last_et = 0, last_dh = 0, last_ds = 0;
  for (int it = 0; it < kMaxIterations; ++it) {
    const Flotation& f = eq.flotation;
    const double ev = f.volume - volume;
    const double et = TrimResidual(f, g);
    if (std::fabs(ev) <= kVolumeTolerance * volume && std::fabs(et) <= kTrimTolerance) {
      eq.converged = true;
      eq.evaluations = evaluations;
      return eq;
    }
    const double aw = f.waterplane_area, wx = f.waterplane_x, wxx = f.waterplane_xx;
    if (!(aw > 0) || !(f.volume > 0)) break;
    if (broyden) {
      // J += (dr - J dx) dx^T W / (dx^T W dx), W = diag(1, scale^2).
      const double rv = ev - last_ev - (j11 * last_dh + j12 * last_ds);
      const double rt = et - last_et - (j21 * last_dh + j22 * last_ds);
      const double norm = last_dh * last_dh + scale * scale * last_ds * last_ds;
      j11 += rv * last_dh / norm;
      j12 += rv * scale * scale * last_ds / norm;
      j21 += rt * last_dh / norm;
      j22 += rt * scale * scale * last_ds / norm;
    }
    if (!broyden || !(std::fabs(j11 * j22 - j12 * j21) > 0)) {
      const double s = plane.Sin(), c = plane.Cos();
      const double lever = s * (f.centre.y - g.y) - c * (f.centre.z - g.z);
      j11 = aw;
      j12 = wx;
      j21 = (wx - f.centre.x * aw) / f.volume;
      j22 = (wxx - f.centre.x * wx) / f.volume - lever;
    }
    const double det = j11 * j22 - j12 * j21;
    if (!(std::fabs(det) > 0)) break;
    double dh = -(j22 * ev - j12 * et) / det;
    double dslope = -(-j21 * ev + j11 * et) / det;
    // Damped: no more than a tenth of the length in trim per step.
    const double limit = 0.1;
    bool full = true;
    if (std::fabs(dslope) > limit) {
      const double k = limit / std::fabs(dslope);
      dh *= k;
      dslope *= k;
      full = false;
    }
    const double before = std::hypot(ev / aw, et);
    Equilibrium trial;
    for (int half = 0; half < 8; ++half) {
      Waterplane p = plane;
      p.height_m += dh;
      p.slope += dslope;
      trial.flotation = Float(model, p);
      ++evaluations;
      const double after =
          std::hypot((trial.flotation.volume - volume) / aw, TrimResidual(trial.flotation, g));
      if (after < before || half == 7) {
        plane = p;
        break;
      }
      dh *= 0.5;
      dslope *= 0.5;
      full = false;
    }
    // A step cut short says the model was wrong far from here: start again
    // from the waterplane's Jacobian.
    broyden = full;
    last_ev = ev;
    last_et = et;
    last_dh = dh;
    last_ds = dslope;
    eq.flotation = trial.flotation;
  }
  // Newton failed (a waterplane jumping over a knuckle, a hull near
  // capsize): the slope by secant on the trim residual, each with its
  // sinkage solved.
  auto residual = [&](double slope, Equilibrium* out) {
    Waterplane p = plane;
    p.slope = slope;
    *out = SolveSinkage(model, p, volume);
    evaluations += out->evaluations;
    return TrimResidual(out->flotation, g);
  };
  Equilibrium a, b;
  double s0 = start.slope, s1 = start.slope + 0.01;
  double r0 = residual(s0, &a), r1 = residual(s1, &b);
  for (int it = 0; it < kMaxIterations && std::fabs(r1) > kTrimTolerance; ++it) {
    if (r1 == r0) break;
    const double s2 = s1 - r1 * (s1 - s0) / (r1 - r0);
    s0 = s1;
    r0 = r1;
    a = b;
    s1 = std::clamp(s2, s1 - 0.2, s1 + 0.2);
    r1 = residual(s1, &b);
  }
  b.converged = b.converged && std::fabs(r1) <= kTrimTolerance * 10;
  b.evaluations = evaluations;
  return b;
}

}  // namespace orc::lpp
