// The aero model on riganal's analysis of the sample cr10 (main and
// roller-furling genoa, symmetric spinnaker on a pole): the
// adapter from rig.pb, and the physics over every angle of every
// configuration.
#include "lib/aero/rig_adapter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/aero/aero_model.h"
#include "lib/core/error.h"
#include "lib/core/units.h"
#include "lib/io/stage_file.h"
#include "lib/rig/spinnaker.h"
#include "tests/aero/test_configurations.h"
#include "tests/support/test_data.h"

namespace orc::aero {
namespace {

using testing::Rules;
using units::Radians;

const orc::v1::RigAnalysis& Cr10() {
  static const orc::v1::RigAnalysis rig =
      io::ReadStage<orc::v1::RigAnalysis>(orc::testing::FixturePath("aero/cr10_rig.txtpb"));
  return rig;
}

// HSA(phi) rising with heel as the leeward topsides come down (eq 5.30).
HeeledSideArea SideArea() { return {{0, Radians(30)}, {9.6, 12.0}}; }

std::vector<AeroModel> Models() {
  std::vector<AeroModel> models;
  for (int i = 0; i < Cr10().configurations_size(); ++i) {
    models.emplace_back(ConfigurationFromRig(Cr10(), i, SideArea(), "cr10_rig.txtpb"), Rules());
  }
  return models;
}

TEST(RigAdapter, ReadsEveryConfiguration) {
  const auto& rig = Cr10();
  ASSERT_EQ(rig.configurations_size(), 2);
  const AeroConfiguration up = ConfigurationFromRig(rig, 0, SideArea(), "cr10");
  ASSERT_EQ(up.sails.size(), 2u);
  EXPECT_EQ(up.sails[0].role, SailRole::kMainsail);
  // The mainsail reefs towards its boom: datum BAS, CE above it.
  EXPECT_DOUBLE_EQ(up.sails[0].datum_m, rig.bas_m());
  EXPECT_NEAR(up.sails[0].datum_m + up.sails[0].ce_height_m, rig.configurations(0).sails(0).zce_m(),
              1e-12);
  EXPECT_EQ(up.sails[1].role, SailRole::kJib);
  EXPECT_DOUBLE_EQ(up.sails[1].datum_m, 0);
  ASSERT_TRUE(up.sails[1].roller_furling.has_value());
  EXPECT_EQ(up.depowering, Depowering::kJibRed);
  EXPECT_DOUBLE_EQ(up.rig.hbi_m, rig.hbi_m());
  EXPECT_DOUBLE_EQ(up.effective_height.overlap, rig.jib().overlap());
  ASSERT_EQ(up.windage.size(), 5u);
  EXPECT_EQ(up.windage[0].kind, WindageKind::kHull);
  EXPECT_EQ(up.windage[0].side_area_by_heel_m2.size(), 2u);
  EXPECT_EQ(up.windage[1].reef_share, ReefShare::kRfm);
  EXPECT_EQ(up.windage[2].reef_share, ReefShare::kOneMinusRfm);
  const AeroConfiguration spin = ConfigurationFromRig(rig, 1, SideArea(), "cr10");
  EXPECT_EQ(spin.depowering, Depowering::kReef);
  EXPECT_NEAR(spin.min_reef, rig.spinnakers(0).min_reef(), 1e-15);
  EXPECT_TRUE(spin.sails[1].power.has_value());
  EXPECT_TRUE(spin.sails[1].shape);
}

// At full sail the plan the aero model measures is riganal's: b of eq 5.45
// and the fractionality, which rig.pb records and the model recomputes at
// every reduction from P, BAS and IG.
TEST(RigAdapter, FullSailPlanIsRiganals) {
  const AeroConstants c = CompileAeroRules(Rules().aero());
  for (int i = 0; i < Cr10().configurations_size(); ++i) {
    const AeroConfiguration config = ConfigurationFromRig(Cr10(), i, SideArea(), "cr10");
    const AeroModel model(config, Rules());
    const ReducedPlan plan = ReducePlan(config, model.Limits().reef_max, c.min_jib_overlap);
    const auto& e = Cr10().configurations(i).effective_height();
    EXPECT_NEAR(plan.b_m, e.b_m(), 1e-12) << i;
    EXPECT_NEAR(plan.fractionality, e.fractionality(), 1e-12) << i;
    EXPECT_NEAR(plan.overlap, e.overlap(), 1e-12) << i;
  }
}

TEST(RigAdapter, BadRigFileIsAnInputErrorNamingTheField) {
  orc::v1::RigAnalysis rig = Cr10();
  EXPECT_THROW(ConfigurationFromRig(rig, 2, SideArea(), "rig.pb"), InputError);
  rig.mutable_configurations(1)->mutable_sails(1)->set_area_m2(-3);
  try {
    ConfigurationFromRig(rig, 1, SideArea(), "rig.pb");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rig.pb: configurations[1].sails[1].area_m2: is -3"),
              std::string::npos)
        << e.what();
  }
  rig = Cr10();
  rig.mutable_windage()->mutable_elements(3)->set_cd_side(std::nan(""));
  try {
    ConfigurationFromRig(rig, 0, SideArea(), "rig.pb");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rig.pb: windage.elements[3].cd_side"), std::string::npos)
        << e.what();
  }
  rig = Cr10();
  rig.mutable_configurations(0)->mutable_limits()->set_depowering(orc::v1::DEPOWERING_UNSPECIFIED);
  EXPECT_THROW(ConfigurationFromRig(rig, 0, SideArea(), "rig.pb"), InputError);
  rig = Cr10();
  rig.mutable_configurations(0)->mutable_sails(0)->set_role(orc::v1::SAIL_ROLE_UNSPECIFIED);
  EXPECT_THROW(ConfigurationFromRig(rig, 0, SideArea(), "rig.pb"), InputError);
  rig = Cr10();
  rig.mutable_windage()->mutable_elements(0)->set_kind(orc::v1::WINDAGE_KIND_UNSPECIFIED);
  try {
    ConfigurationFromRig(rig, 0, SideArea(), "rig.pb");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rig.pb: windage.elements[0].kind: is 0"),
              std::string::npos)
        << e.what();
  }
}

// Every configuration, every 2 degrees of TWA, three wind speeds, three
// speeds and heels, full and reduced sail: finite forces, the heeling
// moment the sum of its parts, the resolution of eqs 5.49-5.52 (1e-12
// relative, a rotation).
TEST(RigAdapter, EveryConfigurationEveryAngleIsFiniteAndConsistent) {
  for (const AeroModel& model : Models()) {
    const TrimLimits limits = model.Limits(1);
    for (double tws : {2.0, 6.0, 12.0}) {
      for (double vs : {0.0, 2.5, 5.0}) {
        for (double heel : {0.0, 15.0, 30.0}) {
          for (int deg = 0; deg <= 180; deg += 2) {
            for (double reef : {limits.reef_max, 0.5 * (limits.reef_min + limits.reef_max)}) {
              const AeroState st{tws, Radians(deg), vs, Radians(heel), 0.8, reef};
              const AeroForces f = model.Evaluate(st);
              ASSERT_TRUE(std::isfinite(f.thrust_n) && std::isfinite(f.heeling_force_n) &&
                          std::isfinite(f.heeling_moment_nm))
                  << model.configuration().name << " " << deg;
              double thrust = f.sails.thrust_n, heel_force = f.sails.heeling_force_n,
                     moment = f.sails.heeling_moment_nm;
              for (const WindageForces& w : f.windage) {
                thrust += w.thrust_n;
                heel_force += w.heeling_force_n;
                moment += w.heeling_moment_nm;
                EXPECT_GE(w.drag_n, 0);
              }
              EXPECT_NEAR(f.thrust_n, thrust, 1e-9 * (1 + std::abs(thrust)));
              EXPECT_NEAR(f.heeling_force_n, heel_force, 1e-9 * (1 + std::abs(heel_force)));
              EXPECT_NEAR(f.heeling_moment_nm, moment, 1e-9 * (1 + std::abs(moment)));
              const SailForces& s = f.sails;
              const double q_area = 0.5 * model.constants().air_density_kgm3 * s.aws_ms * s.aws_ms *
                                    model.configuration().reference_area_m2;
              const double force = std::hypot(s.thrust_n, s.heeling_force_n);
              EXPECT_NEAR(force, q_area * std::hypot(s.cl, s.cd), 1e-12 * (1 + force));
            }
          }
        }
      }
    }
  }
}

TEST(RigAdapter, UpwindTheSailsDriveAndTheWindageHoldsBack) {
  const std::vector<AeroModel> models = Models();
  const AeroForces f =
      models[0].Evaluate({units::KnotsToMs(12), Radians(42), 3, Radians(18), 1, 2});
  EXPECT_GT(f.sails.thrust_n, 0);
  EXPECT_GT(f.sails.heeling_force_n, f.sails.thrust_n);  // close-hauled: mostly heeling
  for (const WindageForces& w : f.windage) EXPECT_LE(w.thrust_n, 0);
  EXPECT_LT(f.thrust_n, f.sails.thrust_n);
  EXPECT_GT(f.heeling_force_n, f.sails.heeling_force_n);
  // A roller-furling genoa reduced below its full overlap pays eq 5.10.
  const AeroForces reduced =
      models[0].Evaluate({units::KnotsToMs(12), Radians(42), 3, Radians(18), 1, 1.2});
  EXPECT_LT(reduced.plan.overlap, Cr10().jib().overlap());
}

TEST(RigAdapter, DownwindTheWindagePushes) {
  const std::vector<AeroModel> models = Models();
  // Dead run slower than the wind: the apparent wind is from astern.
  const AeroForces f = models[1].Evaluate({units::KnotsToMs(10), Radians(180), 2, 0, 1, 1});
  EXPECT_NEAR(f.sails.awa_rad, Radians(180), 1e-12);
  EXPECT_GT(f.sails.thrust_n, 0);
  // Drag drives; the only heeling force is the lift, CL cos(180) (the
  // mainsail's CL is -0.112 there).
  const double q_area = 0.5 * models[1].constants().air_density_kgm3 * f.sails.aws_ms *
                        f.sails.aws_ms * models[1].configuration().reference_area_m2;
  EXPECT_NEAR(f.sails.thrust_n, q_area * f.sails.cd, 1e-9 * f.sails.thrust_n);
  EXPECT_NEAR(f.sails.heeling_force_n, -q_area * f.sails.cl, 1e-9 * f.sails.thrust_n);
  for (const WindageForces& w : f.windage) EXPECT_GE(w.thrust_n, 0);
}

TEST(RigAdapter, SpinnakerAreaCarriesThePowerAndShapeFunctions) {
  const std::vector<AeroModel> models = Models();
  const AeroModel& spin = models[1];
  const Sail& s = spin.configuration().sails[1];
  // Light air, so that SHAPE acts (AWS below 6 kt).
  const AeroForces f = spin.Evaluate({units::KnotsToMs(4), Radians(150), 1, 0, 1, 1});
  const auto& r = Rules().rig().spinnaker();
  const double shape = rig::ShapeFactor(*s.power, r.shape(), f.sails.awa_rad, f.sails.aws_ms);
  const double power = rig::PowerFactor(*s.power, r.power(), f.sails.awa_rad);
  EXPECT_NEAR(f.sails.area_m2, spin.configuration().sails[0].area_m2 + s.area_m2 * shape * power,
              1e-9);
  EXPECT_LT(shape, 1);  // the large spinnaker is penalised in light air
  // In 12 kt SHAPE is gone; Power stays.
  const AeroForces g = spin.Evaluate({units::KnotsToMs(12), Radians(150), 3, 0, 1, 1});
  EXPECT_NEAR(g.sails.area_m2,
              spin.configuration().sails[0].area_m2 +
                  s.area_m2 * rig::PowerFactor(*s.power, r.power(), g.sails.awa_rad),
              1e-9);
}

TEST(RigAdapter, HeeledSideAreaFromLpp) {
  orc::v1::Lpp lpp;
  for (int deg : {0, 10, 20}) {
    auto* row = lpp.add_heel_table();
    row->mutable_plane()->set_heel_rad(Radians(deg));
    row->set_freeboard_average_m(0.96 + 0.01 * deg);
    row->set_hull_side_area_m2((0.96 + 0.01 * deg) * 10);  // fb(phi) LOA, LOA 10
  }
  const HeeledSideArea side = HeeledSideAreaFromLpp(lpp, "lpp.pb");
  ASSERT_EQ(side.heel_rad.size(), 3u);
  EXPECT_DOUBLE_EQ(side.heel_rad[2], Radians(20));
  EXPECT_DOUBLE_EQ(side.area_m2[1], 10.6);
  const AeroConfiguration c = ConfigurationFromRig(Cr10(), 0, side, "rig.pb");
  EXPECT_EQ(c.windage[0].side_area_by_heel_m2, side.area_m2);
  // A heel table out of order is refused, naming the row.
  lpp.mutable_heel_table(2)->mutable_plane()->set_heel_rad(Radians(5));
  try {
    HeeledSideAreaFromLpp(lpp, "lpp.pb");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lpp.pb: heel_table[2].plane.heel_rad"), std::string::npos)
        << e.what();
  }
}

TEST(RigAdapter, HeeledSideAreaFollowsTheTable) {
  AeroConfiguration c = ConfigurationFromRig(Cr10(), 0, SideArea(), "cr10");
  // Only the hull: its heeling force abeam is q Cd HSA(phi).
  c.windage.resize(1);
  const AeroModel model(c, Rules());
  const auto& hull = c.windage[0];
  for (double heel : {0.0, 15.0, 30.0}) {
    const AeroForces f = model.Evaluate({5, Radians(90), 0, Radians(heel), 1, 2});
    const WindageForces& w = f.windage[size_t(WindageKind::kHull)];
    const double z = hull.zce_m + hull.zce_heel_m * std::sin(Radians(heel));
    const double v = 5 * model.constants().wind.Factor(z);
    const double awa = std::atan2(v * std::cos(Radians(heel)), 0.0);
    const double vs = v * std::cos(Radians(heel));
    const double hsa = 9.6 + (12.0 - 9.6) * heel / 30;
    const double drag = 0.5 * model.constants().air_density_kgm3 * vs * vs *
                        (hull.cd_front * hull.area_front_m2 * std::abs(std::cos(awa)) +
                         hull.cd_side * hsa * std::sin(awa));
    EXPECT_NEAR(w.heeling_force_n, drag, 1e-9 * drag) << heel;
    EXPECT_NEAR(w.heeling_moment_nm, drag * z, 1e-9 * drag * z) << heel;
  }
}

}  // namespace
}  // namespace orc::aero
