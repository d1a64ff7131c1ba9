// Dynamic Allowance against ORC's certificates: the feed publishes the DA
// of every certificate with the measures its ratios use (IMS L, sailing
// displacement, wetted surface, sail areas), so the credits of eq 3.20-3.22
// and the GPH ratio of 3.6.2 can be checked against it. The feed lacks the
// foretriangle, so BSA (mainsail + foretriangle) is taken as mainsail + jib,
// and its polars are the published points: the credits are applied to a
// spline through them (PolarFromAllowances) and GPH's 2 and 18 kt winds are
// filled in from 4 kt and from 16 and 20 kt. The published polar already
// holds the credit; taking it as uncredited changes the ratio only at second
// order. Cruiser/Racers with DA > 0 (those it was applied to).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "lib/core/units.h"
#include "lib/feed/import.h"
#include "lib/rating/dynamic_allowance.h"
#include "lib/rating/published_polar.h"
#include "lib/rating/single_numbers.h"
#include "lib/rating/time_allowances.h"
#include "lib/rules/rules.h"
#include "tests/rating/test_rules.h"
#include "tests/support/test_data.h"

namespace orc::rating {
namespace {

namespace fs = std::filesystem;
using units::Radians;

// CR of one wind with a speed factor applied along the polar.
template <class Factor>
double CreditedCr(const ContinuousPolar& polar, double beat_rad, double gybe_rad,
                  const Factor& factor) {
  std::vector<PolarKnot> knots;
  for (double a = beat_rad; a < gybe_rad - 1e-9; a += Radians(2)) {
    knots.push_back({a, polar.Speed(a) * factor(a)});
  }
  knots.push_back({gybe_rad, polar.Speed(gybe_rad) * factor(gybe_rad)});
  return AllPurposeAllowance(ContinuousPolar(knots, Radians(Rules().continuous_polar_step_deg())));
}

TEST(DaFeed, CreditsReproducePublishedDynamicAllowance) {
  SHARED_OR_SKIP(dir, "data/orc-feed-2026");
  const auto& rules = Rules();
  double sum = 0, sum_abs = 0;
  long n = 0, within = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    for (const auto& fc :
         feed::RunImport({entry.path().string()}, rules::DefaultRules()).certificates) {
      const auto& c = fc.certificate;
      const auto& d = c.data();
      if (c.identity().division() != "C" || !(d.dynamic_allowance_percent() > 0)) continue;
      if (!(d.wetted_surface_m2() > 0 && d.area_main_m2() > 0 && d.area_jib_m2() > 0)) continue;
      const double spinnaker = std::max(d.area_symmetric_m2(), d.area_asymmetric_m2());
      const DaMeasures m{d.imsl_m(),
                         d.sailing_displacement_kg() / units::kSeaWaterDensity,
                         d.wetted_surface_m2(),
                         d.area_main_m2() + d.area_jib_m2(),
                         d.area_main_m2() + spinnaker,
                         d.area_main_m2() + d.area_jib_m2()};
      const DaCreditField field(rules.da(), DaCredits(rules.da(), m));
      const auto& t = c.allowances();
      std::vector<WindAllowance> plain, credited;
      for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
        const double tws = t.wind_speed_kt(i);
        const double beat = Radians(t.beat_angle_deg(i)), gybe = Radians(t.gybe_angle_deg(i));
        const ContinuousPolar polar =
            PolarFromAllowances(t, i, Radians(rules.continuous_polar_step_deg()));
        const double u = CreditedCr(polar, beat, gybe, [](double) { return 1.0; });
        const double k = CreditedCr(polar, beat, gybe, [&](double a) {
          return 1 / (1 + field.At(tws, a, beat, gybe) / 100);
        });
        plain.push_back({tws, u});
        credited.push_back({tws, k});
        if (tws == 4) {  // 2 kt: half the speed at 4 kt, the same credit ratio
          plain.push_back({2, 2 * u});
          credited.push_back({2, 2 * k});
        }
        if (tws == 20) {  // 18 kt: between 16 and 20 kt on speed
          const size_t s16 = plain.size() - 2;
          plain.push_back({18, 2 / (1 / plain[s16].s_per_nm + 1 / u)});
          credited.push_back({18, 2 / (1 / credited[s16].s_per_nm + 1 / k)});
        }
      }
      const double da = 100 * (GeneralPurposeHandicap(rules.gph(), credited) /
                                   GeneralPurposeHandicap(rules.gph(), plain) -
                               1);
      const double error = da - d.dynamic_allowance_percent();
      sum += error;
      sum_abs += std::abs(error);
      within += std::abs(error) <= 0.05;
      ++n;
    }
  }
  ASSERT_GT(n, 300);
  const double mean = sum / double(n), mae = sum_abs / double(n);
  std::cout << n << " Cruiser/Racers with DA: mean DA error " << mean << " %, mean |error| " << mae
            << " %, within 0.05 %: " << 100.0 * double(within) / double(n) << " %\n";
  // The published DA is 0.01-0.72 %. With the rules' readings (vol^(2/3),
  // vol^(1/3), eq 3.22 as a sum, the volume term (TWS - 6)/14, TWS held to
  // 6..20 kt) measured: mean +0.033 %, mean |error| 0.043 %, 63 % within
  // 0.05 %; the text's TWS/20 gives mean +0.085 %, mean |error| 0.087 %.
  EXPECT_LT(std::abs(mean), 0.05);
  EXPECT_LT(mae, 0.06);
}

}  // namespace
}  // namespace orc::rating
