#include "lib/lpp/stability.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/lpp/freeboards.h"

namespace orc::lpp {
namespace {

constexpr int kLpsBisections = 12;
constexpr int kRailSamples = 21;
// A change of heel beyond which a solve's start is turned (TurnedTo).
constexpr double kTurnHeel = 0.01;

}  // namespace

double InclinedGm(const std::vector<InclineReading>& readings, double displacement_kg) {
  double num = 0, den = 0;
  for (const InclineReading& r : readings) {
    const double t = std::tan(r.heel_rad);
    num += r.weight_kg * r.shift_m * t;
    den += t * t;
  }
  Check(den > 0 && displacement_kg > 0, "InclinedGm: no heel or no displacement");
  return num / (displacement_kg * den);
}

double MetacentreZ(const HullModel& model, const hull::Waterplane& upright, double volume) {
  // GZ / sin(phi) = KM + c tan^2(phi) for small heels: two heels remove c.
  auto at = [&](double deg) {
    hull::Waterplane p = upright;
    p.heel_rad = units::Radians(deg);
    const Equilibrium eq = SolveSinkage(model, p, volume);
    const hull::Point3 g{eq.flotation.centre.x, 0, 0};
    return RightingArm(eq.flotation, g) / std::sin(p.heel_rad);
  };
  const double t1 = std::tan(units::Radians(1)), t2 = std::tan(units::Radians(2));
  const double k1 = at(1), k2 = at(2);
  return (k1 * t2 * t2 - k2 * t1 * t1) / (t2 * t2 - t1 * t1);
}

double RightingArmAt(const HullModel& model, const hull::Waterplane& from, const Loading& loading,
                     double heel, hull::Waterplane* plane) {
  // Turned about its waterplane's centre, from keeps its volume: one
  // flotation more, and the solve starts near its end.
  const hull::Waterplane start = std::fabs(heel - from.heel_rad) > kTurnHeel
                                     ? TurnedTo(Float(model, from), heel)
                                     : hull::Waterplane{heel, from.slope, from.height_m};
  const Equilibrium eq = SolveFreeTrim(model, start, loading.volume_m3, loading.g);
  if (plane) *plane = eq.flotation.plane;
  return RightingArm(eq.flotation, loading.g);
}

std::vector<orc::v1::RightingArm> RightingArmCurve(const HullModel& model,
                                                   const hull::Waterplane& upright,
                                                   const Loading& loading,
                                                   const std::vector<double>& heels,
                                                   std::vector<std::string>* warnings,
                                                   std::vector<hull::Waterplane>* planes) {
  std::vector<orc::v1::RightingArm> curve;
  if (planes) planes->clear();
  const double weight = loading.volume_m3 * loading.density_kgm3 * units::kGravity;
  // Each heel starts from the last three solved, extrapolated in heel by
  // the parabola through them (height and slope hold cos(heel) factors, so
  // a straight line would leave their curvature).
  hull::Waterplane solved[3] = {upright, upright, upright};  // the last first
  int converged_run = 0;  // of the last solves, how many in a row converged
  for (double heel : heels) {
    hull::Waterplane start = solved[0];
    const double x0 = solved[0].heel_rad, x1 = solved[1].heel_rad, x2 = solved[2].heel_rad;
    if (converged_run >= 3 && x0 != x1 && x1 != x2 && x0 != x2) {
      // Lagrange weights of the three at heel.
      const double w0 = (heel - x1) * (heel - x2) / ((x0 - x1) * (x0 - x2));
      const double w1 = (heel - x0) * (heel - x2) / ((x1 - x0) * (x1 - x2));
      const double w2 = (heel - x0) * (heel - x1) / ((x2 - x0) * (x2 - x1));
      start.height_m = w0 * solved[0].height_m + w1 * solved[1].height_m + w2 * solved[2].height_m;
      start.slope = w0 * solved[0].slope + w1 * solved[1].slope + w2 * solved[2].slope;
    }
    start.heel_rad = heel;
    const Equilibrium eq = SolveFreeTrim(model, start, loading.volume_m3, loading.g);
    if (!eq.converged && warnings) {
      warnings->push_back(
          "righting arm at " + FormatNumber(std::round(units::Degrees(heel) * 100) / 100) +
          " deg: the free-trim flotation did not converge; its value is approximate");
    }
    converged_run = eq.converged ? converged_run + 1 : 0;
    solved[2] = solved[1];
    solved[1] = solved[0];
    solved[0] = eq.flotation.plane;
    if (planes) planes->push_back(eq.flotation.plane);
    orc::v1::RightingArm r;
    r.set_heel_rad(heel);
    r.set_gz_m(RightingArm(eq.flotation, loading.g));
    r.set_righting_moment_nm(r.gz_m() * weight);
    r.set_trim_rad(std::atan(eq.flotation.plane.slope));
    curve.push_back(r);
  }
  return curve;
}

hull::Waterplane CurveStart(const std::vector<orc::v1::RightingArm>& curve,
                            const std::vector<hull::Waterplane>& planes,
                            const hull::Waterplane& upright, double heel) {
  hull::Waterplane start = upright;
  if (planes.size() == curve.size()) {
    for (size_t i = 1; i < curve.size(); ++i) {
      const double a = curve[i - 1].heel_rad(), b = curve[i].heel_rad();
      if (!(heel >= a && heel <= b && b > a)) continue;
      const double t = (heel - a) / (b - a);
      start.height_m = planes[i - 1].height_m + t * (planes[i].height_m - planes[i - 1].height_m);
      start.slope = planes[i - 1].slope + t * (planes[i].slope - planes[i - 1].slope);
      break;
    }
  }
  start.heel_rad = heel;
  return start;
}

double LimitOfPositiveStability(const HullModel& model, const hull::Waterplane& upright,
                                const Loading& loading,
                                const std::vector<orc::v1::RightingArm>& curve,
                                const std::vector<hull::Waterplane>* planes) {
  if (curve.empty()) return 0;
  size_t top = 0;
  for (size_t i = 0; i < curve.size(); ++i) {
    if (curve[i].gz_m() > curve[top].gz_m()) top = i;
  }
  for (size_t i = top + 1; i < curve.size(); ++i) {
    if (curve[i].gz_m() > 0) continue;
    double lo = curve[i - 1].heel_rad(), hi = curve[i].heel_rad();
    // Each solve starts from the last: the bisection's heels close in.
    hull::Waterplane from = planes ? CurveStart(curve, *planes, upright, lo) : upright;
    for (int k = 0; k < kLpsBisections; ++k) {
      const double mid = 0.5 * (lo + hi);
      (RightingArmAt(model, from, loading, mid, &from) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  return curve.back().heel_rad();
}

orc::v1::CrewArm CrewRighting(const hull::HullGeometry& g, double crew_kg, double lsm0_m,
                              double crewl_m, const LppInputs& inputs,
                              const orc::v1::StabilityRules& r) {
  orc::v1::CrewArm c;
  const double body = r.crew_body_kg();
  const double count = crew_kg / body;
  c.set_crew_kg(crew_kg);
  c.set_crew_count(count);
  const bool rail_all = lsm0_m < r.crew_rail_lsm_m();  // eq 4.31
  const double off_rail = rail_all ? 0.0 : std::min(count, double(r.crew_off_rail()));
  const double rail_count = count - off_rail;
  c.set_rail_crew_kg(rail_count * body);
  const double length = rail_count * r.crew_width_m();
  c.set_rail_length_m(length);
  // Mean half-breadth of the sheer over the rail occupied.
  double sum = 0;
  for (int k = 0; k < kRailSamples; ++k) {
    sum += SheerHalfBreadth(g, crewl_m - 0.5 * length + length * k / (kRailSamples - 1));
  }
  double carm = sum / kRailSamples;
  // CEXT: hiking and trapeze crew sit outside the rail (sportboats).
  if (inputs.sportboat && rail_count > 0) {
    const double trapeze = std::min(rail_count, double(inputs.trapeze_crew));
    const double hiking = inputs.crew_hiking ? rail_count - trapeze : 0.0;
    const double cext =
        (hiking * r.hiking_extension_m() + trapeze * r.trapeze_extension_m()) / rail_count;
    c.set_cext_m(cext);
    carm += cext;
  }
  c.set_carm_m(carm);
  const double helm_arm = r.crew_off_rail_beam() * 0.5 * g.bmax_m;
  c.set_helm_arm_m(rail_all ? 0.0 : helm_arm);
  // eq 4.30 / 4.31 at zero heel.
  const double moment = carm * c.rail_crew_kg() + helm_arm * off_rail * body;
  c.set_crew_rm_upright_nm(moment * units::kGravity);
  c.set_crew_arm_m(crew_kg > 0 ? moment / crew_kg : 0);
  return c;
}

orc::v1::Rmv RmvTerms(double displacement_kg, double lsm1_m, double b_m, double ams1_m2,
                      const orc::v1::StabilityRules& r) {
  orc::v1::Rmv rmv;
  if (!(ams1_m2 > 0)) return rmv;
  const double bracket = 1.0 - r.rmv_beam() * (b_m / std::sqrt(ams1_m2) - r.rmv_offset());
  rmv.set_bracket(bracket);
  rmv.set_coefficient_nm(r.rmv_coefficient() / r.rmv_divisor() * displacement_kg * lsm1_m *
                         bracket * units::kGravity);
  return rmv;
}

double DefaultRm1(double btr, double volume_m3, double imsl_m, double sail_area_m2,
                  double heeling_arm_m, double imsb_m, double displacement_kg,
                  const orc::v1::StabilityRules& r) {
  Check(r.default_rm_a_size() == 5, "rules: default_rm_a needs a0..a4");
  const double v3 = std::cbrt(volume_m3);
  if (!(v3 > 0 && imsl_m > 0 && imsb_m > 0)) return 0;
  const auto& a = r.default_rm_a();
  const double ratio = a[0] + a[1] * btr + a[2] * v3 / imsl_m +
                       a[3] * sail_area_m2 * heeling_arm_m / (imsb_m * imsb_m * imsb_m) +
                       a[4] * imsb_m / v3;
  return r.default_rm_factor() * ratio * displacement_kg * imsl_m * units::kGravity;  // eq 4.33
}

double HeelingArm(double ce_height_m, double hbi_m, double dhka_m,
                  const orc::v1::StabilityRules& rules) {
  return ce_height_m + hbi_m + rules.default_rm_keel_arm() * dhka_m;
}

orc::v1::DefaultRm DefaultRmTrim(const HullModel& model, const hull::Waterplane& sailing_plane,
                                 const Loading& sailing, const orc::v1::Hydrostatics& hs,
                                 double sail_area_m2, double ce_height_m, double hbi_m,
                                 double dhka_m, bool sportboat,
                                 const orc::v1::StabilityRules& rules) {
  orc::v1::DefaultRm d;
  const double ha = HeelingArm(ce_height_m, hbi_m, dhka_m, rules);
  const double mass = sailing.volume_m3 * sailing.density_kgm3;
  const double rm1 = DefaultRm1(hs.btr(), hs.volume_m3(), hs.lengths().imsl_m(), sail_area_m2, ha,
                                hs.b_m(), mass, rules);
  const double weight = mass * units::kGravity, one = units::Radians(1);
  const double km = MetacentreZ(model, sailing_plane, sailing.volume_m3);
  d.set_rm1_nm(rm1);
  d.set_heeling_arm_m(ha);
  d.set_sail_area_m2(sail_area_m2);
  Loading trial = sailing;
  trial.g.z = km - rm1 / (weight * std::sin(one));
  // Lowered to the VCG at which the arm vanishes at the minimum LPS.
  const double min_lps = sportboat ? rules.min_lps_sportboat_rad() : rules.min_lps_rad();
  bool limited = false;
  for (int k = 0; k < 3; ++k) {
    const double gz = RightingArmAt(model, sailing_plane, trial, min_lps);
    if (gz >= 0 && !limited) break;
    trial.g.z += gz / std::sin(min_lps);
    limited = true;
  }
  d.set_lps_limited(limited);
  d.set_vcg_m(trial.g.z);
  d.set_rm1_limited_nm((km - trial.g.z) * std::sin(one) * weight);
  return d;
}

}  // namespace orc::lpp
