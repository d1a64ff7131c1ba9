// Sysser 1 (Delft series parent hull) against its published hydrostatics,
// with the tolerances of ../shared/data/hulls/sysser01/README.md.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/lpp/lpp.h"
#include "lib/offsets/off_parser.h"
#include "lib/rules/rules.h"
#include "tests/support/test_data.h"

namespace orc::lpp {
namespace {

orc::v1::Hull Sysser(const std::string& path) {
  std::vector<std::string> warnings;
  return orc::offsets::ParseOffsetFile(ReadFileBytes(path), path, &warnings);
}

double Rel(double value, double published) { return (value - published) / published; }

void ExpectPublished(const orc::v1::Hydrostatics& h) {
  // Published at the DWL, full scale (README): volume, Aw and Ax within
  // 0.3 %, LCB and LCF from mid-LWL (negative aft) within 0.2 % of LWL, the
  // wetted area about 2 % above (the 2012 surface is 2.1 % larger), BWL
  // about 1.1 % above.
  EXPECT_LT(std::fabs(Rel(h.volume_m3(), 9.1830)), 0.003) << h.volume_m3();
  EXPECT_LT(std::fabs(Rel(h.waterplane_area_m2(), 21.819)), 0.003) << h.waterplane_area_m2();
  EXPECT_LT(std::fabs(Rel(h.ams1_m2(), 1.6270)), 0.003) << h.ams1_m2();
  const double mid = 0.5 * (h.x_waterline_forward_m() + h.x_waterline_aft_m());
  EXPECT_LT(std::fabs(-(h.lcb_m() - mid) - (-0.2290)), 0.002 * 10.0) << h.lcb_m() - mid;
  EXPECT_LT(std::fabs(-(h.lcf_m() - mid) - (-0.3330)), 0.002 * 10.0) << h.lcf_m() - mid;
  EXPECT_GT(Rel(h.wetted_area_canoe_m2(), 25.099), 0.01) << h.wetted_area_canoe_m2();
  EXPECT_LT(Rel(h.wetted_area_canoe_m2(), 25.099), 0.03) << h.wetted_area_canoe_m2();
  EXPECT_GT(Rel(h.bwl_m(), 3.170), 0.005) << h.bwl_m();
  EXPECT_LT(Rel(h.bwl_m(), 3.170), 0.017) << h.bwl_m();
  EXPECT_LT(std::fabs(Rel(h.tc_m(), 0.7940)), 0.003) << h.tc_m();
  // Not a stated tolerance: the waterline ends found on this file's profile
  // give 10.05 m for the published 10.00.
  EXPECT_LT(std::fabs(Rel(h.lwl_m(), 10.0)), 0.01) << h.lwl_m();
  EXPECT_EQ(h.appendage_volume_m3(), 0.0);  // a bare canoe body: nothing stripped
}

TEST(Sysser1, MeasurementTrimAtTheDwlMatchesThePublishedTable) {
  SHARED_OR_SKIP(path, "data/hulls/sysser01/SYSSER01_fullscale.off");
  const LppResult r =
      RunLpp(Sysser(path), path, LppInputs{}, LppOptions{}, orc::rules::DefaultRules().rules.lpp());
  ExpectPublished(r.lpp.measurement_trim());
  EXPECT_EQ(r.lpp.appendages_size(), 0);
}

TEST(Sysser1, TheFileFreeboardsFloatItAtTheDwl) {
  // Its trailer gives 1.194 m fore and aft: the sheer is at Z 1193.89 mm.
  SHARED_OR_SKIP(path, "data/hulls/sysser01/SYSSER01_fullscale.off");
  LppInputs in;
  in.defaults = false;
  in.source = "sysser01 freeboards";
  in.freeboard_forward_m = in.freeboard_aft_m = 1.19389;
  LppOptions o;
  o.heel_table_rad.clear();
  for (int d = 0; d <= 30; ++d) o.heel_table_rad.push_back(units::Radians(d));
  const LppResult r = RunLpp(Sysser(path), path, in, o, orc::rules::DefaultRules().rules.lpp());
  EXPECT_NEAR(r.lpp.measurement_trim().plane().height_m(), 0.0, 1e-9);
  EXPECT_NEAR(r.lpp.measurement_trim().plane().slope(), 0.0, 1e-12);
  ExpectPublished(r.lpp.measurement_trim());
  // Heeled degree by degree, its length falls smoothly: the end zones of the
  // quadrature move with the waterline ends and blend as a station wets or
  // dries, so LSM1's slope changes by less than 6 mm/deg at a time (it
  // jumped by 3 to 5 cm with the end interval left to Simpson's rule); the
  // curvature itself is about 0.7 mm/deg^2.
  const auto& t = r.lpp.heel_table();
  for (int i = 2; i < t.size(); ++i) {
    const double d1 = t[i - 1].lengths().lsm1_m() - t[i - 2].lengths().lsm1_m();
    const double d2 = t[i].lengths().lsm1_m() - t[i - 1].lengths().lsm1_m();
    EXPECT_LT(std::fabs(d2 - d1), 0.006) << "at row " << i;
  }
}

}  // namespace
}  // namespace orc::lpp

namespace orc::lpp {
namespace {

TEST(Sysser1, IntegrationConvergesWithStationSpacingHalved) {
  // Every fourth, every second and every station of the 41: the changes in
  // volume, waterplane and wetted area shrink at least fourfold (volume) or
  // twofold per halving, the sign of a converging integration.
  SHARED_OR_SKIP(path, "data/hulls/sysser01/SYSSER01_fullscale.off");
  const orc::v1::Hull full = Sysser(path);
  const auto& rules = orc::rules::DefaultRules().rules.lpp();
  std::vector<orc::v1::Hydrostatics> h;
  for (int keep : {4, 2, 1}) {
    orc::v1::Hull hull = full;
    hull.clear_stations();
    for (int i = 0; i < full.stations_size(); ++i) {
      if (i % keep == 0 || i + 1 == full.stations_size()) *hull.add_stations() = full.stations(i);
    }
    hull.mutable_header()->set_nst(hull.stations_size());
    h.push_back(RunLpp(hull, path, LppInputs{}, LppOptions{}, rules).lpp.measurement_trim());
  }
  auto shrinks = [&](double (orc::v1::Hydrostatics::*f)() const, double factor) {
    const double d1 = std::fabs((h[1].*f)() - (h[0].*f)()),
                 d2 = std::fabs((h[2].*f)() - (h[1].*f)());
    EXPECT_LT(d2 * factor, d1) << d1 << " then " << d2;
  };
  shrinks(&orc::v1::Hydrostatics::volume_m3, 4);
  shrinks(&orc::v1::Hydrostatics::waterplane_area_m2, 2);
  shrinks(&orc::v1::Hydrostatics::wetted_area_canoe_m2, 2);
  shrinks(&orc::v1::Hydrostatics::lwl_m, 2);
}

}  // namespace
}  // namespace orc::lpp
