#include "lib/export/polar_grid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "tests/export/test_polars.h"

namespace orc::polars {
namespace {

using units::Degrees;
using units::MsToKnots;
using units::Radians;

// The best VMG a program interpolating linearly between the rows of one
// column finds upwind (side 1) or downwind (side -1), on a 0.01 deg scan.
double InterpolatedBestVmg(const PolarGrid& g, size_t column, int side) {
  double best = 0;
  for (size_t r = 0; r + 1 < g.twa_rad.size(); ++r) {
    const double a0 = g.twa_rad[r], a1 = g.twa_rad[r + 1];
    const double v0 = g.cells[r][column].speed_ms, v1 = g.cells[r + 1][column].speed_ms;
    for (double a = a0; a <= a1; a += Radians(0.01)) {
      const double v = v0 + (v1 - v0) * (a - a0) / (a1 - a0);
      best = std::max(best, side * v * std::cos(a));
    }
  }
  return best;
}

TEST(PolarGrid, RowsAtTenthsWithTheOptima) {
  const SailingPolar p = SailingPolarOf(testing::SyntheticCertificate(), "cert.pb");
  const PolarGrid fixed = GridOf(p, {{52, 60, 75.04, 90, 110, 120, 135, 150}, false});
  ASSERT_EQ(fixed.twa_rad.size(), 8u);
  EXPECT_DOUBLE_EQ(Degrees(fixed.twa_rad[2]), 75.0);
  const PolarGrid with = GridOf(p, {{52, 60, 75, 90, 110, 120, 135, 150}, true});
  for (size_t k = 0; k < p.winds.size(); ++k) {
    for (const VmgPoint& o : {p.winds[k].beat(), p.winds[k].run()}) {
      const double tenth = std::round(Degrees(o.twa_rad) * 10) / 10;
      bool found = false;
      for (double a : with.twa_rad) found = found || std::abs(Degrees(a) - tenth) < 1e-9;
      EXPECT_TRUE(found) << Degrees(o.twa_rad);
    }
  }
  for (size_t r = 1; r < with.twa_rad.size(); ++r) EXPECT_GT(with.twa_rad[r], with.twa_rad[r - 1]);
  // Rows where no wind has data are left out: nothing below the beat angles.
  const PolarGrid low = GridOf(p, {{10, 20, 90}, false});
  ASSERT_EQ(low.twa_rad.size(), 1u);
  EXPECT_EQ(low.cells[0][0].basis, Basis::kData);
}

// The point of the optimum rows: interpolating between the rows, a routing
// program meets each wind's beat and run VMG (to the 0.05 deg the row's
// angle is rounded by: 1e-5 relative), where the fixed angles alone miss
// the optimum. No row beats it; between rows a straight line in speed
// bulges past a curve of constant VMG (v = VMG / |cos TWA|, convex) by at
// most f''h^2/8 = (1 + sin^2)/cos^2 x h^2/8 of it, 0.25 % for rows 5 deg
// apart near 40 and 140 deg: the bound of the interpolated VMG.
TEST(PolarGrid, InterpolationMeetsTheOptimaAndNeverBeatsThem) {
  for (const SailingPolar& p :
       {SailingPolarOf(testing::SyntheticCertificate(), "cert.pb"),
        SailingPolarOf(testing::PublishedCertificate(), "feed.pb"), testing::SyntheticVpp()}) {
    const PolarGrid with = GridOf(p, {DefaultAngles(), true});
    const PolarGrid without = GridOf(p, {{52, 60, 75, 90, 110, 120, 135, 150, 165, 180}, false});
    double worst_miss = 0;
    for (size_t k = 0; k < p.winds.size(); ++k) {
      const WindCurve& w = p.winds[k];
      const double tws = MsToKnots(w.tws_ms());
      const double beat = InterpolatedBestVmg(with, k, 1), run = InterpolatedBestVmg(with, k, -1);
      EXPECT_GE(beat, w.beat().vmg_ms() * (1 - 1e-5)) << p.label << " " << tws;
      EXPECT_LE(beat, w.beat().vmg_ms() * 1.0025) << p.label << " " << tws;
      EXPECT_GE(run, w.run().vmg_ms() * (1 - 1e-5)) << p.label << " " << tws;
      EXPECT_LE(run, w.run().vmg_ms() * 1.0025) << p.label << " " << tws;
      for (size_t r = 0; r < with.twa_rad.size(); ++r) {
        const double c = std::cos(with.twa_rad[r]);
        const VmgPoint& o = c > 0 ? w.beat() : w.run();
        EXPECT_LE(with.cells[r][k].speed_ms * std::abs(c), o.vmg_ms() * (1 + 1e-12));
      }
      worst_miss = std::max(worst_miss, 1 - InterpolatedBestVmg(without, k, 1) / w.beat().vmg_ms());
    }
    // Without them the beat is cut short by several per cent somewhere.
    EXPECT_GT(worst_miss, 0.03) << p.label;
  }
}

TEST(PolarGrid, OptionsAreChecked) {
  std::string why;
  EXPECT_FALSE((GridOptions{{60, 52}, false}.IsValid(&why)));
  EXPECT_EQ(why, "angle 52 deg after 60 — expected increasing angles");
  EXPECT_FALSE((GridOptions{{0, 52}, false}.IsValid(&why)));
  EXPECT_FALSE((GridOptions{{}, false}.IsValid(&why)));
  EXPECT_TRUE((GridOptions{{}, true}.IsValid(&why)));
  EXPECT_THROW(GridOf(testing::SyntheticVpp(), {{190}, false}), InputError);
}

}  // namespace
}  // namespace orc::polars
