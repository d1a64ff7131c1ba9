#include "lib/export/sailing_polar.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/io/stage_file.h"
#include "lib/rating/best_curve.h"
#include "lib/rating/continuous_polar.h"
#include "lib/rating/rated_polar.h"
#include "lib/rating/single_numbers.h"
#include "lib/rating/time_allowances.h"

namespace orc::polars {
namespace {

using units::Degrees;
using units::Radians;

// A point this close to an optimum is the optimum (certificates round their
// angles to 0.1 deg, their curves to 0.01 deg); lib/rating's rated polar
// yields the same way.
constexpr double kYieldRad = Radians(0.1);
// Solved angles this close are one angle: the VPP's grid is 2 deg or finer,
// so this only absorbs round-off.
constexpr double kSameAngleRad = 1e-6;
// 180 deg, with room for the round-off of a conversion from degrees.
constexpr double kMaxTwaRad = units::kPi + 1e-9;

std::string WindName(double tws_ms) {
  return FormatNumber(std::round(units::MsToKnots(tws_ms) * 100) / 100) + " kt";
}

// InputError "path: 10 kt: what" unless ok.
void Require(bool ok, const std::string& path, double tws_ms, const std::string& what) {
  if (!ok) throw InputError(path + ": " + WindName(tws_ms) + ": " + what);
}

// angle, speed: what the message calls them ("beat angle", "beat speed").
void CheckSpeedAt(double twa_rad, double speed_ms, const std::string& angle,
                  const std::string& speed, const std::string& path, double tws_ms) {
  const std::string deg = FormatNumber(Degrees(twa_rad));
  Require(std::isfinite(twa_rad) && twa_rad > 0 && twa_rad <= kMaxTwaRad, path, tws_ms,
          angle + " " + deg + " deg — expected (0, 180]");
  Require(std::isfinite(speed_ms) && speed_ms > 0, path, tws_ms,
          speed + " " + FormatNumber(units::MsToKnots(speed_ms)) + " kt at " + deg +
              " deg — expected a positive speed");
}

// The points with the optima put in, points near an optimum giving way.
std::vector<SpeedPoint> WithOptima(std::vector<SpeedPoint> points, const VmgPoint& beat,
                                   const VmgPoint& run, const std::string& beat_sails,
                                   const std::string& run_sails) {
  std::erase_if(points, [&](const SpeedPoint& p) {
    return std::abs(p.twa_rad - beat.twa_rad) < kYieldRad ||
           std::abs(p.twa_rad - run.twa_rad) < kYieldRad;
  });
  points.push_back({beat.twa_rad, beat.speed_ms, beat_sails});
  points.push_back({run.twa_rad, run.speed_ms, run_sails});
  std::sort(points.begin(), points.end(),
            [](const SpeedPoint& a, const SpeedPoint& b) { return a.twa_rad < b.twa_rad; });
  return points;
}

// Checks one wind's optima and points, puts the optima in, adds the wind.
void AddWind(SailingPolar* out, const std::string& path, double tws_ms,
             std::vector<SpeedPoint> points, const VmgPoint& beat, const VmgPoint& run,
             const std::string& beat_sails = "", const std::string& run_sails = "") {
  CheckSpeedAt(beat.twa_rad, beat.speed_ms, "beat angle", "beat speed", path, tws_ms);
  CheckSpeedAt(run.twa_rad, run.speed_ms, "run angle", "run speed", path, tws_ms);
  for (const SpeedPoint& p : points) {
    CheckSpeedAt(p.twa_rad, p.speed_ms, "true wind angle", "boat speed", path, tws_ms);
  }
  points = WithOptima(std::move(points), beat, run, beat_sails, run_sails);
  for (size_t i = 1; i < points.size(); ++i) {
    Require(points[i].twa_rad > points[i - 1].twa_rad, path, tws_ms,
            "two speeds at " + FormatNumber(Degrees(points[i].twa_rad)) +
                " deg — expected one speed per angle");
  }
  out->winds.emplace_back(tws_ms, std::move(points), beat, run);
}

std::string SailsOf(const orc::v1::Polar& polar, int configuration) {
  if (configuration < 0 || configuration >= polar.configurations_size()) return "";
  return polar.configurations(configuration).name();
}

// The VPP's curve of one wind: its best polar continued downwind by the
// rating's own rule (lib/rating BestCurveOf), and upwind of the beat by the
// fastest converged point of any configuration at each solved angle.
std::vector<SpeedPoint> VppPoints(const orc::v1::Polar& polar, const orc::v1::WindPolar& wind) {
  std::vector<SpeedPoint> points;
  const double first = wind.twa_rad_size() ? wind.twa_rad(0) : wind.beat().twa_rad();
  std::map<long, SpeedPoint> upwind;  // by angle in steps of kSameAngleRad
  for (const auto& c : wind.configurations()) {
    for (const auto& p : c.points()) {
      if (!p.converged() || !(p.speed_ms() > 0) || !std::isfinite(p.speed_ms())) continue;
      if (p.twa_rad() > first - kYieldRad) continue;
      auto [it, fresh] = upwind.try_emplace(std::lround(p.twa_rad() / kSameAngleRad));
      if (fresh || p.speed_ms() > it->second.speed_ms) {
        it->second = {p.twa_rad(), p.speed_ms(), SailsOf(polar, c.configuration())};
      }
    }
  }
  for (const auto& [key, p] : upwind) points.push_back(p);
  const rating::BestCurve best = rating::BestCurveOf(wind);
  for (size_t i = 0; i < best.twa_rad.size(); ++i) {
    points.push_back({best.twa_rad[i], best.speed_ms[i], SailsOf(polar, best.configuration[i])});
  }
  return points;
}

VmgPoint OptimumOf(const orc::v1::VmgOptimum& o) { return {o.twa_rad(), o.speed_ms()}; }

rating::ContinuousPolar ContinuousOf(const WindCurve& wind, double step_rad) {
  std::vector<rating::PolarKnot> knots;
  for (const SpeedPoint& p : wind.points()) knots.push_back({p.twa_rad, p.speed_ms});
  return rating::ContinuousPolar(knots, step_rad);
}

// Table 8.2 and its single numbers (8.2) computed from the curves at the
// certificate's wind speeds, each curve splined into the continuous polar of
// 7.2.1; none when the polar lacks one of those wind speeds.
void CoursesOf(const orc::v1::RatingRules& rules, SailingPolar* polar) {
  const double step = Radians(rules.continuous_polar_step_deg());
  std::vector<rating::WindCurve> curves;
  for (double tws_kt : rules.certificate_wind_speeds_kt()) {
    auto it = std::find_if(polar->winds.begin(), polar->winds.end(), [&](const WindCurve& w) {
      return SameWindKt(units::MsToKnots(w.tws_ms()), tws_kt);
    });
    if (it == polar->winds.end()) return;
    curves.push_back({tws_kt, ContinuousOf(*it, step)});
  }
  polar->allowances = rating::AllowancesFromPolars(rules, curves);
  polar->scoring = rating::ScoringFromAllowances(rules, polar->allowances, 0);
  polar->scoring.set_cdl_m(0);  // needs IMS L, which a polar does not carry
}

std::string FolderName(const std::string& path) {
  const std::filesystem::path p = std::filesystem::absolute(path).lexically_normal();
  const std::string folder = p.parent_path().filename().string();
  return folder.empty() ? p.filename().string() : folder;
}

// One wind of a certificate's table as points: the fixed angles strictly
// between the beat and gybe angles (outside them the table holds the best VMC
// of 7.2.1, tacking or gybing, not a speed sailed) and the straight-line
// angles beyond the gybe angle. A cell of no time (0) is one the table lacks.
std::vector<SpeedPoint> PublishedPoints(const orc::v1::TimeAllowances& t, int i) {
  std::vector<SpeedPoint> points;
  const double beat = t.beat_angle_deg(i), gybe = t.gybe_angle_deg(i);
  auto add = [&](double twa_deg, double s_per_nm) {
    if (s_per_nm > 0) points.push_back({Radians(twa_deg), rating::SpeedOfAllowance(s_per_nm), ""});
  };
  for (const auto& row : t.fixed_angles()) {
    const double a = row.twa_deg();
    if (a > beat && a < gybe && i < row.s_per_nm_size()) add(a, row.s_per_nm(i));
  }
  for (const auto& row : t.straight_line()) {
    if (row.twa_deg() > gybe && i < row.s_per_nm_size()) add(row.twa_deg(), row.s_per_nm(i));
  }
  return points;
}

// The optimum of a table's Beat or Run VMG row (name, s/NM) at its angle: the
// VMG of the allowance (8.1.2), the boat speed VMG / |cos TWA|.
VmgPoint TableOptimum(const std::string& name, double twa_deg, double s_per_nm,
                      const std::string& path, double tws_ms) {
  Require(std::isfinite(s_per_nm) && s_per_nm > 0, path, tws_ms,
          name + " " + FormatNumber(s_per_nm) + " s/NM — expected a positive time allowance");
  const double twa = Radians(twa_deg);
  return {twa, rating::SpeedOfAllowance(s_per_nm) / std::abs(std::cos(twa))};
}

}  // namespace

double VmgPoint::vmg_ms() const { return speed_ms * std::abs(std::cos(twa_rad)); }

WindCurve::WindCurve(double tws_ms, std::vector<SpeedPoint> points, VmgPoint beat, VmgPoint run)
    : tws_ms_(tws_ms), points_(std::move(points)), beat_(beat), run_(run) {
  Check(points_.size() >= 2, "WindCurve needs two points");
  std::vector<double> xs, ys;
  for (const SpeedPoint& p : points_) {
    xs.push_back(p.twa_rad);
    ys.push_back(p.speed_ms);
  }
  spline_ = CubicSpline(std::move(xs), std::move(ys));
}

SpeedSample WindCurve::Speed(double twa_rad) const {
  const double c = std::cos(twa_rad);
  if (twa_rad < first_twa_rad()) {
    const SpeedPoint& p = points_.front();
    const double u = (p.twa_rad - twa_rad) / p.twa_rad;
    const double vmg = p.speed_ms * std::cos(p.twa_rad) * (1 - u * u);
    return {c > 0 ? std::max(vmg, 0.0) / c : p.speed_ms, Basis::kEstimated};
  }
  if (twa_rad > last_twa_rad()) {
    const SpeedPoint& p = points_.back();
    const double cl = std::abs(std::cos(p.twa_rad));
    return {c < 0 && cl > 0 ? p.speed_ms * cl / -c : p.speed_ms, Basis::kEstimated};
  }
  double v = spline_(twa_rad);
  if (c > 0) v = std::min(v, beat_.vmg_ms() / c);
  if (c < 0) v = std::min(v, run_.vmg_ms() / -c);
  return {v, Basis::kData};
}

WindCurve WindCurve::Scaled(double factor) const {
  std::vector<SpeedPoint> points = points_;
  for (SpeedPoint& p : points) p.speed_ms *= factor;
  return WindCurve(tws_ms_, std::move(points), {beat_.twa_rad, beat_.speed_ms * factor},
                   {run_.twa_rad, run_.speed_ms * factor});
}

SailingPolar SailingPolarOf(const orc::v1::Polar& polar, const orc::v1::RatingRules& rules,
                            const std::string& path) {
  SailingPolar out;
  out.label = FolderName(path) + " (VPP)";
  out.source = PolarSource::kVelocityPrediction;
  out.description =
      "velocity prediction (polar.pb): the best speed of every sail configuration, "
      "before Dynamic Allowance, non-manual power and RS";
  for (const auto& wind : polar.winds()) {
    AddWind(&out, path, wind.tws_ms(), VppPoints(polar, wind), OptimumOf(wind.beat()),
            OptimumOf(wind.run()), SailsOf(polar, wind.beat().configuration()),
            SailsOf(polar, wind.run().configuration()));
  }
  if (out.winds.empty()) throw InputError(path + ": no winds — expected a solved polar");
  CoursesOf(rules, &out);
  return out;
}

SailingPolar SailingPolarOf(const orc::v1::Rated& rated, const orc::v1::RatingRules& rules,
                            const std::string& path) {
  SailingPolar out;
  out.label = FolderName(path) + " (rated)";
  out.source = PolarSource::kRated;
  out.description =
      "rated polar (rated.pb): the VPP's speeds after Dynamic Allowance, "
      "non-manual power and RS";
  for (const auto& wind : rated.winds()) {
    std::vector<SpeedPoint> points;
    for (int i = 0; i < wind.twa_rad_size() && i < wind.speed_ms_size(); ++i) {
      points.push_back({wind.twa_rad(i), wind.speed_ms(i), ""});
    }
    AddWind(&out, path, wind.tws_ms(), std::move(points),
            {wind.beat_twa_rad(), wind.beat_speed_ms()}, {wind.run_twa_rad(), wind.run_speed_ms()});
  }
  if (out.winds.empty()) throw InputError(path + ": no winds — expected a rated polar");
  CoursesOf(rules, &out);
  if (out.allowances.wind_speed_kt_size())
    out.scoring.set_gph_s_per_nm(rating::GphOfRated(rules, rated));
  return out;
}

SailingPolar SailingPolarOf(const orc::v1::Certificate& c, const std::string& path) {
  SailingPolar out;
  const auto& id = c.identity();
  out.label = id.yacht_name();
  if (!id.sail_no().empty()) out.label += (out.label.empty() ? "" : " ") + id.sail_no();
  if (out.label.empty()) out.label = id.ref_no().empty() ? FolderName(path) : id.ref_no();
  const bool published = c.source() == orc::v1::CERTIFICATE_SOURCE_ORC_FEED;
  out.source = published ? PolarSource::kPublished : PolarSource::kCertificate;
  out.description = published
                        ? "published certificate " + id.ref_no() +
                              " (ORC's feed): a spline through the beat and gybe points, the fixed "
                              "angles between them and the straight-line angles beyond"
                        : "certificate " + id.ref_no() +
                              " (certify): the rated polar, after Dynamic Allowance, non-manual "
                              "power and RS";
  out.allowances = c.allowances();
  out.scoring = c.scoring();
  const orc::v1::TimeAllowances& t = c.allowances();
  for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
    const double tws_ms = units::KnotsToMs(t.wind_speed_kt(i));
    Require(i < t.beat_angle_deg_size() && i < t.beat_s_per_nm_size() &&
                i < t.gybe_angle_deg_size() && i < t.run_s_per_nm_size(),
            path, tws_ms, "the table lacks this wind's beat or run — expected one per wind speed");
    std::vector<SpeedPoint> points;
    const orc::v1::PolarCurve* curve = nullptr;
    for (const auto& p : c.polar()) {
      if (SameWindKt(p.wind_speed_kt(), t.wind_speed_kt(i))) curve = &p;
    }
    if (curve) {
      for (int k = 0; k < curve->twa_deg_size() && k < curve->speed_kt_size(); ++k) {
        points.push_back({Radians(curve->twa_deg(k)), units::KnotsToMs(curve->speed_kt(k)), ""});
      }
      // The straight-line rows at and beyond the plotted curve's end (DW180
      // at 180 deg, where the curve stops a plot step short).
      const double last = points.empty() ? 0 : points.back().twa_rad;
      for (const SpeedPoint& p : PublishedPoints(t, i)) {
        if (p.twa_rad < last - kYieldRad) continue;
        std::erase_if(points, [&](const SpeedPoint& q) {
          return std::abs(q.twa_rad - p.twa_rad) < kYieldRad;
        });
        points.push_back(p);
      }
    } else {
      points = PublishedPoints(t, i);
    }
    AddWind(&out, path, tws_ms, std::move(points),
            TableOptimum("Beat VMG", t.beat_angle_deg(i), t.beat_s_per_nm(i), path, tws_ms),
            TableOptimum("Run VMG", t.gybe_angle_deg(i), t.run_s_per_nm(i), path, tws_ms));
  }
  if (out.winds.empty())
    throw InputError(path + ": no wind speeds — expected a table of time allowances");
  return out;
}

SailingPolar ReadSailingPolar(const std::string& path, const orc::v1::RatingRules& rules) {
  const std::unique_ptr<google::protobuf::Message> file =
      io::ReadStageOf(path, {orc::v1::Certificate::descriptor(), orc::v1::Rated::descriptor(),
                             orc::v1::Polar::descriptor()});
  if (const auto* c = dynamic_cast<const orc::v1::Certificate*>(file.get()))
    return SailingPolarOf(*c, path);
  if (const auto* r = dynamic_cast<const orc::v1::Rated*>(file.get()))
    return SailingPolarOf(*r, rules, path);
  if (const auto* p = dynamic_cast<const orc::v1::Polar*>(file.get()))
    return SailingPolarOf(*p, rules, path);
  throw InternalError("ReadStageOf returned " + std::string(file->GetDescriptor()->full_name()));
}

}  // namespace orc::polars
