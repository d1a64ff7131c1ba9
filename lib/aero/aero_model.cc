#include "lib/aero/aero_model.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lib/aero/blanketing.h"
#include "lib/aero/effective_height.h"
#include "lib/aero/environment.h"
#include "lib/aero/lookup.h"
#include "lib/aero/sail_set.h"
#include "lib/core/error.h"
#include "lib/core/solve1d.h"
#include "lib/core/units.h"
#include "lib/rig/spinnaker.h"

namespace orc::aero {
namespace {

// The consistent height of the sails' centre of effort is found to this
// (m): far below any length the rule measures, so the forces are smooth to
// rounding for the solver's finite differences.
constexpr double kHeightTolerance = 1e-9;
constexpr int kSecantSteps = 12;

double BlanketingAt(const Sail& sail, double awa_rad, const BlanketingConstants& c) {
  switch (sail.blanketing) {
    case Blanketing::kMainsail: return MainsailBlanketing(awa_rad, sail.blanketing_factor, c);
    case Blanketing::kJib: return JibBlanketing(awa_rad, sail.blanketing_factor, c);
    case Blanketing::kMizzenStaysail:
      return MizzenStaysailBlanketing(awa_rad, sail.blanketing_factor, c);
    case Blanketing::kNone: break;
  }
  return 1;  // 5.6.3
}

[[noreturn]] void BadState(const char* what) {
  throw InternalError(std::string("AeroModel::Evaluate: ") + what);
}

void CheckState(const AeroState& s, double reef_max) {
  if (!(s.tws_ms >= 0) || !std::isfinite(s.tws_ms)) BadState("tws_ms must be finite and >= 0");
  if (!(s.twa_rad >= 0 && s.twa_rad <= units::kPi)) BadState("twa_rad must be in [0, pi]");
  if (!(s.speed_ms >= 0) || !std::isfinite(s.speed_ms))
    BadState("speed_ms must be finite and >= 0");
  if (!(s.heel_rad >= 0 && s.heel_rad <= units::kPi / 2)) BadState("heel_rad must be in [0, pi/2]");
  if (!(s.flat >= 0 && s.flat <= 1)) BadState("flat must be in [0, 1]");
  if (!(s.reef >= 0 && s.reef <= reef_max)) BadState("reef must be in [0, Limits().reef_max]");
}

// Whether none of an element's areas is exposed at rfm (Table 5.12).
bool Hidden(const WindageElement& e, double rfm) { return ExposedShare(e.reef_share, rfm) == 0; }

}  // namespace

// The sail set solved at one height of the wind.
struct AeroModel::Solved {
  ApparentWind wind;
  SailSetCoefficients set;
  double area_m2 = 0;
  double next_height_m = 0;  // (HBI + Z_CE) cos(heel) with this set's Z_CE
};

AeroModel::AeroModel(AeroConfiguration config, const orc::v1::Rules& rules,
                     const std::string& where)
    : config_(std::move(config)),
      constants_(CompileAeroRules(rules.aero())),
      spinnaker_rules_(rules.rig().spinnaker()) {
  CheckConfiguration(config_, where);
  if (config_.sails.size() > kMaxSails) {
    throw InputError(where + ".sails: " + std::to_string(config_.sails.size()) +
                     " sails — expected at most " + std::to_string(kMaxSails));
  }
  for (const Sail& s : config_.sails) {
    PreparedSail p;
    p.awa_rad = s.coefficients.awa_rad;
    if (s.roller_furling) {
      p.awa_rad.insert(p.awa_rad.end(), s.roller_furling->awa_rad.begin(),
                       s.roller_furling->awa_rad.end());
      std::sort(p.awa_rad.begin(), p.awa_rad.end());
      p.awa_rad.erase(std::unique(p.awa_rad.begin(), p.awa_rad.end()), p.awa_rad.end());
    }
    // The coefficients run between the tables' angles as the monotone cubic
    // through them (Fritsch and Carlson): the figures the tables sample are
    // smooth curves, and a kink at each tabulated angle would give the
    // optimiser a local optimum wherever the AWA of a state crosses one.
    // Each cubic is reproduced exactly on the union of the two tables'
    // angles by its values and slopes there.
    auto smooth = [](const std::vector<double>& xs, const std::vector<double>& ys) {
      return Table1D(xs, ys, Extrapolation::kClamp, Interpolation::kMonotoneCubic);
    };
    const Table1D cl = smooth(s.coefficients.awa_rad, s.coefficients.cl);
    const Table1D cd = smooth(s.coefficients.awa_rad, s.coefficients.cd);
    const std::optional<Table1D> dcd0 =
        s.roller_furling
            ? std::optional<Table1D>(smooth(s.roller_furling->awa_rad, s.roller_furling->dcd0_max))
            : std::nullopt;
    for (double a : p.awa_rad) {
      p.cl.push_back(cl(a));
      p.cl_slope.push_back(cl.Slope(a));
      p.cd.push_back(cd(a));
      p.cd_slope.push_back(cd.Slope(a));
      p.dcd0_max.push_back(dcd0 ? (*dcd0)(a) : 0.0);
      p.dcd0_slope.push_back(dcd0 ? dcd0->Slope(a) : 0.0);
    }
    prepared_.push_back(std::move(p));
  }
  std::vector<const std::vector<double>*> grids;
  for (const PreparedSail& p : prepared_) grids.push_back(&p.awa_rad);
  sail_grid_ = SharedGrid(grids);
  for (const WindageElement& w : config_.windage) {
    PreparedElement e;
    if (!w.side_area_heel_rad.empty()) {
      e.side_area = Table1D(w.side_area_heel_rad, w.side_area_by_heel_m2, Extrapolation::kClamp,
                            Interpolation::kMonotoneCubic);
    }
    e.along_mast = AlongMast(w.kind);
    elements_.push_back(std::move(e));
  }
}

TrimLimits AeroModel::Limits(double flat8) const {
  TrimLimits limits;
  limits.reef_min = config_.min_reef;
  if (config_.depowering == Depowering::kJibRed) {
    limits.flat_min = config_.flat_min * flat8;  // 5.1.3: Flat_MIN = 0.53 Flat_8
    limits.reef_max = 2;                         // RED = 2: full sail
  } else {
    limits.flat_min = config_.flat_min;  // 5.1.3: flatmin = 0.53
    limits.reef_max = 1;
  }
  return limits;
}

AeroModel::Solved AeroModel::SolveAtHeight(const TrueWind& wind, const ReducedPlan& plan,
                                           const std::array<double, kMaxSails>& areas,
                                           const std::array<double, kMaxSails>& heights,
                                           double twist, double cos_heel,
                                           double wind_height_m) const {
  Solved out;
  out.wind = wind.At(constants_.wind.Factor(wind_height_m));
  const double awa = out.wind.awa_rad;
  const size_t n = config_.sails.size();
  const size_t row = sail_grid_.Row(awa);  // one search for all the sails
  SailSetSum sum;
  for (size_t i = 0; i < n; ++i) {
    const Sail& sail = config_.sails[i];
    const PreparedSail& p = prepared_[i];
    const GridPosition at = sail_grid_.Locate(i, p.awa_rad, row, awa);
    SailTerm t;
    t.cl = CubicAt(p.awa_rad, p.cl, p.cl_slope, at);
    t.cd = CubicAt(p.awa_rad, p.cd, p.cd_slope, at);
    if (sail.roller_furling) {
      // eq 5.10, on the overlap the reduced jib has now.
      const RollerFurlingDrag& rf = *sail.roller_furling;
      t.cd += CubicAt(p.awa_rad, p.dcd0_max, p.dcd0_slope, at) *
              std::max(0.0, rf.overlap_full - plan.overlap) / rf.overlap_span;
    }
    t.kp = sail.coefficients.kp;
    double area = areas[i];
    if (sail.power) {
      // 5.2.4: the sail area is multiplied by the Power function; 5.2.3: and
      // a spinnaker's by the SHAPE function, which follows the AWS.
      area *= rig::PowerFactor(*sail.power, spinnaker_rules_.power(), awa);
      if (sail.shape)
        area *= rig::ShapeFactor(*sail.power, spinnaker_rules_.shape(), awa, out.wind.aws_ms);
    }
    out.area_m2 += area;
    t.weight_m2 = BlanketingAt(sail, awa, constants_.blanketing) * area;
    t.height_m = heights[i];
    t.jib = sail.role == SailRole::kJib;
    sum.Add(t);
  }
  out.set = sum.Result(config_.reference_area_m2);  // CombineSails
  out.next_height_m = (config_.rig.hbi_m + twist * out.set.zce_m) * cos_heel;
  return out;
}

WindageForces AeroModel::ElementForces(size_t index, const TrueWind& true_wind, double heel_rad,
                                       SinCos heel, double rfm) const {
  const WindageElement& e = config_.windage[index];
  const PreparedElement& p = elements_[index];
  const double z = WindageHeight(e, heel, rfm);
  const double wind_z = p.along_mast ? z * heel.cos : z;
  const ApparentWind wind = true_wind.At(constants_.wind.Factor(wind_z));
  const double side_area =
      p.side_area.xs().empty() ? e.area_side_m2 : Lookup(p.side_area, heel_rad);  // eq 5.30
  const double q = 0.5 * constants_.air_density_kgm3 * wind.aws_ms * wind.aws_ms;
  // One sine and cosine of the local AWA for the drag area and its components.
  const SinCos awa = SinCos::Of(wind.awa_rad);
  WindageForces f;
  f.drag_n = q * WindageDragArea(e, awa, side_area, ExposedShare(e.reef_share, rfm));  // eq 5.26
  f.thrust_n = -f.drag_n * awa.cos;
  f.heeling_force_n = f.drag_n * awa.sin;
  f.heeling_moment_nm = f.heeling_force_n * z;
  return f;
}

AeroForces AeroModel::Evaluate(const AeroState& state) const {
  CheckState(state, Limits().reef_max);
  AeroForces out;
  const ReducedPlan plan = ReducePlan(config_, state.reef, constants_.min_jib_overlap);
  out.plan = plan;

  const size_t n = config_.sails.size();
  std::array<double, kMaxSails> areas{}, heights{};
  double area_sum = 0, moment_sum = 0;
  for (size_t i = 0; i < n; ++i) {
    areas[i] = ReducedArea(config_.sails[i], config_.depowering, plan);
    heights[i] = ReducedHeight(config_.sails[i], config_.depowering, plan);
    area_sum += areas[i];
    moment_sum += areas[i] * heights[i];
  }
  const double twist = TwistFactor(state.flat, plan.fractionality, plan.overlap, constants_.twist);
  // The heel's sine and cosine serve the wind triangle, the sails' height
  // and every windage element.
  const SinCos heel = SinCos::Of(state.heel_rad);
  const double cos_heel = heel.cos;
  const double hbi = config_.rig.hbi_m;
  const TrueWind wind(state.tws_ms, SinCos::Of(state.twa_rad), state.speed_ms, heel);
  auto solve = [&](double z) {
    ++out.wind_evaluations;
    return SolveAtHeight(wind, plan, areas, heights, twist, cos_heel, z);
  };

  // The height whose apparent wind gives back that height (eq 7.1 at eq
  // 5.39's Z_CE): a fixed point of z -> (HBI + Z_CE(z)) cos(heel), found by
  // the secant method on the residual from the area-weighted centre of
  // effort and one fixed-point step. Z_CE is a weighted mean of the sails'
  // heights, so the map stays within them and the residual changes sign
  // across them: steps are kept inside, and Brent's method takes over if
  // the secant stalls (at a kink of the coefficient tables).
  const auto [lo, hi] = std::minmax_element(heights.begin(), heights.begin() + n);
  const double z_lo = (hbi + twist * *lo) * cos_heel;
  const double z_hi = (hbi + twist * *hi) * cos_heel;
  const double start_zce = area_sum > 0 ? moment_sum / area_sum : heights[0];
  double z = (hbi + twist * start_zce) * cos_heel;
  Solved solved = solve(z);
  double r = solved.next_height_m - z;
  double z_prev = z, r_prev = r;
  bool converged = std::abs(r) <= kHeightTolerance;
  for (int k = 0; k < kSecantSteps && !converged; ++k) {
    double next = solved.next_height_m;  // a fixed-point step
    if (k > 0 && r != r_prev) next = z - r * (z - z_prev) / (r - r_prev);
    z_prev = z;
    r_prev = r;
    z = std::clamp(next, z_lo, z_hi);
    solved = solve(z);
    r = solved.next_height_m - z;
    converged = std::abs(r) <= kHeightTolerance;
  }
  if (!converged) {
    const Root1D root = FindRoot([&](double h) { return solve(h).next_height_m - h; }, z_lo, z_hi,
                                 kHeightTolerance);
    z = root.x;
    solved = solve(z);
  }

  SailForces& s = out.sails;
  s.awa_rad = solved.wind.awa_rad;
  s.aws_ms = solved.wind.aws_ms;
  s.wind_height_m = z;
  s.zce_m = twist * solved.set.zce_m;  // eq 5.40
  s.area_m2 = solved.area_m2;
  s.cl_max = solved.set.cl_max;
  s.cd0_max = solved.set.cd0_max;
  s.kpp = solved.set.Kpp();
  s.fcdj = solved.set.fcdj;
  s.heff_m = EffectiveHeight(config_, plan, s.awa_rad, constants_);
  s.fcdmult = Lookup(constants_.fcdmult, state.flat);
  const SailSetTotals totals =
      TotalCoefficients(solved.set, state.flat, s.heff_m, config_.reference_area_m2, s.fcdmult);
  s.efficiency = totals.efficiency;
  s.cl = totals.cl;
  s.cd = totals.cd;
  const double sin_b = std::sin(s.awa_rad), cos_b = std::cos(s.awa_rad);
  const double cr = s.cl * sin_b - s.cd * cos_b;  // eq 5.49
  const double ch = s.cl * cos_b + s.cd * sin_b;  // eq 5.50
  const double q_area =
      0.5 * constants_.air_density_kgm3 * s.aws_ms * s.aws_ms * config_.reference_area_m2;
  s.thrust_n = cr * q_area;         // eq 5.51
  s.heeling_force_n = ch * q_area;  // eq 5.52
  // eq 5.56: the reduction (REEF) is already in the sails' heights.
  s.heeling_moment_nm = s.heeling_force_n * (hbi + s.zce_m);

  out.thrust_n = s.thrust_n;
  out.heeling_force_n = s.heeling_force_n;
  out.heeling_moment_nm = s.heeling_moment_nm;
  for (size_t i = 0; i < config_.windage.size(); ++i) {
    if (Hidden(config_.windage[i], plan.rfm) && out.thrust_n != 0 && out.heeling_force_n != 0 &&
        out.heeling_moment_nm != 0) {
      // Nothing of the element is exposed (the bare mast above a full
      // mainsail): its forces are zeros (+0 or -0), and adding one changes
      // a sum only when the sum is -0, so it is skipped when the totals are
      // not zero. The sums by kind start at +0 and cannot become -0.
      continue;
    }
    const WindageForces f = ElementForces(i, wind, state.heel_rad, heel, plan.rfm);
    WindageForces& kind = out.windage[size_t(config_.windage[i].kind)];
    kind.drag_n += f.drag_n;
    kind.thrust_n += f.thrust_n;
    kind.heeling_force_n += f.heeling_force_n;
    kind.heeling_moment_nm += f.heeling_moment_nm;
    out.thrust_n += f.thrust_n;                    // eq 5.53
    out.heeling_force_n += f.heeling_force_n;      // eq 5.54
    out.heeling_moment_nm += f.heeling_moment_nm;  // eq 5.55
  }
  return out;
}

}  // namespace orc::aero
