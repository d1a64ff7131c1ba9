#include "lib/rating/rated_polar.h"

#include <algorithm>
#include <cmath>

#include "lib/core/units.h"
#include "lib/rating/time_allowances.h"

namespace orc::rating {
namespace {

constexpr double kYieldRad = units::Radians(0.1);

}  // namespace

ContinuousPolar PolarOfRatedWind(const orc::v1::RatedWind& wind, double step_rad) {
  // A grid angle within 0.1 deg of an optimum yields to it (two knots so
  // close would make the spline swing), but the polar's last angle (180 deg,
  // where the DW180 allowance is asked) stays: a run optimum short of it by
  // less than that yields instead, its speed the same to well below the
  // published precision.
  const int n = wind.twa_rad_size();
  const double last = n ? wind.twa_rad(n - 1) : wind.run_twa_rad();
  const bool run_yields = wind.run_twa_rad() < last && last - wind.run_twa_rad() < kYieldRad;
  std::vector<PolarKnot> knots = {{wind.beat_twa_rad(), wind.beat_speed_ms()}};
  if (!run_yields) knots.push_back({wind.run_twa_rad(), wind.run_speed_ms()});
  for (int i = 0; i < n; ++i) {
    const double a = wind.twa_rad(i);
    const bool near_run = std::abs(a - wind.run_twa_rad()) < kYieldRad;
    if (std::abs(a - wind.beat_twa_rad()) < kYieldRad || (near_run && !(run_yields && i == n - 1)))
      continue;
    knots.push_back({a, wind.speed_ms(i)});
  }
  std::sort(knots.begin(), knots.end(),
            [](const PolarKnot& a, const PolarKnot& b) { return a.twa_rad < b.twa_rad; });
  return ContinuousPolar(knots, step_rad);
}

std::vector<WindAllowance> AllPurposeByWind(const orc::v1::RatingRules& rules,
                                            const orc::v1::Rated& rated) {
  const double step = units::Radians(rules.continuous_polar_step_deg());
  std::vector<WindAllowance> out;
  for (const auto& wind : rated.winds()) {
    out.push_back(
        {units::MsToKnots(wind.tws_ms()), AllPurposeAllowance(PolarOfRatedWind(wind, step))});
  }
  return out;
}

double GphOfRated(const orc::v1::RatingRules& rules, const orc::v1::Rated& rated) {
  return GeneralPurposeHandicap(rules.gph(), AllPurposeByWind(rules, rated));
}

}  // namespace orc::rating
