// Windage (Table 5.12, eqs 5.32-5.34), default rig weights (6.8.2) and the
// RS assessment (Table 5.1), with hand-worked values.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/rig/rig_weights.h"
#include "lib/rig/rs_assessment.h"
#include "lib/rig/windage.h"
#include "lib/rules/rules.h"
#include "tests/rig/test_rules.h"

namespace orc::rig {
namespace {

orc::v1::Boat MastheadBoat() {
  orc::v1::Boat boat;
  auto* r = boat.mutable_rig();
  r->set_ig_m(13);
  r->set_p_m(12);
  r->set_bas_m(1.45);
  r->set_j_m(3.9);
  r->set_isp_m(13.4);
  r->set_mdt1_m(0.16);
  r->set_mdl1_m(0.24);
  r->set_mdt2_m(0.16);
  r->set_mdl2_m(0.24);
  r->set_spreader_sets(2);
  r->set_mast_material(orc::v1::SPAR_MATERIAL_ALUMINIUM);
  r->set_rigging_material(orc::v1::RIGGING_MATERIAL_STEEL);
  return boat;
}

HullInputs Hull() {
  HullInputs h;
  h.hbi_m = 1.2;
  h.loa_m = 10;
  h.lsm1_m = 8.9;
  h.bmax_m = 3.35;
  h.fbav_m = 0.95;
  h.hsa0_m2 = 9.5;
  h.rm25_nm = 27000;
  h.crew_arm_m = 1.5;
  h.default_crew_weight_kg = 600;
  return h;
}

TEST(Windage, RiggingWireDiameter) {
  // eq 5.32: 2 sqrt(4 x 30 kg / 13 m / 7850 / pi); halved for non-round
  // rigging. 1e-15 m: the same arithmetic.
  const auto& w = Rules().windage();
  const double d = 2 * std::sqrt(4 * 30.0 / 13 / 7850 / units::kPi);
  EXPECT_NEAR(RiggingWireDiameter(30, 13, false, w), d, 1e-15);
  EXPECT_NEAR(RiggingWireDiameter(30, 13, true, w), 0.5 * d, 1e-15);
}

TEST(Windage, ElementsOfTable512) {
  const orc::v1::Boat boat = MastheadBoat();
  const HullInputs hull = Hull();
  const double ehm = 13.4;
  const orc::v1::Windage w = AnalyseWindage(boat, hull, Rules().windage(), ehm, 30);
  ASSERT_EQ(w.elements_size(), 5);
  const auto& h = w.elements(0);
  EXPECT_EQ(h.kind(), orc::v1::WINDAGE_KIND_HULL);
  EXPECT_DOUBLE_EQ(h.cd_front(), 0.816);
  EXPECT_NEAR(h.area_front_m2(), 0.95 * 3.35, 1e-12);  // FBAV B
  EXPECT_NEAR(h.zce_m(), 0.66 * 0.95, 1e-12);          // 0.66 (FBAV + B sin phi)
  EXPECT_NEAR(h.zce_heel_m(), 0.66 * 3.35, 1e-12);
  // MDL/MDT = 1.5, the standard section: EDM 1.
  EXPECT_DOUBLE_EQ(w.edm_front(), 1.0);
  const auto& sail = w.elements(1);
  EXPECT_EQ(sail.kind(), orc::v1::WINDAGE_KIND_MAST_SAIL);
  EXPECT_DOUBLE_EQ(sail.cd_front(), 0.4);
  EXPECT_DOUBLE_EQ(sail.cd_side(), 0.6);
  EXPECT_NEAR(sail.area_front_m2(), 0.16 * ehm, 1e-12);
  EXPECT_NEAR(sail.area_side_m2(), 0.24 * ehm, 1e-12);
  EXPECT_EQ(sail.reef_share(), orc::v1::REEF_SHARE_RFM);
  EXPECT_NEAR(sail.zce_m() + sail.zce_rfm_m() * 0.8, 1.2 + ehm * 0.8 / 2, 1e-12);
  const auto& bare = w.elements(2);
  EXPECT_DOUBLE_EQ(bare.cd_front(), 0.8);
  EXPECT_NEAR(bare.zce_m() + bare.zce_rfm_m() * 0.8, 1.2 + ehm * 1.8 / 2, 1e-12);
  const auto& rigging = w.elements(3);
  EXPECT_NEAR(rigging.cd_front(), 1.2, 1e-12);  // eq 5.34 with spreaders
  EXPECT_NEAR(rigging.area_front_m2(), 13 * 2 * std::sqrt(4 * 30.0 / 13 / 7850 / units::kPi),
              1e-12);
  EXPECT_NEAR(rigging.zce_m(), 1.2 + 6.5, 1e-12);
  const auto& crew = w.elements(4);
  EXPECT_NEAR(w.crew_number(), 600.0 / 89, 1e-12);
  EXPECT_DOUBLE_EQ(crew.area_front_m2(), 0.25);
  EXPECT_NEAR(crew.area_side_m2(), 0.5 * 600 / 89, 1e-12);
  EXPECT_NEAR(crew.zce_m(), 1.7, 1e-12);

  orc::v1::Boat rotating = boat;
  rotating.mutable_rig()->set_rotating_mast(true);
  EXPECT_EQ(AnalyseWindage(rotating, hull, Rules().windage(), ehm, 30).elements_size(), 3);
  orc::v1::Boat deep = boat;
  deep.mutable_rig()->set_mdl1_m(0.32);  // MDL/MDT = 2: less front, more side drag
  const auto d = AnalyseWindage(deep, hull, Rules().windage(), ehm, 30);
  EXPECT_NEAR(d.edm_front(), 0.67, 1e-12);
  EXPECT_NEAR(d.edm_side(), 1.10, 1e-12);
}

// 6.8.2 as the text prints it, in feet and pounds with its own constants
// (not the rules file's): the default mast and rigging of a rig.
// source: the international pound, exactly 0.45359237 kg (1959 agreement).
constexpr double kPound = 0.45359237;

struct Rig682 {
  bool masthead = false;
  double yp = 0, dmw_lb = 0, dmvcg_ft = 0, lrw_lb = 0, jrw_lb = 0, drvcg_ft = 0;
};
Rig682 ByHand682(double ig_m, double p_m, double bas_m, double j_m, double hbi_m,
                 double rm_at_25_nm, double carm_m, double cw_kg) {
  const double ft = 1 / 0.3048, lb = kPound;  // per metre, kg per pound
  const double ig = ig_m * ft, p = p_m * ft, bas = bas_m * ft, j = j_m * ft, hbi = hbi_m * ft;
  Rig682 r;
  r.masthead = ig >= 0.95 * (p + bas);
  const double cp = std::max(0.46 * j, 0.135 * ig);
  // RM25 x 25 is the moment at 25 degrees, lpp's rm25_nm, in ft lb.
  const double rm25_x_25 = rm_at_25_nm / 9.81 / lb * ft;
  r.yp = (rm25_x_25 + carm_m * ft * cw_kg / lb * std::cos(units::Radians(25))) / (cp / 2);
  const double tml = r.masthead ? 0 : p + bas - ig;
  r.dmw_lb = (0.00083 * ig * (ig + hbi) + 0.000382 * ig * tml) * std::sqrt(r.yp);
  r.dmvcg_ft = 0.415 * (ig + p + bas) / 2 - bas;
  r.lrw_lb = 0.000155 * ig * r.yp;
  r.jrw_lb = r.masthead ? 0 : 0.000027 * (p + bas - 0.85 * ig) * r.yp;
  r.drvcg_ft =
      (0.372 * ig * r.lrw_lb + 0.5 * (p + bas + 0.85 * ig) * r.jrw_lb) / (r.lrw_lb + r.jrw_lb) -
      bas;
  return r;
}

TEST(RigWeights, MastheadRigHandWorked) {
  // 6.8.2 in feet and pounds, worked by hand for IG 13, P 12, BAS 1.45, J
  // 3.9, HBI 1.2, RM@25 27000 N m, CARM 1.5 m, CW 600 kg.
  const orc::v1::RigWeights w = RigWeightsOf(MastheadBoat(), Hull(), Rules().weights());
  const Rig682 r = ByHand682(13, 12, 1.45, 3.9, 1.2, 27000, 1.5, 600);
  const double lb = kPound, ft = 0.3048;
  EXPECT_TRUE(w.masthead());
  EXPECT_TRUE(r.masthead);
  // 1e-9 relative: the same formulas, evaluated in another order.
  EXPECT_NEAR(w.yp_lb(), r.yp, 1e-9 * r.yp);
  EXPECT_NEAR(w.default_mast_weight_kg(), r.dmw_lb * lb, 1e-9 * r.dmw_lb);
  EXPECT_NEAR(w.default_mast_vcg_m(), (r.dmvcg_ft + 1.45 / ft) * ft, 1e-9);
  EXPECT_NEAR(w.default_rigging_weight_kg(), r.lrw_lb * lb, 1e-9 * r.lrw_lb);
  EXPECT_DOUBLE_EQ(w.jumper_rigging_weight_kg(), 0);
  EXPECT_FALSE(w.mast_measured());
  EXPECT_DOUBLE_EQ(w.mast_weight_kg(), w.default_mast_weight_kg());
}

TEST(RigWeights, FractionalCarbonRigWithFibreRigging) {
  orc::v1::Boat boat = MastheadBoat();
  auto* r = boat.mutable_rig();
  r->set_ig_m(15.8);
  r->set_p_m(16.6);
  r->set_bas_m(0.8);
  r->set_j_m(4.45);
  r->set_mast_material(orc::v1::SPAR_MATERIAL_CARBON);
  r->set_rigging_material(orc::v1::RIGGING_MATERIAL_FIBRE);
  HullInputs hull = Hull();
  hull.hbi_m = 1.1;
  hull.rm25_nm = 45000;
  hull.crew_arm_m = 1.7;
  hull.default_crew_weight_kg = 750;
  const orc::v1::RigWeights w = RigWeightsOf(boat, hull, Rules().weights());
  EXPECT_FALSE(w.masthead());  // 15.8 < 0.95 x 17.4
  const Rig682 hand = ByHand682(15.8, 16.6, 0.8, 4.45, 1.1, 45000, 1.7, 750);
  const double lb = kPound, ft = 0.3048;
  EXPECT_FALSE(hand.masthead);
  // 1e-9 relative: the same formulas, evaluated in another order.
  EXPECT_NEAR(w.yp_lb(), hand.yp, 1e-9 * hand.yp);
  EXPECT_NEAR(w.default_mast_weight_kg(), hand.dmw_lb * lb, 1e-9 * hand.dmw_lb);
  EXPECT_NEAR(w.lower_rigging_weight_kg(), hand.lrw_lb * lb, 1e-9 * hand.lrw_lb);
  EXPECT_NEAR(w.jumper_rigging_weight_kg(), hand.jrw_lb * lb, 1e-9 * hand.jrw_lb);
  EXPECT_NEAR(w.default_rigging_vcg_m(), (hand.drvcg_ft + 0.8 / ft) * ft, 1e-9);
  // 6.8.2 item 2: a carbon mast weighs DMW sqrt(70000/170000).
  EXPECT_NEAR(w.mast_weight_kg(), hand.dmw_lb * lb * std::sqrt(70000.0 / 170000),
              1e-9 * hand.dmw_lb);
  EXPECT_NEAR(w.rigging_weight_kg(), 0.2 * w.default_rigging_weight_kg(), 1e-12);
  // Measured mast weight and CG win.
  r->set_mwt_kg(95);
  r->set_mcg_m(7.8);
  const orc::v1::RigWeights m = RigWeightsOf(boat, hull, Rules().weights());
  EXPECT_TRUE(m.mast_measured());
  EXPECT_DOUBLE_EQ(m.mast_weight_kg(), 95);
  EXPECT_NEAR(m.mast_rigging_vcg_m(),
              (95 * 7.8 + m.rigging_weight_kg() * m.rigging_vcg_m()) / (95 + m.rigging_weight_kg()),
              1e-12);
}

TEST(Rs, ItemsOfTable51AndTheCap) {
  orc::v1::Boat boat;
  auto* s = boat.mutable_rig()->mutable_stays();
  s->set_backstay(orc::v1::ADJUSTMENT_ADJUSTABLE);
  s->mutable_forestay()->set_adjustment(orc::v1::ADJUSTMENT_TURNBUCKLE);
  boat.mutable_deck_gear()->set_spinnaker_retriever(orc::v1::ADJUSTMENT_ADJUSTABLE);
  auto rs = AssessRs(boat, Rules().rs());
  ASSERT_EQ(rs.items_size(), 3);
  EXPECT_NEAR(rs.percent(), 0.051 + 0.127 + 0.051, 1e-12);
  // Everything by non-manual power: the maxima add up to exactly the cap.
  const auto nmp = orc::v1::ADJUSTMENT_ADJUSTABLE_NMP;
  s->set_backstay(nmp);
  s->mutable_forestay()->set_adjustment(nmp);
  s->set_inner_forestay(nmp);
  s->set_running_backstay_pairs(1);
  s->set_running_backstays(nmp);
  s->set_checkstay_pairs(1);
  s->set_checkstays(nmp);
  s->set_mast_base(nmp);
  auto* g = boat.mutable_deck_gear();
  for (auto set :
       {&orc::v1::DeckGear::set_vang_nmp, &orc::v1::DeckGear::set_outhaul_nmp,
        &orc::v1::DeckGear::set_halyards_nmp, &orc::v1::DeckGear::set_main_cunningham_nmp,
        &orc::v1::DeckGear::set_headsail_cunningham_nmp, &orc::v1::DeckGear::set_traveller_nmp,
        &orc::v1::DeckGear::set_sheets_nmp, &orc::v1::DeckGear::set_tack_line_nmp,
        &orc::v1::DeckGear::set_headsail_track_nmp}) {
    (g->*set)(true);
  }
  g->set_spinnaker_retriever(nmp);
  rs = AssessRs(boat, Rules().rs());
  EXPECT_EQ(rs.items_size(), 16);
  EXPECT_NEAR(rs.total_percent(), 1.5, 1e-12);
  EXPECT_NEAR(rs.percent(), 1.5, 1e-12);
  // A fixed inner forestay counts 0.025 where the powered one counted 0.076.
  s->set_inner_forestay(orc::v1::ADJUSTMENT_FIXED);
  s->set_mast_base(orc::v1::ADJUSTMENT_ADJUSTABLE_NMP);
  rs = AssessRs(boat, Rules().rs());
  EXPECT_NEAR(rs.total_percent(), 1.5 - 0.076 + 0.025, 1e-12);
}

}  // namespace
}  // namespace orc::rig
