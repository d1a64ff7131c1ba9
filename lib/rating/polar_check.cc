#include "lib/rating/polar_check.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <span>

#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/rating/best_curve.h"
#include "lib/rating/single_numbers.h"

namespace orc::rating {
namespace {

constexpr double kWindToleranceKt = 1e-6;
constexpr double kAngleSlackRad = 1e-9;
// A VMG optimum found a hair beyond a grid angle (vpp-solve: the run at 2 kt
// at 138.000028 deg after 136) still leaves a step the rule's width.
constexpr double kStepSlackDeg = 1e-3;

std::string Degrees(double rad) {
  return FormatNumber(std::round(units::Degrees(rad) * 1e6) / 1e6);
}

// One wind of a polar or of a rated polar, as the checks see it.
struct CurveView {
  double tws_ms;
  std::span<const double> twa_rad;
  std::span<const double> speed_ms;
  std::span<const int32_t> configuration;
  double beat_twa_rad, beat_speed_ms, run_twa_rad, run_speed_ms;
};

template <class T>
std::span<const T> Span(const google::protobuf::RepeatedField<T>& row) {
  return {row.data(), size_t(row.size())};
}

// end_rad: the last angle of the curve as rated (a polar's best curve
// continued with configuration points, BestCurveOf).
void CheckCurve(const CurveView& wind, double end_rad, double previous_tws_ms, int configurations,
                const orc::v1::RatingRules& rules, const std::string& at,
                const std::function<void(const std::string&, const std::string&)>& fail) {
  const double max_step = units::Radians(rules.polar_max_angle_step_deg() + kStepSlackDeg);
  double last_straight = 0;
  for (double a : rules.straight_line_angles_deg()) last_straight = std::max(last_straight, a);
  if (!(wind.tws_ms > 0) || wind.tws_ms <= previous_tws_ms) {
    fail(at, "wind speeds not positive and increasing");
  }
  const int n = int(wind.twa_rad.size());
  if (n < 2 || wind.speed_ms.size() != size_t(n) ||
      (!wind.configuration.empty() && wind.configuration.size() != size_t(n))) {
    fail(at, std::to_string(n) + " angles, " + std::to_string(wind.speed_ms.size()) + " speeds, " +
                 std::to_string(wind.configuration.size()) +
                 " configurations — expected at least two angles with one speed (and one "
                 "configuration) each");
  }
  for (int i = 0; i < n; ++i) {
    const double a = wind.twa_rad[size_t(i)], v = wind.speed_ms[size_t(i)];
    const std::string pt = at + ": twa_rad[" + std::to_string(i) + "]";
    if (!(a > 0 && a <= units::kPi + kAngleSlackRad))
      fail(pt, Degrees(a) + " deg — expected (0, 180]");
    if (i > 0 && !(a > wind.twa_rad[size_t(i) - 1]))
      fail(pt, "not increasing — expected a strictly increasing grid");
    if (i > 0 && a - wind.twa_rad[size_t(i) - 1] > max_step) {
      fail(pt, "step of " + Degrees(a - wind.twa_rad[size_t(i) - 1]) + " deg — expected " +
                   FormatNumber(rules.polar_max_angle_step_deg()) + " deg or finer");
    }
    if (!(v > 0) || !std::isfinite(v)) {
      fail(at + ": speed_ms[" + std::to_string(i) + "]",
           FormatNumber(v) + " — expected a positive speed");
    }
    if (wind.configuration.size() != 0 &&
        (wind.configuration[size_t(i)] < 0 || wind.configuration[size_t(i)] >= configurations)) {
      fail(at + ": configuration[" + std::to_string(i) + "]",
           std::to_string(wind.configuration[size_t(i)]) + " — expected an index into the " +
               std::to_string(configurations) + " configurations");
    }
  }
  if (end_rad < units::Radians(last_straight) - kAngleSlackRad) {
    fail(at, "the polar (best curve and converged configuration points) ends at " +
                 Degrees(end_rad) + " deg — expected it to reach " + FormatNumber(last_straight) +
                 " deg (straight-line allowance DW" + FormatNumber(last_straight) + ")");
  }
  if (!(wind.beat_speed_ms > 0 && std::isfinite(wind.beat_speed_ms) && wind.beat_twa_rad > 0 &&
        wind.beat_twa_rad < units::kPi / 2 &&
        wind.beat_twa_rad >= wind.twa_rad[0] - kAngleSlackRad)) {
    fail(at + ": beat",
         "at " + Degrees(wind.beat_twa_rad) + " deg, " + FormatNumber(wind.beat_speed_ms) +
             " m/s — expected a positive speed at an angle below 90 deg within the grid");
  }
  if (!(wind.run_speed_ms > 0 && std::isfinite(wind.run_speed_ms) &&
        wind.run_twa_rad > units::kPi / 2 &&
        wind.run_twa_rad <= wind.twa_rad[size_t(n) - 1] + kAngleSlackRad)) {
    fail(at + ": run",
         "at " + Degrees(wind.run_twa_rad) + " deg, " + FormatNumber(wind.run_speed_ms) +
             " m/s — expected a positive speed at an angle above 90 deg within the grid");
  }
}

std::string WindName(int i, double tws_ms) {
  return "winds[" + std::to_string(i) + "] (" +
         FormatNumber(std::round(units::MsToKnots(tws_ms) * 1000) / 1000) + " kt)";
}

// Every wind the certificate table and GPH need.
template <class Winds>
void CheckWinds(const Winds& winds, const orc::v1::RatingRules& rules,
                const std::function<void(const std::string&, const std::string&)>& fail) {
  std::vector<double> needed(rules.certificate_wind_speeds_kt().begin(),
                             rules.certificate_wind_speeds_kt().end());
  for (double w : GphWinds(rules.gph())) needed.push_back(w);
  for (double w : needed) {
    bool found = false;
    for (const auto& wind : winds) {
      found = found || std::abs(units::MsToKnots(wind.tws_ms()) - w) < kWindToleranceKt;
    }
    if (!found) {
      fail("winds", "no " + FormatNumber(w) +
                        " kt — expected every wind of the certificate table " +
                        "(4..24 kt) and of GPH's wind averaging (2..20 kt, 8.1.2)");
    }
  }
}

}  // namespace

std::vector<std::string> CheckPolar(const orc::v1::Polar& polar, const orc::v1::RatingRules& rules,
                                    const std::string& path) {
  auto fail = [&](const std::string& where, const std::string& what) {
    throw InputError(path, 0, where + ": " + what);
  };
  if (polar.winds().empty()) fail("winds", "none — expected the solved polar of every wind speed");
  std::vector<std::string> warnings;
  for (int w = 0; w < polar.winds_size(); ++w) {
    const auto& wind = polar.winds(w);
    const std::string at = WindName(w, wind.tws_ms());
    const BestCurve best = BestCurveOf(wind);
    CheckCurve({wind.tws_ms(), Span(wind.twa_rad()), Span(wind.speed_ms()),
                Span(wind.configuration()), wind.beat().twa_rad(), wind.beat().speed_ms(),
                wind.run().twa_rad(), wind.run().speed_ms()},
               best.twa_rad.empty() ? 0 : best.twa_rad.back(),
               w > 0 ? polar.winds(w - 1).tws_ms() : 0, polar.configurations_size(), rules, at,
               fail);
    int unconverged = 0;
    for (const auto& c : wind.configurations()) {
      for (const auto& p : c.points()) unconverged += !p.converged();
    }
    if (unconverged > 0) {
      warnings.push_back(path + ": " + at + ": " + std::to_string(unconverged) +
                         " solver points did not converge (marked in the polar)");
    }
  }
  CheckWinds(polar.winds(), rules, fail);
  return warnings;
}

void CheckRated(const orc::v1::Rated& rated, const orc::v1::RatingRules& rules,
                const std::string& path) {
  auto fail = [&](const std::string& where, const std::string& what) {
    throw InputError(path, 0, where + ": " + what);
  };
  if (rated.winds().empty()) fail("winds", "none — expected the rated polar of every wind speed");
  for (int w = 0; w < rated.winds_size(); ++w) {
    const auto& wind = rated.winds(w);
    CheckCurve(
        {wind.tws_ms(), Span(wind.twa_rad()), Span(wind.speed_ms()), Span(wind.configuration()),
         wind.beat_twa_rad(), wind.beat_speed_ms(), wind.run_twa_rad(), wind.run_speed_ms()},
        wind.twa_rad().empty() ? 0 : wind.twa_rad(wind.twa_rad_size() - 1),
        w > 0 ? rated.winds(w - 1).tws_ms() : 0, rated.configuration_names_size(), rules,
        WindName(w, wind.tws_ms()), fail);
  }
  CheckWinds(rated.winds(), rules, fail);
}

}  // namespace orc::rating
