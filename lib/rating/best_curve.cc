#include "lib/rating/best_curve.h"

#include <cmath>
#include <map>

namespace orc::rating {
namespace {

constexpr double kSameCurveAngleRad = 1e-6;

}  // namespace

BestCurve BestCurveOf(const orc::v1::WindPolar& wind) {
  BestCurve curve;
  const int n = wind.twa_rad_size();
  const double last = n ? wind.twa_rad(n - 1) : 0;
  // The fastest converged configuration point at each angle past the best polar.
  struct Point {
    double twa, speed;
    int configuration;
  };
  std::map<long, Point> outside;  // by angle in steps of kSameCurveAngleRad
  for (const auto& c : wind.configurations()) {
    for (const auto& p : c.points()) {
      const double a = p.twa_rad();
      if (!p.converged() || !(p.speed_ms() > 0) || !std::isfinite(p.speed_ms())) continue;
      if (n && a < last + kSameCurveAngleRad) continue;
      const long key = std::lround(a / kSameCurveAngleRad);
      auto it = outside.find(key);
      if (it == outside.end() || p.speed_ms() > it->second.speed) {
        outside[key] = {a, p.speed_ms(), c.configuration()};
      }
    }
  }
  auto add = [&](double a, double v, int config) {
    curve.twa_rad.push_back(a);
    curve.speed_ms.push_back(v);
    curve.configuration.push_back(config);
  };
  for (int i = 0; i < n; ++i) {
    add(wind.twa_rad(i), wind.speed_ms(i),
        i < wind.configuration_size() ? wind.configuration(i) : -1);
  }
  for (const auto& [key, p] : outside) {
    if (!n || p.twa > last) add(p.twa, p.speed, p.configuration);
  }
  return curve;
}

}  // namespace orc::rating
