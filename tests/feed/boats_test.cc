#include "lib/feed/boats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "lib/boat/boat_file.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/io/stage_file.h"
#include "lib/lpp/boat_inputs.h"
#include "lib/lpp/lpp.h"
#include "lib/offsets/off_parser.h"
#include "lib/rig/lpp_adapter.h"
#include "lib/rig/riganal.h"
#include "lib/rig/sail_inventory.h"
#include "tests/support/test_data.h"

namespace orc::feed {
namespace {

namespace fs = std::filesystem;
using orc::testing::FixturePath;

const rules::LoadedRules& Rules() { return rules::DefaultRules(); }

// What the pipeline's own stages make of a boat folder: off2hull's parse,
// lpp with its default options, riganal on lpp's output.
struct Pipeline {
  orc::v1::Boat boat;
  orc::v1::Lpp lpp;
  orc::v1::RigAnalysis rig;
  orc::v1::Certificate published;
};

Pipeline RunPipeline(const std::string& folder) {
  Pipeline p;
  const std::string boat_path = folder + "/boat.txtpb";
  const orc::v1::Hull hull =
      offsets::ParseOffsetFile(ReadFileBytes(folder + "/boat.off"), folder + "/boat.off", nullptr);
  p.boat = boat::ReadBoat(boat_path, Rules().rules).boat;
  const lpp::SailAreas areas = rig::InventoryAreasOf(p.boat, Rules().rules.rig());
  const lpp::LppInputs inputs = lpp::InputsFromBoat(p.boat, areas, boat_path, Rules().rules.lpp());
  p.lpp = lpp::RunLpp(hull, "boat.off", inputs, lpp::LppOptions(), Rules().rules.lpp()).lpp;
  p.rig = rig::RunRiganal(rig::RiganalOptions(), p.boat, rig::HullInputsFromLpp(p.lpp),
                          Rules().rules.rig())
              .rig;
  p.published = io::ReadStage<orc::v1::Certificate>(folder + "/published.pb");
  return p;
}

// The acceptance of issue 9: LOA, MB and draft as published (to the 0.1 mm
// the files are written to), IMS L and measurement displacement within 1 %,
// wetted surface within 3 %, riganal's rated areas within 2 %; crew weight,
// age, division and certificate type carried over.
void ExpectMatchesCertificate(const Pipeline& p, const std::string& ref) {
  SCOPED_TRACE(ref);
  const auto& d = p.published.data();
  const auto& id = p.published.identity();
  EXPECT_EQ(id.ref_no(), ref);
  EXPECT_EQ(p.boat.derived_from().ref_no(), ref);
  EXPECT_FALSE(p.boat.derived_from().feed_file().empty());
  EXPECT_EQ(p.boat.derived_from().feed_sha256().size(), 64u);
  EXPECT_NEAR(p.lpp.hull().loa_m(), d.loa_m(), 1e-4);
  EXPECT_NEAR(p.lpp.hull().bmax_m(), d.max_beam_m(), 2e-4);
  EXPECT_NEAR(p.lpp.measurement_trim().tmax_m(), d.draft_m(), 2e-4);
  EXPECT_NEAR(p.lpp.sailing_trim().lengths().imsl_m(), d.imsl_m(), 0.01 * d.imsl_m());
  EXPECT_NEAR(p.lpp.measurement_trim().displacement_kg(), d.displacement_kg(),
              0.01 * d.displacement_kg());
  const double wss = p.lpp.sailing_trim().wetted_area_canoe_m2() +
                     p.lpp.sailing_trim().wetted_area_appendages_m2();
  EXPECT_NEAR(wss, d.wetted_surface_m2(), 0.03 * d.wetted_surface_m2());
  const auto& rated = p.rig.rated_areas();
  EXPECT_NEAR(rated.main_measured_m2(), d.area_main_m2(), 0.02 * d.area_main_m2());
  EXPECT_NEAR(rated.jib_m2(), d.area_jib_m2(), 0.02 * d.area_jib_m2());
  EXPECT_NEAR(rated.symmetric_m2(), d.area_symmetric_m2(), 0.02 * d.area_symmetric_m2());
  EXPECT_NEAR(rated.asymmetric_m2(), d.area_asymmetric_m2(), 0.02 * d.area_asymmetric_m2());
  if (d.crew_weight_kg() > 0) {
    EXPECT_EQ(p.boat.crew().crew_weight_kg(), d.crew_weight_kg());
  }
  EXPECT_EQ(p.boat.identity().age_date().year(), id.age_year());
  const char* divisions[] = {"", "C", "R", "S"};
  if (!id.division().empty() && id.division() != " ") {
    EXPECT_EQ(divisions[p.boat.identity().division()], id.division());
  }
  EXPECT_EQ(p.boat.identity().certificate_type() == orc::v1::CERTIFICATE_TYPE_CLUB,
            id.cert_type() == "CLUB");
  // The stability of the type: the inclining test gives TypicalGm's GM.
  // Its heels are worked out for the certificate's displacement, which lpp
  // floats to within the fit's 0.2 %; 0.5 % leaves room for the heels'
  // rounding (1e-4 degrees).
  const BoatDesign design = DesignFromCertificate(p.published);
  const double gm = TypicalGm(design.targets, p.boat.identity().division());
  EXPECT_NEAR(p.lpp.inputs().inclining_gm_m(), gm, 0.005 * gm);
}

// A symmetric runner's mid-girth is nearly its foot, so 5.2.5 does not run
// it again as a headsail set flying (SHW/SFL below 0.85); the asymmetric
// one stands for a code zero that it does run. Both keep the published
// area through eq 5.12, SL (SFL + 4 SHW) / 6, to the rounding of the
// measurements (1e-4 m, about 1e-5 of each: 1e-4 of the area is ample).
TEST(Boats, ASymmetricSpinnakerIsNotAlsoAFlyingHeadsail) {
  BoatTargets t;
  t.loa_m = 10.6;
  t.area_main_m2 = 40;
  t.area_jib_m2 = 30;
  t.area_symmetric_m2 = 100;
  t.area_asymmetric_m2 = 110;
  orc::v1::Boat boat;
  DesignRig(t, orc::v1::DIVISION_CRUISER_RACER, 2010, &boat);
  ASSERT_EQ(boat.sails().spinnakers_size(), 2);
  for (const auto& s : boat.sails().spinnakers()) {
    const bool symmetric = s.kind() == orc::v1::SPINNAKER_KIND_SYMMETRIC;
    SCOPED_TRACE(s.name());
    if (symmetric) {
      EXPECT_GE(s.shw_m() / s.sfl_m(), 0.85);
    } else {
      EXPECT_LT(s.shw_m() / s.sfl_m(), 0.85);
    }
    const double area = 0.5 * (s.slu_m() + s.sle_m()) * (s.sfl_m() + 4 * s.shw_m()) / 6;
    const double published = symmetric ? t.area_symmetric_m2 : t.area_asymmetric_m2;
    EXPECT_NEAR(area, published, 1e-4 * published);
  }
}

// The fixture feed (two certificates and a bad record), made once.
struct Made {
  BoatsResult result;
  std::string fleet;
};
const Made& FixtureBoats() {
  static const Made made = [] {
    Made m;
    const std::string work = orc::testing::TempDir("boats-work");
    m.result = RunBoats({FixturePath("feed/fin-excerpt.json")}, BoatsOptions(), Rules(), work);
    m.fleet = orc::testing::TempDir("boats-fleet");
    WriteFleet(m.result, m.fleet);
    return m;
  }();
  return made;
}

TEST(Boats, FixtureCertificatesMatchThroughLppAndRiganal) {
  const Made& m = FixtureBoats();
  ASSERT_EQ(m.result.boats.size(), 2u);
  for (const MadeBoat& b : m.result.boats) {
    ExpectMatchesCertificate(RunPipeline(m.fleet + "/" + b.ref_no), b.ref_no);
  }
}

TEST(Boats, FolderHoldsTheBoatFilesAndThePublishedCertificate) {
  const Made& m = FixtureBoats();
  const std::string folder = m.fleet + "/04140004VE8";
  for (const char* name : {"boat.off", "boat.txtpb", "published.pb"}) {
    EXPECT_TRUE(fs::exists(folder + "/" + name)) << name;
  }
  const std::string text = ReadFileBytes(folder + "/boat.txtpb");
  EXPECT_NE(
      text.find("derived from ORC certificate RefNo 04140004VE8 of fin-excerpt.json (line 2)"),
      std::string::npos);
  EXPECT_NE(text.find("derived_from {"), std::string::npos);
  // The certificate as orcfeed import writes it.
  const orc::v1::Certificate published =
      io::ReadStage<orc::v1::Certificate>(folder + "/published.pb");
  EXPECT_EQ(published.source(), orc::v1::CERTIFICATE_SOURCE_ORC_FEED);
  EXPECT_EQ(published.provenance().tool(), "orcfeed");
  EXPECT_EQ(published.identity().yacht_name(), "Satusaari");
  // The fit table and the records left out.
  const std::string table = ReadFileBytes(m.fleet + "/boats.csv");
  EXPECT_NE(table.find("04140004VE8,fin-excerpt.json,2,"), std::string::npos);
  EXPECT_NE(ReadFileBytes(m.fleet + "/left-out.txt").find("BADIMSL01"), std::string::npos);
  // Nothing but the boats and the two lists.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(m.fleet)) {
    ++entries;
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
  }
  EXPECT_EQ(entries, 4);
}

// 3.6: a Cruiser/Racer whose certificate shows a Dynamic Allowance
// complies with IMS Appendix 1 (the DA shown is the one applied, and only
// compliance gives one to a boat under 30 years); no DA, or another
// division, says nothing, and the flag is left unset.
TEST(Boats, ACruiserRacerWithADynamicAllowanceCompliesWithAppendix1) {
  const Made& m = FixtureBoats();
  orc::v1::Certificate c =
      io::ReadStage<orc::v1::Certificate>(m.fleet + "/04140004VE8/published.pb");
  c.mutable_identity()->set_division("C");
  c.mutable_data()->set_dynamic_allowance_percent(0.4);
  EXPECT_TRUE(DesignFromCertificate(c).boat.identity().cruiser_racer_appendix1());
  c.mutable_data()->set_dynamic_allowance_percent(0);
  EXPECT_FALSE(DesignFromCertificate(c).boat.identity().cruiser_racer_appendix1());
  c.mutable_data()->set_dynamic_allowance_percent(0.4);
  c.mutable_identity()->set_division("R");
  EXPECT_FALSE(DesignFromCertificate(c).boat.identity().cruiser_racer_appendix1());
}

TEST(Boats, WritingTheSameFleetAgainChangesNoFile) {
  const Made& m = FixtureBoats();
  std::map<std::string, fs::file_time_type> before;
  for (const auto& e : fs::recursive_directory_iterator(m.fleet))
    before[e.path()] = e.last_write_time();
  WriteFleet(m.result, m.fleet);
  for (const auto& e : fs::recursive_directory_iterator(m.fleet)) {
    EXPECT_EQ(e.last_write_time(), before.at(e.path())) << e.path();
  }
}

TEST(Boats, SameBytesWhateverTheNumberOfJobs) {
  BoatsOptions two;
  two.jobs = 2;
  const BoatsResult r = RunBoats({FixturePath("feed/fin-excerpt.json")}, two, Rules(),
                                 orc::testing::TempDir("boats-jobs"));
  const Made& m = FixtureBoats();
  ASSERT_EQ(r.boats.size(), m.result.boats.size());
  for (size_t i = 0; i < r.boats.size(); ++i) {
    EXPECT_EQ(r.boats[i].offsets, m.result.boats[i].offsets);
    EXPECT_EQ(r.boats[i].boat_text, m.result.boats[i].boat_text);
  }
}

// Certificates the boat cannot be made of are listed with the reason and
// get no folder: a multihull's beam, a draft no fixed keel has, a RefNo
// asked for that no feed holds.
TEST(Boats, UnrepresentableCertificatesAreListedNeverHalfWritten) {
  std::string json = ReadFileBytes(FixturePath("feed/fin-excerpt.json"));
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = json.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    json.replace(at, from.size(), to);
  };
  replace("\"MB\":3.44", "\"MB\":6.9");         // 04140004VE8: 65 % of LOA
  replace("\"Draft\":1.685", "\"Draft\":0.4");  // 04140004WH2: a centreboarder
  const std::string dir = orc::testing::TempDir("boats-odd");
  std::ofstream(dir + "/odd.json") << json;
  BoatsOptions options;
  options.ref_nos = {"04140004VE8", "04140004WH2", "NOSUCHREF"};
  const BoatsResult r = RunBoats({dir + "/odd.json"}, options, Rules(), dir);
  EXPECT_TRUE(r.boats.empty());
  std::string listed;
  for (const auto& b : r.left_out) listed += b.Describe() + "\n";
  EXPECT_NE(listed.find(
                "RefNo 04140004VE8: cannot be represented: beam 6.9 m is 65 % of LOA: a multihull"),
            std::string::npos)
      << listed;
  EXPECT_NE(listed.find("RefNo 04140004WH2: cannot be represented: draft 0.4 m"), std::string::npos)
      << listed;
  EXPECT_NE(listed.find("RefNo NOSUCHREF: no certificate of this RefNo in the feeds"),
            std::string::npos)
      << listed;
  WriteFleet(r, dir + "/fleet");
  EXPECT_FALSE(fs::exists(dir + "/fleet/04140004VE8"));
  EXPECT_NE(ReadFileBytes(dir + "/fleet/left-out.txt").find("multihull"), std::string::npos);
}

// A fixed sample of the shared feed: every division, 6 to 23 m, 1969 to
// 2025, JSON and CSV.
TEST(Boats, SharedFeedSampleMatchesThroughLppAndRiganal) {
  SHARED_OR_SKIP(feed, "data/orc-feed-2026");
  const std::map<std::string, std::vector<std::string>> sample = {
      {"FIN.json", {"04140004WH2", "03290004SD7", "04140004O3F", "04140004UUQ"}},
      {"CRO.json", {"03620004UEH", "03620004KCW"}},
      {"EST.json", {"04340004QS9"}},
      {"IRL.json", {"051800048F4"}},
      {"SUI.json", {"03080004PC7"}},
      {"NOR.csv", {"03440004RAV", "03440004LKN"}}};
  BoatsOptions options;
  options.jobs = 2;
  const std::string fleet = orc::testing::TempDir("boats-shared");
  for (const auto& [file, refs] : sample) {
    options.ref_nos = refs;
    const BoatsResult r = RunBoats({feed + "/" + file}, options, Rules(), fleet);
    std::string left;
    for (const auto& b : r.left_out) left += b.Describe() + "\n";
    ASSERT_EQ(r.boats.size(), refs.size()) << left;
    WriteFleet(r, fleet);
    for (const std::string& ref : refs)
      ExpectMatchesCertificate(RunPipeline(fleet + "/" + ref), ref);
  }
}

}  // namespace
}  // namespace orc::feed
