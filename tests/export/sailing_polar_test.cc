#include "lib/export/sailing_polar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/io/stage_file.h"
#include "tests/export/test_polars.h"
#include "tests/rating/synthetic_polar.h"
#include "tests/support/test_data.h"

namespace orc::polars {
namespace {

using units::Degrees;
using units::KnotsToMs;
using units::MsToKnots;
using units::Radians;

const WindCurve& At(const SailingPolar& p, double tws_kt) {
  for (const WindCurve& w : p.winds) {
    if (std::abs(MsToKnots(w.tws_ms()) - tws_kt) < 1e-9) return w;
  }
  throw std::runtime_error("no wind " + std::to_string(tws_kt));
}

bool HasPointAt(const WindCurve& w, const VmgPoint& o) {
  for (const SpeedPoint& p : w.points()) {
    if (p.twa_rad == o.twa_rad && p.speed_ms == o.speed_ms) return true;
  }
  return false;
}

// The VPP polar: the configurations' points below the beat, the best polar,
// the downwind configuration to 180, on the analytic speed function.
TEST(SailingPolar, VelocityPredictionFollowsTheSolvedSpeeds) {
  const SailingPolar p = testing::SyntheticVpp();
  ASSERT_EQ(p.winds.size(), 12u);
  EXPECT_EQ(p.source, PolarSource::kVelocityPrediction);
  EXPECT_EQ(p.label, "synthetic (VPP)");
  for (const WindCurve& w : p.winds) {
    const double tws = MsToKnots(w.tws_ms());
    EXPECT_NEAR(Degrees(w.first_twa_rad()), 30, 1e-9) << tws;  // configuration 0 from 30 deg
    EXPECT_NEAR(Degrees(w.last_twa_rad()), 180, 1e-9) << tws;
    EXPECT_TRUE(HasPointAt(w, w.beat())) << tws;
    EXPECT_TRUE(HasPointAt(w, w.run())) << tws;
    // A natural spline through points 2 deg apart on a smooth function:
    // within 0.5 % of it, and 0.002 kt where the speed is small (near 30 deg).
    for (double a = 31; a < 180; a += 1.3) {
      const double want = testing::SyntheticSpeedKt(tws, a);
      const SpeedSample s = w.Speed(Radians(a));
      EXPECT_EQ(s.basis, Basis::kData);
      EXPECT_NEAR(MsToKnots(s.speed_ms), want, 0.005 * want + 0.002)
          << tws << " kt, " << a << " deg";
    }
  }
  // Sails by configuration name: the genoa to windward, the spinnaker to leeward.
  const WindCurve& w = At(p, 12);
  EXPECT_EQ(w.points().front().sails, "main + genoa");
  EXPECT_EQ(w.points().back().sails, "main + symmetric spinnaker");
  // The courses from the polar: ILCWA and APHD, no GPH and CDL.
  EXPECT_EQ(p.allowances.wind_speed_kt_size(), 9);
  EXPECT_GT(p.scoring.windward_leeward().tod_s_per_nm(), 400);
  EXPECT_EQ(p.scoring.gph_s_per_nm(), 0);
  EXPECT_EQ(p.scoring.cdl_m(), 0);
}

// Outside the points the estimate never makes good more than the optimum:
// less VMG upwind of the first point, the same VMG downwind of the last, and
// it joins the curve at its end.
TEST(SailingPolar, EstimatesBeyondTheDataNeverBeatTheOptima) {
  const SailingPolar p = SailingPolarOf(testing::SyntheticCertificate(), "cert.pb");
  for (const WindCurve& w : p.winds) {
    const double tws = MsToKnots(w.tws_ms());
    const double first = w.first_twa_rad();
    EXPECT_NEAR(w.Speed(first - 1e-7).speed_ms, w.points().front().speed_ms, 1e-5) << tws;
    double last_vmg = 0;
    for (double a = Degrees(first) - 0.5; a > 0; a -= 0.5) {
      const SpeedSample s = w.Speed(Radians(a));
      EXPECT_EQ(s.basis, Basis::kEstimated);
      const double vmg = s.speed_ms * std::cos(Radians(a));
      EXPECT_LT(vmg, w.beat().vmg_ms()) << tws << " kt, " << a << " deg";
      if (last_vmg > 0) {
        EXPECT_LT(vmg, last_vmg) << tws << " kt, " << a << " deg";  // falling away
      }
      last_vmg = vmg;
    }
    // Every sampled speed's VMG at most the optimum's (to 1e-12 relative).
    for (double a = 1; a <= 180; a += 0.25) {
      const double v = w.Speed(Radians(a)).speed_ms, c = std::cos(Radians(a));
      const VmgPoint& o = c > 0 ? w.beat() : w.run();
      EXPECT_LE(v * std::abs(c), o.vmg_ms() * (1 + 1e-12)) << tws << " kt, " << a << " deg";
    }
  }
  // A curve ending short of 180 keeps its last VMG beyond it.
  const WindCurve short_curve(KnotsToMs(10), {{Radians(45), 3.0, ""}, {Radians(150), 3.2, ""}},
                              {Radians(45), 3.0}, {Radians(150), 3.2});
  const SpeedSample deeper = short_curve.Speed(Radians(170));
  EXPECT_EQ(deeper.basis, Basis::kEstimated);
  EXPECT_NEAR(deeper.speed_ms * std::cos(Radians(10)), 3.2 * std::cos(Radians(30)), 1e-12);
}

TEST(SailingPolar, CertificateUsesItsCurvesAndTable) {
  const orc::v1::Certificate c = testing::SyntheticCertificate();
  const SailingPolar p = SailingPolarOf(c, "cert.pb");
  EXPECT_EQ(p.source, PolarSource::kCertificate);
  EXPECT_EQ(p.label, "Synthetic \"Test\" GER 4711");
  const auto& t = c.allowances();
  ASSERT_EQ(p.winds.size(), size_t(t.wind_speed_kt_size()));
  for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
    const WindCurve& w = p.winds[i];
    // The optima as the table states them: angle and VMG.
    EXPECT_NEAR(Degrees(w.beat().twa_rad), t.beat_angle_deg(i), 1e-9);
    EXPECT_NEAR(3600 / MsToKnots(w.beat().vmg_ms()), t.beat_s_per_nm(i), 1e-9);
    EXPECT_NEAR(Degrees(w.run().twa_rad), t.gybe_angle_deg(i), 1e-9);
    EXPECT_NEAR(3600 / MsToKnots(w.run().vmg_ms()), t.run_s_per_nm(i), 1e-9);
    // The curve's points as printed (0.001 kt; one a hair past the optimum's
    // VMG, which is rounded to 0.1 s/NM, is held to it), and DW180 at 180.
    const orc::v1::PolarCurve& curve = c.polar(i);
    for (int k = 3; k + 1 < curve.twa_deg_size(); k += 7) {
      EXPECT_NEAR(MsToKnots(w.Speed(Radians(curve.twa_deg(k))).speed_ms), curve.speed_kt(k), 0.001);
    }
    EXPECT_EQ(Degrees(w.last_twa_rad()), 180);
    EXPECT_NEAR(3600 / MsToKnots(w.points().back().speed_ms), t.straight_line(2).s_per_nm(i), 1e-9);
  }
  EXPECT_EQ(p.scoring.gph_s_per_nm(), c.scoring().gph_s_per_nm());
}

// A published certificate: beat and gybe, the fixed angles between them (not
// those outside, which are VMC), the straight-line angles beyond the gybe.
TEST(SailingPolar, PublishedCertificateUsesItsPoints) {
  const orc::v1::Certificate c = testing::PublishedCertificate();
  const SailingPolar p = SailingPolarOf(c, "04140004VE8.pb");
  EXPECT_EQ(p.source, PolarSource::kPublished);
  const auto& t = c.allowances();
  for (int i = 0; i < t.wind_speed_kt_size(); ++i) {
    const WindCurve& w = p.winds[i];
    size_t expected = 2;
    for (const auto& row : t.fixed_angles()) {
      const double a = row.twa_deg();
      if (a > t.beat_angle_deg(i) + 0.1 && a < t.gybe_angle_deg(i) - 0.1) {
        ++expected;
        EXPECT_NEAR(MsToKnots(w.Speed(Radians(a)).speed_ms), 3600 / row.s_per_nm(i), 1e-9) << a;
      }
    }
    for (const auto& row : t.straight_line()) {
      if (row.twa_deg() > t.gybe_angle_deg(i) + 0.1) {
        ++expected;
        EXPECT_NEAR(MsToKnots(w.Speed(Radians(row.twa_deg())).speed_ms), 3600 / row.s_per_nm(i),
                    1e-9);
      }
    }
    EXPECT_EQ(w.points().size(), expected) << t.wind_speed_kt(i);
    EXPECT_EQ(w.first_twa_rad(), w.beat().twa_rad);
  }
}

TEST(SailingPolar, BadPolarsAreRefusedWithWhereAndWhat) {
  orc::v1::Polar polar = testing::SyntheticPolar();
  polar.mutable_winds(4)->set_speed_ms(7, -1);  // 10 kt
  try {
    SailingPolarOf(polar, testing::Rules(), "boat/polar.pb");
    FAIL() << "accepted a negative speed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("boat/polar.pb: 10 kt: boat speed -1.94"),
              std::string::npos)
        << e.what();
  }
  orc::v1::Certificate c = testing::PublishedCertificate();
  c.mutable_allowances()->set_beat_angle_deg(2, std::nan(""));
  EXPECT_THROW(SailingPolarOf(c, "c.pb"), InputError);
  orc::v1::Certificate empty;
  EXPECT_THROW(SailingPolarOf(empty, "c.pb"), InputError);
}

TEST(SailingPolar, ReadsEveryKindOfFileAndRefusesOthers) {
  const std::string dir = testing::TempDir("sailing_polar");
  orc::v1::Polar polar = testing::SyntheticPolar();
  io::WriteStage(dir + "/polar.pb", polar);
  orc::v1::Certificate c = testing::SyntheticCertificate();
  c.mutable_provenance()->set_schema("orc.v1.Certificate");
  c.mutable_provenance()->set_schema_major(1);
  io::WriteStage(dir + "/cert.json", c);
  EXPECT_EQ(ReadSailingPolar(dir + "/polar.pb", testing::Rules()).source,
            PolarSource::kVelocityPrediction);
  EXPECT_EQ(ReadSailingPolar(dir + "/cert.json", testing::Rules()).source,
            PolarSource::kCertificate);
  try {
    ReadSailingPolar(testing::FixturePath("rating/cr10_rating_hull.txtpb"), testing::Rules());
    FAIL() << "read a file of hull quantities as a polar";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cert.pb (orc.v1.Certificate)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace orc::polars
