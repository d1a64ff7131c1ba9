#include "lib/hydro/adapter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/boat/boat_file.h"
#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/rules/rules.h"

namespace orc::hydro {
namespace {

orc::v1::Boat Sample(const std::string& name) {
  return boat::ReadBoat(
             std::string(ORC_SOURCE_DIR) + "/pipelines/sample-fleet/" + name + "/boat.txtpb",
             rules::DefaultRules().rules)
      .boat;
}

// What riganal records for the gyradius (values of a 10 m boat's rig).
orc::v1::RigAnalysis Rig() {
  orc::v1::RigAnalysis rig;
  rig.set_hbi_m(1.1);
  auto* w = rig.mutable_weights();
  w->set_default_mast_weight_kg(90);
  w->set_default_mast_vcg_m(6.0);
  w->set_default_rigging_weight_kg(30);
  w->set_default_rigging_vcg_m(7.5);
  w->set_mast_rigging_weight_kg(120);
  w->set_mast_rigging_vcg_m(6.375);
  rig.mutable_rated_areas()->set_main_m2(38);
  rig.mutable_rated_areas()->set_jib_m2(30);
  return rig;
}

TEST(Adapter, CruiserRacerWithStrutDrive) {
  HydroParameters p;
  ApplyBoat(Sample("cr10"), Rig(), {}, &p);
  EXPECT_EQ(p.propeller.installation, PropellerInstallation::kStrutDrive);
  EXPECT_EQ(p.propeller.type, PropellerType::kFolding);
  EXPECT_EQ(p.propeller.blades, 2);
  EXPECT_DOUBLE_EQ(p.propeller.prd_m, 0.40);
  EXPECT_DOUBLE_EQ(p.propeller.st4_m, 0.10);
  EXPECT_DOUBLE_EQ(p.propeller.st5_m, 0.45);
  EXPECT_EQ(p.material, HullMaterial::kCored);
  EXPECT_EQ(p.configuration, InducedConfiguration::kConventional);
  EXPECT_EQ(p.centreboard.ecm_m, 0);
  const GyradiusInputs& g = p.gyradius;
  EXPECT_TRUE(g.forward_accommodation);
  EXPECT_TRUE(g.cruiser_racer_division);
  EXPECT_DOUBLE_EQ(g.anchor_chain_kg, 35);
  EXPECT_DOUBLE_EQ(g.anchor_chain_x_m, 1.2);
  EXPECT_DOUBLE_EQ(g.sail_area_m2, 68);
  // Default mast and rigging together: 120 kg at (90 x 6 + 30 x 7.5) / 120.
  EXPECT_DOUBLE_EQ(g.default_mast_rigging_kg, 120);
  EXPECT_DOUBLE_EQ(g.default_mast_rigging_vcg_m, 6.375);
  EXPECT_DOUBLE_EQ(g.hbi_m, 1.1);
}

TEST(Adapter, CantingKeelWithBilgeboardsByRun) {
  HydroParameters up, down;
  ApplyBoat(Sample("ck15"), Rig(), {false, false}, &up);
  ApplyBoat(Sample("ck15"), Rig(), {true, true}, &down);
  EXPECT_EQ(up.configuration, InducedConfiguration::kCantingKeel);
  EXPECT_EQ(down.configuration, InducedConfiguration::kCantingKeelTwinDaggerboards);
  EXPECT_EQ(down.canard.span_m, 0);  // bilgeboards are not a centreline canard
  EXPECT_EQ(up.material, HullMaterial::kCarbon);
  EXPECT_TRUE(up.gyradius.carbon_rudder);
  EXPECT_TRUE(up.gyradius.light_lifelines);
  EXPECT_FALSE(up.gyradius.cruiser_racer_division);
  EXPECT_EQ(up.gyradius.spreader_sets, 3);
  EXPECT_EQ(up.gyradius.running_backstay_pairs, 1);
}

TEST(Adapter, CentreboardAndShaft) {
  HydroParameters p;
  ApplyBoat(Sample("cb11"), Rig(), {}, &p);
  EXPECT_EQ(p.propeller.installation, PropellerInstallation::kShaft);
  EXPECT_EQ(p.propeller.type, PropellerType::kSolid);
  EXPECT_EQ(p.propeller.blades, 3);
  EXPECT_NEAR(p.propeller.psa_rad, units::Radians(10), 1e-15);
  EXPECT_DOUBLE_EQ(p.centreboard.ecm_m, 1.20);
  EXPECT_DOUBLE_EQ(p.centreboard.cbmc_m, 0.65);
  EXPECT_EQ(p.material, HullMaterial::kSolid);
}

TEST(Adapter, CentrelineDaggerboardIsACanardWhenDown) {
  orc::v1::Boat boat = Sample("ck15");
  auto* b = boat.mutable_appendages()->mutable_boards(0);
  b->set_kind(orc::v1::BOARD_KIND_DAGGERBOARD);
  b->set_y_m(0);
  HydroParameters up, down;
  ApplyBoat(boat, Rig(), {false, false}, &up);
  ApplyBoat(boat, Rig(), {true, true}, &down);
  EXPECT_EQ(up.canard.span_m, 0);
  EXPECT_EQ(down.configuration, InducedConfiguration::kCantingKeelCanard);
  EXPECT_DOUBLE_EQ(down.canard.span_m, 2.60);
  EXPECT_NEAR(down.canard.angle_rad, units::Radians(10), 1e-15);
}

TEST(Adapter, MissingMaterialIsAnInputError) {
  orc::v1::Boat boat = Sample("cr10");
  boat.mutable_construction()->set_hull(orc::v1::HULL_MATERIAL_UNSPECIFIED);
  HydroParameters p;
  EXPECT_THROW(ApplyBoat(boat, Rig(), {}, &p), InputError);
}

}  // namespace
}  // namespace orc::hydro
