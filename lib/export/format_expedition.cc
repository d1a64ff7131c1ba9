// Expedition's polar text (also read by most instrument systems): a comment
// line starting with '!', then one line per true wind speed: TWS, then pairs
// of TWA and boat speed in increasing angle, tab-separated. Each line starts
// with the pair 0, 0 (no speed head to wind) and holds that wind's beat and
// run optima among its fixed angles, only where the polar has data.
#include <algorithm>

#include "lib/core/units.h"
#include "lib/export/polar_formats.h"

namespace orc::polars {

std::string ExpeditionPolar(const SailingPolar& polar, const std::vector<double>& angles_deg,
                            const std::string& heading) {
  std::string out = "!Expedition polar - " + heading + "\n";
  for (const WindCurve& w : polar.winds) {
    std::vector<std::pair<double, double>> pairs = {{w.beat().twa_rad, w.beat().speed_ms},
                                                    {w.run().twa_rad, w.run().speed_ms}};
    for (double a : angles_deg) {
      const double twa = units::Radians(a);
      const SpeedSample s = w.Speed(twa);
      // A fixed angle printing like an optimum's gives way to it: a reader
      // would see two speeds at one angle.
      const std::string printed = Trimmed(a, kAngleDecimals);
      const bool same = printed == Trimmed(units::Degrees(w.beat().twa_rad), kAngleDecimals) ||
                        printed == Trimmed(units::Degrees(w.run().twa_rad), kAngleDecimals);
      if (s.basis == Basis::kData && !same) pairs.push_back({twa, s.speed_ms});
    }
    std::sort(pairs.begin(), pairs.end());
    out += Trimmed(units::MsToKnots(w.tws_ms()), kSpeedDecimals) + "\t0\t0";
    for (const auto& [twa, v] : pairs) {
      out += '\t';
      out += Trimmed(units::Degrees(twa), kAngleDecimals);
      out += '\t';
      out += Trimmed(units::MsToKnots(v), kSpeedDecimals);
    }
    out += "\n";
  }
  return out;
}

}  // namespace orc::polars
