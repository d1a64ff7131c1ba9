// The aero model on riganal's analyses of the six sample boats
// (tests/data/aero/<boat>_rig.txtpb): every configuration (upwind, jib
// downwind, spinnakers on pole and centreline, headsails set flying, a
// spinnaker run as one) drives where it is meant to be sailed and de-powers
// monotonically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "lib/aero/aero_model.h"
#include "lib/aero/rig_adapter.h"
#include "lib/core/units.h"
#include "lib/io/stage_file.h"
#include "tests/aero/test_configurations.h"
#include "tests/support/test_data.h"

namespace orc::aero {
namespace {

using units::KnotsToMs;
using units::Radians;

class Fleet : public ::testing::TestWithParam<std::string> {
 protected:
  std::vector<AeroModel> Models() const {
    const auto rig = io::ReadStage<orc::v1::RigAnalysis>(
        orc::testing::FixturePath("aero/" + GetParam() + "_rig.txtpb"));
    std::vector<AeroModel> models;
    for (int i = 0; i < rig.configurations_size(); ++i) {
      models.emplace_back(ConfigurationFromRig(rig, i, {}, GetParam()), testing::Rules());
    }
    return models;
  }
};

// The true wind angle each kind of configuration is sailed at.
double SailedTwaDeg(const AeroConfiguration& c) {
  const SailRole headsail = c.sails.size() > 1 ? c.sails[1].role : SailRole::kMainsail;
  switch (headsail) {
    case SailRole::kSpinnaker: return 140;
    case SailRole::kFlyingHeadsail: return 90;
    case SailRole::kJibDownwind: return 120;
    default: return 45;
  }
}

TEST_P(Fleet, EveryConfigurationDrivesWhereItIsSailed) {
  for (const AeroModel& model : Models()) {
    const AeroConfiguration& c = model.configuration();
    const double twa = SailedTwaDeg(c);
    const AeroForces f =
        model.Evaluate({KnotsToMs(12), Radians(twa), 3, Radians(12), 1, model.Limits().reef_max});
    EXPECT_GT(f.sails.thrust_n, 0) << c.name;
    EXPECT_GT(f.thrust_n, 0) << c.name;
    EXPECT_GT(f.heeling_moment_nm, 0) << c.name;
    // The sails' centre of effort lies within the sail plan.
    EXPECT_GT(f.sails.zce_m, 0) << c.name;
    EXPECT_LT(f.sails.zce_m, c.rig.p_m + c.rig.bas_m) << c.name;
  }
}

// From full sail to the least the configuration allows, in 40 steps of its
// reduction parameter and then of flat: the sails' heeling moment never
// rises, and falls over the range. It stays level where a step acts on no
// sail (RED from 2 to 1 of a jib-scheme configuration without a jib). Flat is a de-powering control
// only with the apparent wind forward of the beam: abaft it the lift leans forward, and flattening
// trades it for the drag, which heels the more; so flat is checked reaching.
TEST_P(Fleet, DepoweringLowersTheHeelingMoment) {
  for (const AeroModel& model : Models()) {
    const AeroConfiguration& c = model.configuration();
    const TrimLimits l = model.Limits(1);
    const double twa = SailedTwaDeg(c) - 5;
    const double reef_lo = std::max(l.reef_min, 0.05);
    auto moment = [&](double flat, double reef) {
      return model.Evaluate({KnotsToMs(14), Radians(twa), 3, Radians(15), flat, reef})
          .sails.heeling_moment_nm;
    };
    double last = moment(1, l.reef_max);
    for (int k = 39; k >= 0; --k) {
      const double m = moment(1, reef_lo + (l.reef_max - reef_lo) * k / 40.0);
      EXPECT_LE(m, last * (1 + 1e-12)) << c.name << " step " << k;
      last = m;
    }
    EXPECT_LT(last, moment(1, l.reef_max)) << c.name;
    const double reaching = std::min(twa, 80.0);
    auto reach_moment = [&](double flat) {
      return model.Evaluate({KnotsToMs(14), Radians(reaching), 3, Radians(15), flat, l.reef_max})
          .sails.heeling_moment_nm;
    };
    last = reach_moment(1);
    for (int k = 39; k >= 0; --k) {
      const double m = reach_moment(l.flat_min + (l.flat_max - l.flat_min) * k / 40.0);
      EXPECT_LT(m, last) << c.name << " flat step " << k;
      last = m;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SampleBoats, Fleet,
                         ::testing::Values("cb11", "ck15", "cr10", "maxi20", "rc12", "sb8"));

}  // namespace
}  // namespace orc::aero
