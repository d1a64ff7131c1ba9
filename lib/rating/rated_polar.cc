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
  std::vector<PolarKnot> knots = {{wind.beat_twa_rad(), wind.beat_speed_ms()},
                                  {wind.run_twa_rad(), wind.run_speed_ms()}};
  for (int i = 0; i < wind.twa_rad_size(); ++i) {
    const double a = wind.twa_rad(i);
    if (std::abs(a - wind.beat_twa_rad()) < kYieldRad ||
        std::abs(a - wind.run_twa_rad()) < kYieldRad) {
      continue;
    }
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
