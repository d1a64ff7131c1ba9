#include <gtest/gtest.h>

#include "lib/certificate/certify_input.h"
#include "lib/core/error.h"
#include "lib/io/stage_file.h"
#include "lib/rating/da_nmp_input.h"
#include "lib/rating/rating_hull.h"
#include "proto/lpp.pb.h"
#include "proto/rated.pb.h"
#include "tests/rating/synthetic_polar.h"
#include "tests/support/test_data.h"

namespace orc::rating {
namespace {

orc::v1::RatingHullInputs Inputs() {
  orc::v1::RatingHullInputs in;
  in.mutable_provenance()->set_schema("orc.v1.RatingHullInputs");
  in.mutable_provenance()->set_schema_major(1);
  in.set_loa_m(10);
  in.set_imsl_m(8.6);
  in.set_draft_m(1.9);
  in.set_max_beam_m(3.35);
  in.set_displacement_kg(4900);
  in.set_sailing_displacement_kg(5550);
  in.set_sailing_volume_m3(5.4);
  in.set_wetted_surface_m2(24.5);
  return in;
}

TEST(RatingHull, ReadsRatingHullInputsAndLpp) {
  const std::string dir = orc::testing::TempDir("hull");
  io::WriteStage(dir + "/hull.txtpb", Inputs());
  EXPECT_EQ(ReadRatingHull(dir + "/hull.txtpb").hull.imsl_m, 8.6);
  EXPECT_TRUE(ReadRatingHull(dir + "/hull.txtpb").lpp == nullptr);

  orc::v1::Lpp lpp;
  lpp.mutable_provenance()->set_schema("orc.v1.Lpp");
  lpp.mutable_provenance()->set_schema_major(1);
  lpp.mutable_hull()->set_loa_m(10);
  lpp.mutable_hull()->set_bmax_m(3.3);
  lpp.mutable_measurement_trim()->set_tmax_m(1.9);
  lpp.mutable_measurement_trim()->set_displacement_kg(4600);
  auto* s = lpp.mutable_sailing_trim();
  s->set_displacement_kg(5400);
  s->set_volume_m3(5.27);
  s->set_wetted_area_canoe_m2(20.3);
  s->set_wetted_area_appendages_m2(3.9);
  s->mutable_lengths()->set_imsl_m(9.05);
  lpp.mutable_sailing_trim_weights()->set_crew_default_kg(601);
  io::WriteStage(dir + "/lpp.pb", lpp);
  const LoadedRatingHull loaded = ReadRatingHull(dir + "/lpp.pb");
  ASSERT_TRUE(loaded.lpp != nullptr);  // kept whole for the certificate
  EXPECT_EQ(loaded.lpp->sailing_trim_weights().crew_default_kg(), 601);
  const RatingHull& h = loaded.hull;
  EXPECT_EQ(h.imsl_m, 9.05);
  EXPECT_EQ(h.sailing_volume_m3, 5.27);
  EXPECT_NEAR(h.wetted_surface_m2, 24.2, 1e-12);  // hull and appendages
  EXPECT_EQ(h.default_crew_weight_kg, 601);
  EXPECT_EQ(h.draft_m, 1.9);
}

TEST(RatingHull, OtherSchemaOrBadQuantityIsNamed) {
  const std::string dir = orc::testing::TempDir("hull");
  io::WriteStage(dir + "/polar.pb", orc::testing::SyntheticPolar());
  try {
    ReadRatingHull(dir + "/polar.pb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "expected lpp.pb (orc.v1.Lpp) or a file of hull inputs for the rating "
                  "(orc.v1.RatingHullInputs), got a polar file (orc.v1.Polar)"),
              std::string::npos)
        << e.what();
  }
  orc::v1::RatingHullInputs in = Inputs();
  in.set_sailing_volume_m3(0);
  io::WriteStage(dir + "/bad.txtpb", in);
  try {
    ReadRatingHull(dir + "/bad.txtpb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sailing_volume_m3: 0"), std::string::npos) << e.what();
  }
}

TEST(RatingInputs, AdaptersTakeTheFieldsTheyDocument) {
  orc::v1::Boat boat;
  auto* id = boat.mutable_identity();
  id->set_name("Cirrus");
  id->set_sail_number("GER 1010");
  id->set_nation("GER");
  id->set_division(orc::v1::DIVISION_CRUISER_RACER);
  id->set_cruiser_racer_appendix1(true);
  id->mutable_age_date()->set_year(2019);
  id->mutable_age_date()->set_month(4);
  id->set_owner("C. Owner");
  id->set_club("Kieler Yacht-Club");
  id->set_certificate_type(orc::v1::CERTIFICATE_TYPE_CLUB);
  orc::v1::RigAnalysis rig;
  rig.mutable_non_manual_power()->set_sheets(true);
  auto* areas = rig.mutable_rated_areas();
  areas->set_beating_m2(65.7);
  areas->set_running_m2(105);
  areas->set_main_foretriangle_m2(54.8);
  areas->set_main_m2(29.5);
  areas->set_main_measured_m2(29.07);
  areas->set_jib_m2(36.2);
  areas->set_symmetric_m2(75.5);
  rig.mutable_rs()->set_percent(0.127);
  auto* item = rig.mutable_rs()->add_items();
  item->set_feature("backstay_adjustable");
  item->set_percent(0.127);
  RatingHull hull;
  hull.loa_m = 10;
  hull.imsl_m = 9.05;
  hull.sailing_volume_m3 = 5.27;
  hull.wetted_surface_m2 = 24.2;
  hull.default_crew_weight_kg = 601;

  const DaNmpInput da = DaNmpInputOf(boat, rig, hull);
  EXPECT_EQ(da.division, orc::v1::DIVISION_CRUISER_RACER);
  EXPECT_TRUE(da.cruiser_racer_appendix1);
  EXPECT_EQ(da.age_year, 2019);
  EXPECT_FALSE(da.nmp_rig);
  EXPECT_TRUE(da.nmp_sheets);
  EXPECT_EQ(da.beating_sail_area_m2, 65.7);
  EXPECT_EQ(da.running_sail_area_m2, 105);
  EXPECT_EQ(da.main_foretriangle_area_m2, 54.8);
  EXPECT_EQ(da.volume_m3, 5.27);
  EXPECT_EQ(da.rs_percent, 0.127);
  ASSERT_EQ(da.rs_items.size(), 1u);
  EXPECT_EQ(da.rs_items[0].id(), "backstay_adjustable");

  const certificate::CertifyInput c = certificate::CertifyInputOf(boat, rig, hull, nullptr);
  EXPECT_EQ(c.yacht_name, "Cirrus");
  EXPECT_EQ(c.owner, "C. Owner");
  EXPECT_EQ(c.club, "Kieler Yacht-Club");
  EXPECT_EQ(c.age_month, 4);
  EXPECT_FALSE(c.crew_weight_declared);
  EXPECT_EQ(c.default_crew_weight_kg, 601);
  EXPECT_FALSE(c.hull_from_lpp);
  EXPECT_EQ(c.cert_type, "CLUB");
  EXPECT_EQ(c.division, "C");
  EXPECT_EQ(c.crew_weight_kg, 601);  // no declared crew weight: the default
  EXPECT_EQ(c.area_main_m2, 29.07);  // the measured area (rig.pb footnote 6)
  boat.mutable_crew()->set_crew_weight_kg(520);
  EXPECT_EQ(certificate::CertifyInputOf(boat, rig, hull, nullptr).crew_weight_kg, 520);
  EXPECT_TRUE(certificate::CertifyInputOf(boat, rig, hull, nullptr).crew_weight_declared);
}

}  // namespace
}  // namespace orc::rating
