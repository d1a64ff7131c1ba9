// The certificate of every sample-fleet boat (lpp and riganal in process,
// the synthetic polar standing in for vpp-solve): the measurements it
// prints are those of lpp.pb, rig.pb and the boat file, each sail of the
// inventory is listed, and the page and the text carry every block.
#include <gtest/gtest.h>

#include <fstream>

#include "lib/certificate/certificate_html.h"
#include "lib/certificate/certificate_text.h"
#include "lib/certificate/certificate_view.h"
#include "lib/certificate/certify.h"
#include "lib/certificate/certify_input.h"
#include "lib/core/units.h"
#include "lib/io/provenance.h"
#include "lib/io/stage_file.h"
#include "lib/rating/da_nmp.h"
#include "lib/rating/da_nmp_input.h"
#include "lib/rating/rating_hull.h"
#include "lib/rules/rules.h"
#include "tests/rating/synthetic_polar.h"
#include "tests/rating/test_rules.h"
#include "tests/support/sample_stages.h"
#include "tests/support/test_data.h"

namespace orc::certificate {
namespace {

using rating::Rules;  // the compiled-in rating rules

class CertificateFleet : public ::testing::TestWithParam<const char*> {};

int InventorySize(const orc::v1::SailInventory& s) {
  return s.mainsails_size() + s.headsails_size() + s.spinnakers_size() + s.flying_headsails_size() +
         s.mizzens_size() + s.mizzen_staysails_size();
}

TEST_P(CertificateFleet, PrintsTheMeasurementsBehindTheRating) {
  orc::testing::SampleStages s = orc::testing::SampleBoatStages(GetParam());
  const std::string dir = orc::testing::TempDir("fleet");
  io::ProvenanceBuilder(*orc::v1::Lpp::descriptor(), "lpp").StampInto(&s.lpp);
  io::WriteStage(dir + "/lpp.pb", s.lpp);
  const rating::LoadedRatingHull hull = rating::ReadRatingHull(dir + "/lpp.pb");
  ASSERT_TRUE(hull.lpp != nullptr);  // lpp.pb is kept whole for the certificate
  std::vector<std::string> warnings;
  const orc::v1::Rated rated =
      rating::RunDaNmp({}, rating::DaNmpInputOf(s.boat, s.rig, hull.hull),
                       orc::testing::SyntheticPolar(), Rules(), "polar.pb", &warnings);
  CertifyOptions options;
  options.issue_date = "2026-09-01";
  const orc::v1::Certificate c =
      RunCertify(options, CertifyInputOf(s.boat, s.rig, hull.hull, hull.lpp.get()), rated, Rules(),
                 "rated.pb");

  // Copied values are the inputs' own: exact.
  const auto& m = c.measurements();
  ASSERT_TRUE(m.has_hull());
  EXPECT_EQ(m.hull().lsm0_m(), s.lpp.lsm0_m());
  EXPECT_EQ(m.hull().freeboard_forward_m(), s.boat.afloat().ffm_m());
  EXPECT_EQ(m.hull().freeboard_aft_m(), s.boat.afloat().fam_m());
  EXPECT_EQ(m.hull().construction(), s.boat.construction().hull());
  ASSERT_TRUE(m.has_stability());
  EXPECT_DOUBLE_EQ(m.stability().lps_deg(), units::Degrees(s.lpp.stability().lps_rad()));
  EXPECT_EQ(m.stability().rm25_nm(), s.lpp.stability().rm25_nm());
  EXPECT_EQ(m.stability().curve_heel_deg_size(), s.lpp.stability().curve_size());
  EXPECT_EQ(m.stability().inclining_test(), s.boat.afloat().has_inclining());
  EXPECT_EQ(m.rig().ig_m(), s.rig.ig_m());
  EXPECT_EQ(m.rig().p_m(), s.rig.p_m());
  EXPECT_EQ(m.rig().spl_m(), s.rig.spl_m());
  EXPECT_EQ(m.rig().mast_material(), s.boat.rig().mast_material());
  EXPECT_EQ(m.rig().spreader_sets(), s.boat.rig().spreader_sets());
  EXPECT_EQ(m.propeller().installation(), s.boat.propeller().installation());
  EXPECT_EQ(c.data().crew_weight_source() == orc::v1::CREW_WEIGHT_SOURCE_DECLARED,
            s.boat.crew().has_crew_weight_kg());

  // Every sail of the inventory, each with a measured area; the largest
  // mainsail and jib rated at the areas riganal runs them with.
  ASSERT_EQ(m.sails_size(), InventorySize(s.boat.sails()));
  for (const auto& sail : m.sails()) {
    EXPECT_GT(sail.measured_area_m2(), 0) << sail.name();
    if (sail.name() == s.rig.mainsail().name()) {
      EXPECT_EQ(sail.rated_area_m2(), s.rig.configurations(0).sails(0).area_m2());
    }
    if (s.rig.has_jib() && sail.name() == s.rig.jib().name()) {
      EXPECT_EQ(sail.measured_area_m2(), s.rig.jib().area_m2());
      EXPECT_EQ(sail.rated_area_m2(), s.rig.jib().area_m2());
    }
  }

  // The synthetic polar is not vpp-solve's: the face says so first.
  ASSERT_GE(c.notes_size(), 1);
  EXPECT_NE(c.notes(0).find("written by test, not by vpp-solve"), std::string::npos) << c.notes(0);

  const CertificateView v = ViewOf(c, Rules());
  const std::string html = CertificateHtml(c, Rules());
  const std::string text = CertificateText(c, Rules());
  for (const std::string& part :
       {std::string("Read before use"), v.hull.title, v.stability.title, v.rig.title,
        v.propeller.title, v.sails.title, std::string("LPS"), std::string("RM at 25\u00b0"),
        std::string("1 Sep 2026"), std::string("31 Dec 2026"), Decimals(s.rig.ig_m(), 3) + " m"}) {
    EXPECT_NE(html.find(part), std::string::npos) << part;
    EXPECT_NE(text.find(part), std::string::npos) << part;
  }
  for (const auto& sail : m.sails()) {
    EXPECT_NE(text.find(sail.name()), std::string::npos) << sail.name();
  }
  EXPECT_NE(html.find("aria-label=\"Righting arm curve"), std::string::npos);
  std::ofstream(dir + "/cert.html") << html;
  std::ofstream(dir + "/cert.txt") << text;
}

INSTANTIATE_TEST_SUITE_P(SampleFleet, CertificateFleet,
                         ::testing::ValuesIn(orc::testing::kSampleBoats));

}  // namespace
}  // namespace orc::certificate
