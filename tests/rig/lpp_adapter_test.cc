#include "lib/rig/lpp_adapter.h"

#include <gtest/gtest.h>

#include "lib/core/error.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "proto/hull.pb.h"
#include "proto/lpp.pb.h"
#include "tests/support/test_data.h"

namespace orc::rig {
namespace {

orc::v1::Lpp SmallLpp() {
  orc::v1::Lpp lpp;
  io::ProvenanceBuilder(*orc::v1::Lpp::descriptor(), "test").StampInto(&lpp);
  auto* hull = lpp.mutable_hull();
  hull->set_loa_m(10);
  hull->set_bmax_m(3.3);
  hull->set_hbi_m(0.85);
  for (auto [x, z] :
       {std::pair{0.0, 1.1}, std::pair{8.0, 0.9}, std::pair{8.0, 0.9}, std::pair{10.0, 0.8}}) {
    auto* p = hull->add_sheer();
    p->set_x_m(x);
    p->set_height_sailing_m(z);
  }
  lpp.mutable_sailing_trim()->mutable_lengths()->set_lsm1_m(9.26);
  lpp.mutable_sailing_trim()->set_freeboard_average_m(0.906);
  lpp.mutable_sailing_trim()->set_hull_side_area_m2(9.06);
  lpp.mutable_stability()->set_rm25_nm(23278);
  lpp.mutable_stability()->mutable_crew()->set_carm_m(1.656);
  lpp.mutable_sailing_trim_weights()->set_crew_default_kg(601.4);
  return lpp;
}

TEST(LppAdapter, TakesRiganalsHullQuantitiesFromLpp) {
  const std::string path = orc::testing::TempDir("lpp") + "/lpp.pb";
  io::WriteStage(path, SmallLpp());
  const LoadedHullInputs loaded = ReadHullInputs(path, 9.0);
  EXPECT_EQ(loaded.schema, "orc.v1.Lpp");
  const HullInputs& h = loaded.hull;
  EXPECT_EQ(h.hbi_m, 0.85);
  EXPECT_NEAR(h.hbiy_m, 0.85, 1e-12);  // sheer at the mizzen, between 0.9 at 8 m and 0.8 at 10 m
  EXPECT_EQ(h.loa_m, 10);
  EXPECT_EQ(h.lsm1_m, 9.26);
  EXPECT_EQ(h.bmax_m, 3.3);
  EXPECT_EQ(h.fbav_m, 0.906);
  EXPECT_EQ(h.hsa0_m2, 9.06);
  EXPECT_EQ(h.rm25_nm, 23278);
  EXPECT_EQ(h.crew_arm_m, 1.656);
  EXPECT_EQ(h.default_crew_weight_kg, 601.4);
  EXPECT_EQ(ReadHullInputs(path).hull.hbiy_m, 0.0);  // no mizzen
}

TEST(LppAdapter, RefusesAnotherStage) {
  const std::string path = orc::testing::TempDir("other") + "/hull.pb";
  orc::v1::Hull hull;
  io::ProvenanceBuilder(*orc::v1::Hull::descriptor(), "test").StampInto(&hull);
  io::WriteStage(path, hull);
  try {
    ReadHullInputs(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected lpp.pb"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orc::rig
