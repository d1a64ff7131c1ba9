// RunRiganal on the sample fleet: every boat analyses, the configurations
// are the ones chapter 5 prescribes, the sail areas are those of real boats
// of the same length (ORC's 2026 feed), and the output is deterministic.
#include "lib/rig/riganal.h"

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "lib/boat/boat_file.h"
#include "lib/core/error.h"
#include "lib/core/text.h"
#include "lib/core/units.h"
#include "lib/io/stage_file.h"
#include "lib/rig/lpp_adapter.h"
#include "lib/rig/sail_inventory.h"
#include "lib/rules/rules.h"
#include "tests/rig/hand_sails.h"
#include "tests/support/test_data.h"

namespace orc::rig {
namespace {

const orc::v1::Rules& AllRules() { return orc::rules::DefaultRules().rules; }

// Hull quantities for the sample boats: HBI and BMAX are the sheer height at
// the mast (SFJ + J from the stem) and the beam of boat.off with the
// waterline at Z = 0; the others are plausible for the boats' dimensions
// (the lpp stage computes them from the offsets).
HullInputs SampleHull(const std::string& boat) {
  //                                 hbi    hbiy  loa   lsm1  bmax  fbav  hsa0  rm25    carm  cw
  static const std::map<std::string, HullInputs> hulls = {
      {"cr10", {0.885, 0, 10.0, 8.9, 3.35, 0.95, 9.6, 27000, 1.45, 570}},
      {"rc12", {0.908, 0, 12.0, 11.0, 3.70, 0.95, 11.5, 42000, 1.65, 780}},
      {"sb8", {0.685, 0, 8.0, 7.5, 2.50, 0.72, 5.8, 9500, 1.15, 449}},
      {"maxi20", {1.403, 0, 20.0, 18.8, 5.20, 1.40, 28.0, 220000, 2.40, 1667}},
      {"cb11", {0.977, 0, 11.0, 10.0, 3.60, 1.05, 11.5, 36000, 1.55, 679}},
      {"ck15", {1.044, 0, 15.2, 14.8, 4.50, 1.10, 16.7, 50000, 2.00, 1181}}};
  return hulls.at(boat);
}

orc::v1::Boat SampleBoat(const std::string& name) {
  return orc::boat::ReadBoat(
             std::string(ORC_SOURCE_DIR) + "/pipelines/sample-fleet/" + name + "/boat.txtpb",
             AllRules())
      .boat;
}

orc::v1::RigAnalysis Analyse(const std::string& name, RiganalOptions options = {}) {
  return RunRiganal(options, SampleBoat(name), SampleHull(name), AllRules().rig()).rig;
}

std::vector<orc::v1::ConfigurationKind> Kinds(const orc::v1::RigAnalysis& rig) {
  std::vector<orc::v1::ConfigurationKind> kinds;
  for (const auto& c : rig.configurations()) kinds.push_back(c.kind());
  return kinds;
}

TEST(Riganal, ConfigurationsOfEachSampleBoat) {
  using K = orc::v1::ConfigurationKind;
  const std::map<std::string, std::vector<K>> expected = {
      {"cr10", {orc::v1::CONFIGURATION_KIND_UPWIND, orc::v1::CONFIGURATION_KIND_SYMMETRIC_POLE}},
      // A3 (SHW/SFL 0.81) is also run as a headsail set flying.
      {"rc12",
       {orc::v1::CONFIGURATION_KIND_UPWIND, orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE,
        orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL,
        orc::v1::CONFIGURATION_KIND_SPINNAKER_AS_FLYING}},
      {"sb8",
       {orc::v1::CONFIGURATION_KIND_UPWIND, orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE}},
      {"maxi20",
       {orc::v1::CONFIGURATION_KIND_UPWIND, orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE,
        orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL}},
      {"cb11", {orc::v1::CONFIGURATION_KIND_UPWIND, orc::v1::CONFIGURATION_KIND_SYMMETRIC_POLE}},
      {"ck15",
       {orc::v1::CONFIGURATION_KIND_UPWIND, orc::v1::CONFIGURATION_KIND_ASYMMETRIC_CENTRELINE,
        orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL}}};
  for (const auto& [name, kinds] : expected) {
    SCOPED_TRACE(name);
    const orc::v1::RigAnalysis rig = Analyse(name);
    EXPECT_EQ(Kinds(rig), kinds);
    for (const auto& c : rig.configurations()) {
      double area = 0;
      for (const auto& s : c.sails()) {
        area += s.area_m2();
        EXPECT_GT(s.zce_m(), 0) << c.name() << " " << s.name();
        EXPECT_EQ(s.coefficients().cl_size(), s.coefficients().awa_rad_size());
        EXPECT_GT(s.coefficients().cl_size(), 0);
      }
      EXPECT_NEAR(c.reference_area_m2(), area, 1e-9);
      EXPECT_EQ(c.sails(0).role(), orc::v1::SAIL_ROLE_MAINSAIL);
    }
  }
}

TEST(Riganal, LargestSailOfEachKindIsRun) {
  const orc::v1::RigAnalysis rig = Analyse("rc12");
  EXPECT_EQ(rig.jib().name(), "J1");
  const auto& asym = rig.configurations(1);
  EXPECT_EQ(asym.sails(1).name(), "A2");
  EXPECT_NEAR(asym.limits().min_reef(),
              0.85 * rig.spinnakers(0).default_area_m2() / rig.spinnakers(0).area_m2(), 1e-12);
  EXPECT_EQ(rig.configurations(3).sails(1).name(), "A3");
  EXPECT_DOUBLE_EQ(rig.configurations(3).limits().min_reef(), 0.91);
}

// The jib downwind belongs to the "No Spinnaker" configuration (5.2.2): a
// boat without spinnakers gets it, from 60 degrees TWA; a boat with one
// does not (7.2 lists the upwind sails and the largest off-wind sail of
// each type). With no pole aboard (the rc12's) the asymmetric-on-centreline
// coefficients; with a pole (the cr10's SPL) the asymmetric-on-pole ones.
// Its area is 1.064 x the jib's, but at least the default asymmetric
// spinnaker's (eqs 5.16-5.18, by hand from ISP, J, SPL and TPS), whose
// centre of effort it then has (eq 5.22: 0.517 ISP on the centreline, to
// the 2014 cap of ISPc at 0.95 (P + BAS) only in the Power function).
TEST(Riganal, JibDownwindOnlyWithoutSpinnakers) {
  for (const char* name : {"rc12", "cr10", "sb8"}) {
    const orc::v1::RigAnalysis rig = Analyse(name);
    for (const auto& c : rig.configurations()) {
      EXPECT_NE(c.kind(), orc::v1::CONFIGURATION_KIND_JIB_DOWNWIND) << name;
    }
  }
  auto without_spinnakers = [](const std::string& name) {
    orc::v1::Boat boat = SampleBoat(name);
    boat.mutable_sails()->clear_spinnakers();
    return RunRiganal({}, boat, SampleHull(name), AllRules().rig()).rig;
  };
  const orc::v1::RigAnalysis rig = without_spinnakers("rc12");
  using K = orc::v1::ConfigurationKind;
  EXPECT_EQ(Kinds(rig), (std::vector<K>{orc::v1::CONFIGURATION_KIND_UPWIND,
                                        orc::v1::CONFIGURATION_KIND_JIB_DOWNWIND,
                                        orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL}));
  ASSERT_GE(rig.configurations_size(), 2);
  const auto& jd = rig.configurations(1);
  EXPECT_TRUE(jd.non_spinnaker());
  const orc::v1::Rig& r = SampleBoat("rc12").rig();
  const double sl = 0.95 * std::hypot(r.isp_m(), r.j_m());
  const double sfl = std::max(1.8 * std::max(r.spl_m(), r.j_m()), 1.6 * r.tps_m());
  const double default_area = sl * (sfl + 4 * 0.75 * sfl) / 6;
  ASSERT_GT(default_area, 1.064 * rig.jib().area_m2());
  EXPECT_NEAR(jd.sails(1).area_m2(), default_area, 1e-9);
  EXPECT_NEAR(jd.sails(1).zce_m(), 0.517 * r.isp_m(), 1e-9);
  EXPECT_NEAR(jd.limits().min_twa_rad(), units::Radians(60), 1e-12);
  EXPECT_NE(jd.sails(1).coefficients().source().find("Table 5.9"), std::string::npos);
  const orc::v1::RigAnalysis poled = without_spinnakers("cr10");
  ASSERT_EQ(poled.configurations(1).kind(), orc::v1::CONFIGURATION_KIND_JIB_DOWNWIND);
  EXPECT_NE(poled.configurations(1).sails(1).coefficients().source().find("Table 5.10"),
            std::string::npos);
}

TEST(Riganal, RatedAreasAddUp) {
  const orc::v1::RigAnalysis rig = Analyse("cr10");
  const auto& a = rig.rated_areas();
  EXPECT_NEAR(a.beating_m2(), a.main_m2() + a.jib_m2(), 1e-12);
  EXPECT_NEAR(a.main_foretriangle_m2(), a.main_m2() + 0.5 * 13.0 * 3.9, 1e-12);
  EXPECT_NEAR(a.running_m2(), a.main_m2() + a.symmetric_m2(), 1e-12);
  EXPECT_NEAR(a.symmetric_m2(), 75.465, 1e-9);  // measured, larger than its default
  // The cr10's largest headsail, G1, by eq 5.8 (36.175 m^2), and its
  // mainsail by eq 5.2 (29.607 m^2; MDL1 0.215 m is within the limit of eq
  // 5.31), no boom-depth excess (BD 0.20 < 0.06 E); worked from the boat
  // file's girths by tests/rig/hand_sails.h. 1e-12: the same arithmetic.
  const orc::v1::Boat boat = SampleBoat("cr10");
  const auto& g1 = boat.sails().headsails(0);
  ASSERT_EQ(g1.name(), "G1");
  EXPECT_NEAR(a.jib_m2(),
              hand::HeadsailArea(g1.hlu_m(), g1.hlp_m(), g1.hqw_m(), g1.hhw_m(), g1.htw_m(),
                                 g1.huw_m(), g1.hhb_m(), 1.445),
              1e-12);
  const auto& m1 = boat.sails().mainsails(0);
  const double main = hand::Mainsail(boat.rig().p_m(), boat.rig().e_m(), m1.mhb_m(), m1.muw_m(),
                                     m1.mtw_m(), m1.mhw_m(), m1.mqw_m())
                          .area_m2;
  EXPECT_DOUBLE_EQ(rig.mainsail().mdl_excess_m(), 0);
  EXPECT_NEAR(rig.mainsail().girth_area_m2(), main, 1e-12);
  EXPECT_DOUBLE_EQ(rig.mainsail().boom_depth_excess_m2(), 0);
  EXPECT_NEAR(a.main_m2(), main - rig.mainsail().mast_shadow_area_m2(), 1e-12);
}

TEST(Riganal, MdlExcessIsAddedToEveryGirth) {
  orc::v1::Boat boat = SampleBoat("cr10");
  boat.mutable_rig()->set_mdl1_m(0.30);
  const orc::v1::RigAnalysis rig = RunRiganal({}, boat, SampleHull("cr10"), AllRules().rig()).rig;
  // eq 5.31: 0.036 (IG RM@25 / 25)^0.25 with RM@25 in kg m.
  const double limit = 0.036 * std::pow(13.0 * 27000 / 9.81 / 25, 0.25);
  EXPECT_NEAR(rig.mainsail().mdl_max_m(), limit, 1e-12);
  EXPECT_NEAR(rig.mainsail().mdl_excess_m(), 0.30 - limit, 1e-12);
  EXPECT_NEAR(rig.mainsail().mqw_m(), 3.45 + 0.30 - limit, 1e-12);
  EXPECT_NEAR(rig.mainsail().mhb_m(), 0.15 + 0.30 - limit, 1e-12);
  const auto& m1 = boat.sails().mainsails(0);
  EXPECT_GT(rig.mainsail().girth_area_m2(),
            hand::Mainsail(boat.rig().p_m(), boat.rig().e_m(), m1.mhb_m(), m1.muw_m(), m1.mtw_m(),
                           m1.mhw_m(), m1.mqw_m())
                .area_m2);
}

TEST(Riganal, SampleSailAreasAreThoseOfRealBoatsOfTheSameLength) {
  SHARED_OR_SKIP(feed_dir, "data/orc-feed-2026");
  std::vector<google::protobuf::Struct> certificates;
  for (const auto& entry : std::filesystem::directory_iterator(feed_dir)) {
    if (entry.path().extension() != ".json") continue;
    google::protobuf::Struct feed;
    ASSERT_TRUE(
        google::protobuf::util::JsonStringToMessage(ReadFileBytes(entry.path().string()), &feed)
            .ok());
    for (const auto& rms : feed.fields().at("rms").list_value().values()) {
      certificates.push_back(rms.struct_value());
    }
  }
  ASSERT_GT(certificates.size(), 500u);
  // Each sample boat's rated areas lie within the range of the certificates
  // whose LOA is within 6 % of its own (the sample fleet is meant to be
  // realistic; the feed is the outside world's record of real boats).
  for (const char* name : {"cr10", "rc12", "sb8", "maxi20", "cb11", "ck15"}) {
    SCOPED_TRACE(name);
    const orc::v1::RigAnalysis rig = Analyse(name);
    const double loa = SampleHull(name).loa_m;
    auto range = [&](const char* field) {
      double lo = 1e9, hi = 0;
      for (const auto& c : certificates) {
        const auto l = c.fields().find("LOA");
        const auto v = c.fields().find(field);
        if (l == c.fields().end() || v == c.fields().end() || !v->second.has_number_value())
          continue;
        if (std::abs(l->second.number_value() - loa) > 0.06 * loa || v->second.number_value() <= 0)
          continue;
        lo = std::min(lo, v->second.number_value());
        hi = std::max(hi, v->second.number_value());
      }
      return std::pair{lo, hi};
    };
    auto expect_within = [&](double area, const char* field) {
      if (area <= 0) return;
      const auto [lo, hi] = range(field);
      EXPECT_GE(area, lo) << field;
      EXPECT_LE(area, hi) << field;
    };
    expect_within(rig.rated_areas().main_m2(), "Area_Main");
    expect_within(rig.rated_areas().jib_m2(), "Area_Jib");
    expect_within(rig.rated_areas().symmetric_m2(), "Area_Sym");
    expect_within(rig.rated_areas().asymmetric_m2(), "Area_Asym");
  }
}

TEST(Riganal, DefaultsAreRecorded) {
  orc::v1::Boat boat = SampleBoat("cr10");
  // A small spinnaker: the default of eqs 5.13-5.15 is run instead.
  boat.mutable_sails()->mutable_spinnakers(0)->set_sfl_m(5.5);
  boat.mutable_sails()->mutable_spinnakers(0)->set_shw_m(5.0);
  const orc::v1::RigAnalysis rig = RunRiganal({}, boat, SampleHull("cr10"), AllRules().rig()).rig;
  EXPECT_TRUE(rig.spinnakers(0).default_used());
  EXPECT_DOUBLE_EQ(rig.spinnakers(0).area_m2(), rig.spinnakers(0).default_area_m2());
  std::vector<std::string> fields;
  for (const auto& d : rig.defaulted()) fields.push_back(d.field());
  for (const char* f : {"spinnakers[0].area_m2", "weights.mast_weight_kg", "weights.mast_vcg_m",
                        "weights.rigging_weight_kg", "rig.mdt2_m"}) {
    EXPECT_NE(std::find(fields.begin(), fields.end(), f), fields.end()) << f;
  }
  // The rc12 declares its mast weight: no mast default.
  const orc::v1::RigAnalysis rc12 = Analyse("rc12");
  for (const auto& d : rc12.defaulted()) EXPECT_NE(d.field(), "weights.mast_weight_kg");
}

TEST(Riganal, CoefficientSchemes) {
  // 2026: low sets and the RS assessment. The maxi: inner forestay,
  // forestay, backstay, runners, checkstays and mast base by non-manual power
  // (0.889 %), and vang, outhaul, halyards, traveller, sheets, headsail track
  // (0.382 %).
  const orc::v1::RigAnalysis rs = Analyse("maxi20");
  EXPECT_NEAR(rs.rs().percent(), 1.271, 1e-12);
  EXPECT_TRUE(rs.non_manual_power().rig());
  EXPECT_TRUE(rs.non_manual_power().sheets());
  EXPECT_EQ(rs.mainsail().matrix_set(), orc::v1::MATRIX_SET_HIGH);
  EXPECT_DOUBLE_EQ(rs.mainsail().coefficients().cl(4), 1.34698);  // low set
  // The rig matrix: the high sets, no RS assessment.
  RiganalOptions matrix;
  matrix.coefficient_scheme = orc::v1::COEFFICIENT_SCHEME_RIG_MATRIX;
  const orc::v1::RigAnalysis m = Analyse("maxi20", matrix);
  EXPECT_NEAR(m.mainsail().coefficients().cl(4), 0.5 * (1.34698 + 1.42681), 1e-12);
  EXPECT_DOUBLE_EQ(m.jib().coefficients().cl(1), 1.1);
  EXPECT_EQ(m.rs().items_size(), 0);
  // The cr10: backstay and fixed forestay, dacron: Table 5.4 credit on the main.
  const orc::v1::RigAnalysis cr = Analyse("cr10");
  EXPECT_TRUE(cr.mainsail().low_tech());
  EXPECT_NEAR(cr.mainsail().coefficients().cl(4), 1.34698 - 0.0284, 1e-12);
  EXPECT_NEAR(cr.rs().percent(), 0.127, 1e-12);  // backstay adjustable
  EXPECT_FALSE(cr.non_manual_power().rig());
}

TEST(Riganal, OutputIsDeterministic) {
  for (const char* name : {"rc12", "ck15"}) {
    const std::string a = io::Serialize(Analyse(name), io::Format::kBinary);
    const std::string b = io::Serialize(Analyse(name), io::Format::kBinary);
    EXPECT_EQ(a, b) << name;
  }
}

TEST(Riganal, WhiskerPoleConfiguration) {
  orc::v1::Boat boat = SampleBoat("cr10");
  boat.mutable_rig()->set_wpl_m(3.0);  // below 0.9 J = 3.51: used to leeward
  orc::v1::RigAnalysis rig = RunRiganal({}, boat, SampleHull("cr10"), AllRules().rig()).rig;
  ASSERT_EQ(rig.configurations_size(), 3);
  const auto& w = rig.configurations(1);
  EXPECT_EQ(w.kind(), orc::v1::CONFIGURATION_KIND_WHISKER_POLE);
  EXPECT_TRUE(w.non_spinnaker());
  // The largest jib's area with the flying-headsail coefficients at its HHW/HLP.
  EXPECT_NEAR(w.sails(1).area_m2(), rig.jib().area_m2(), 1e-12);
  EXPECT_NE(w.sails(1).coefficients().source().find("Table 5.11 at HHW/HLP 0.503"),
            std::string::npos)
      << w.sails(1).coefficients().source();
  EXPECT_NEAR(w.limits().min_twa_rad(), units::Radians(60), 1e-12);
  boat.mutable_rig()->set_wpl_m(3.6);  // to windward: no whisker configuration
  rig = RunRiganal({}, boat, SampleHull("cr10"), AllRules().rig()).rig;
  EXPECT_EQ(rig.configurations_size(), 2);
}

TEST(Riganal, FlyingHeadsailsLegacyAndInsideTheForestay) {
  orc::v1::Boat boat = SampleBoat("rc12");
  auto* legacy = boat.mutable_sails()->add_flying_headsails();
  legacy->set_name("old code 0");
  legacy->set_slu_m(17.0);
  legacy->set_sle_m(16.0);
  legacy->set_sfl_m(9.0);
  legacy->set_shw_m(5.4);
  legacy->set_tack(orc::v1::SPINNAKER_TACK_CENTRELINE);
  auto* inside = boat.mutable_sails()->add_flying_headsails();
  *inside = boat.sails().flying_headsails(0);
  inside->set_name("staysail");
  inside->set_inside_forestay(true);
  const orc::v1::RigAnalysis rig = RunRiganal({}, boat, SampleHull("rc12"), AllRules().rig()).rig;
  ASSERT_EQ(rig.flying_headsails_size(), 3);
  const auto& old = rig.flying_headsails(1);
  EXPECT_TRUE(old.legacy());
  EXPECT_NEAR(old.measured_area_m2(), 0.94 * 0.5 * (17 + 16) * (9 + 4 * 5.4) / 6, 1e-4);
  EXPECT_NEAR(old.ratio(), 0.6, 1e-12);
  // Between the jib model (0.50) and the spinnaker model (0.75).
  EXPECT_NEAR(old.spinnaker_weight(), 0.4, 1e-12);
  EXPECT_NEAR(old.zce_m(), 0.6 * old.zce_jib_m() + 0.4 * old.zce_spinnaker_m(), 1e-12);
  int flying = 0;
  for (const auto& c : rig.configurations()) {
    if (c.kind() == orc::v1::CONFIGURATION_KIND_FLYING_HEADSAIL) {
      ++flying;
      EXPECT_NE(c.sails(1).name(), "staysail");  // 5.2.5: not run inside the forestay
      EXPECT_DOUBLE_EQ(c.limits().min_reef(), 0.91);
    }
  }
  EXPECT_EQ(flying, 2);
}

TEST(Riganal, MizzenJoinsEveryConfiguration) {
  orc::v1::Boat boat = SampleBoat("cr10");
  auto* y = boat.mutable_rig()->mutable_mizzen();
  y->set_py_m(6.0);
  y->set_ey_m(2.2);
  y->set_basy_m(1.0);
  y->set_stem_to_mizzen_m(8.5);
  // A triangular mizzen: area PY EY / 2 by eq 5.2.
  auto* m = boat.mutable_sails()->add_mizzens();
  m->set_name("Y1");
  m->set_mhb_m(0);
  m->set_muw_m(2.2 / 8);
  m->set_mtw_m(2.2 / 4);
  m->set_mhw_m(2.2 / 2);
  m->set_mqw_m(3 * 2.2 / 4);
  auto* ys = boat.mutable_sails()->add_mizzen_staysails();
  ys->set_name("YS");
  ys->set_ysl_m(7.0);
  ys->set_ysf_m(4.5);
  ys->set_ysmg_m(3.9);
  HullInputs hull = SampleHull("cr10");
  hull.hbiy_m = 0.80;
  const orc::v1::RigAnalysis rig = RunRiganal({}, boat, hull, AllRules().rig()).rig;
  ASSERT_TRUE(rig.has_mizzen());
  EXPECT_NEAR(rig.mizzen().area_m2(), 6.0 * 2.2 / 2, 1e-12);
  EXPECT_NEAR(rig.mizzen().ceh_m(), 6.0 / 3 + 0.024 * 6.0, 1e-12);
  EXPECT_NEAR(rig.mizzen().zce_m(), 0.80 - 0.885 + 1.0 + 2.144, 1e-12);
  EXPECT_NEAR(rig.mizzen().staysail_area_m2(), 7.0 * (4.5 + 4 * 3.9) / 6, 1e-12);
  EXPECT_NEAR(rig.mizzen().staysail_zce_m(), 0.80 - 0.885 + 0.333333 * 7.0, 1e-12);
  for (const auto& c : rig.configurations()) {
    SCOPED_TRACE(c.name());
    EXPECT_EQ(c.sails(1).role(), orc::v1::SAIL_ROLE_MIZZEN);
    const bool downwind = c.kind() != orc::v1::CONFIGURATION_KIND_UPWIND;
    EXPECT_EQ(c.sails(2).role() == orc::v1::SAIL_ROLE_MIZZEN_STAYSAIL, downwind);
    if (downwind) {
      // 5.6.1 and 5.6.4: f_m = 1.16 A_ys / A_main, f_ys = A_miz / (1.16 A_ys).
      EXPECT_NEAR(c.sails(0).blanketing_factor(),
                  1.16 * rig.mizzen().staysail_area_m2() / rig.mainsail().area_m2(), 1e-12);
      EXPECT_NEAR(c.sails(2).blanketing_factor(),
                  rig.mizzen().area_m2() / (1.16 * rig.mizzen().staysail_area_m2()), 1e-12);
    } else {
      EXPECT_DOUBLE_EQ(c.sails(0).blanketing_factor(), 0);
    }
  }
  EXPECT_NEAR(rig.rated_areas().beating_m2(),
              rig.mainsail().area_m2() + rig.jib().area_m2() + rig.mizzen().area_m2(), 1e-12);
  // A mizzen needs the sheer height there.
  hull.hbiy_m = 0;
  EXPECT_THROW(RunRiganal({}, boat, hull, AllRules().rig()), InputError);
}

TEST(SailInventory, AreasForTheSailWeights) {
  // The rc12 inventory: the largest of each kind, and every flying headsail.
  const lpp::SailAreas a = InventoryAreasOf(SampleBoat("rc12"), AllRules().rig());
  const orc::v1::RigAnalysis rig = Analyse("rc12");
  EXPECT_NEAR(a.main_m2, rig.mainsail().girth_area_m2(), 1e-12);  // no MDL excess here
  EXPECT_NEAR(a.jib_m2, rig.jib().area_m2(), 1e-12);
  EXPECT_NEAR(a.spinnaker_m2, 17.5 * (9.9 + 4 * 8.7) / 6, 1e-12);  // A2: SL = (18.2 + 16.8)/2
  EXPECT_EQ(a.flying_headsails, 1);
  EXPECT_NEAR(a.flying_headsails_m2, rig.flying_headsails(0).measured_area_m2(), 1e-12);
  EXPECT_DOUBLE_EQ(a.mizzen_m2, 0);
}

TEST(Riganal, HullInputsFromAFile) {
  const LoadedHullInputs loaded = ReadHullInputs(orc::testing::FixturePath("rig/cr10_hull.txtpb"));
  EXPECT_EQ(loaded.schema, "orc.v1.RigHullInputs");
  EXPECT_EQ(loaded.sha256.size(), 64u);
  const HullInputs expected = SampleHull("cr10");
  EXPECT_DOUBLE_EQ(loaded.hull.hbi_m, expected.hbi_m);
  EXPECT_DOUBLE_EQ(loaded.hull.rm25_nm, expected.rm25_nm);
  EXPECT_DOUBLE_EQ(loaded.hull.default_crew_weight_kg, expected.default_crew_weight_kg);
  const std::string from_file = io::Serialize(
      RunRiganal({}, SampleBoat("cr10"), loaded.hull, AllRules().rig()).rig, io::Format::kBinary);
  EXPECT_EQ(from_file, io::Serialize(Analyse("cr10"), io::Format::kBinary));
  // A stage file of another schema is refused, naming it.
  try {
    ReadHullInputs(std::string(ORC_SOURCE_DIR) + "/pipelines/example-boat.txtpb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("expected lpp.pb (orc.v1.Lpp) or a file of hull inputs for "
                                   "riganal (orc.v1.RigHullInputs), got a boat file (orc.v1.Boat)"),
        std::string::npos)
        << e.what();
  }
}

TEST(Riganal, UnusableHullInputsAreInputErrors) {
  HullInputs hull = SampleHull("cr10");
  hull.rm25_nm = 0;
  EXPECT_THROW(RunRiganal({}, SampleBoat("cr10"), hull, AllRules().rig()), InputError);
  hull = SampleHull("cr10");
  hull.hbi_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RunRiganal({}, SampleBoat("cr10"), hull, AllRules().rig()), InputError);
}

}  // namespace
}  // namespace orc::rig
