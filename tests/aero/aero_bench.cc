// Cost of one AeroModel::Evaluate on the sample cr10's configurations
// (tests/data/aero/cr10_rig.txtpb), over a sweep of states like a solver's:
//   ninja -C build aero_bench && build/bin/aero_bench
#include <benchmark/benchmark.h>

#include <vector>

#include "lib/aero/aero_model.h"
#include "lib/aero/rig_adapter.h"
#include "lib/core/units.h"
#include "lib/io/stage_file.h"
#include "lib/rules/rules.h"
#include "tests/support/test_data.h"

namespace {

using namespace orc;

aero::AeroModel Model(int index) {
  static const orc::v1::RigAnalysis rig =
      io::ReadStage<orc::v1::RigAnalysis>(orc::testing::FixturePath("aero/cr10_rig.txtpb"));
  const aero::HeeledSideArea side{{0, units::Radians(30)}, {9.6, 12.0}};
  return aero::AeroModel(aero::ConfigurationFromRig(rig, index, side, "cr10_rig.txtpb"),
                         rules::DefaultRules().rules);
}

// 360 states: TWA 1..179 degrees, speeds and heels that vary with it, the
// trim parameters part-way.
std::vector<aero::AeroState> States(const aero::AeroModel& model) {
  const aero::TrimLimits l = model.Limits();
  std::vector<aero::AeroState> states;
  for (int k = 0; k < 360; ++k) {
    const double twa = units::Radians(1 + (k * 7) % 179);
    states.push_back({units::KnotsToMs(6 + k % 15), twa, 2.0 + (k % 5) * 0.8,
                      units::Radians((k * 3) % 28), 0.6 + 0.4 * ((k % 7) / 6.0),
                      l.reef_min + (l.reef_max - l.reef_min) * (0.5 + 0.5 * ((k % 4) / 3.0))});
  }
  return states;
}

void BM_Evaluate(benchmark::State& bench, int index) {
  const aero::AeroModel model = Model(index);
  const std::vector<aero::AeroState> states = States(model);
  size_t i = 0;
  for (auto _ : bench) {
    benchmark::DoNotOptimize(model.Evaluate(states[i]));
    i = (i + 1) % states.size();
  }
}

void BM_Build(benchmark::State& bench) {
  for (auto _ : bench) benchmark::DoNotOptimize(Model(0));
}

BENCHMARK_CAPTURE(BM_Evaluate, main_genoa, 0);
BENCHMARK_CAPTURE(BM_Evaluate, symmetric_spinnaker, 1);
BENCHMARK(BM_Build);

}  // namespace

BENCHMARK_MAIN();
