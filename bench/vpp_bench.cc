// Cost of a sample boat's whole polar (RunVppSolve: every sail configuration
// and run, TWS 2-24 kt every 2 kt, the 2-degree grid, the certificate's
// angles and the VMG optima), the job of one vpp-solve process without its
// file reading and writing. One benchmark per folder of
// pipelines/sample-fleet, so that no sample boat is left out. The stages
// before it (off2hull, lpp, riganal) are computed once per boat outside the
// timing. Counters: model evaluations, SQP solves, points solved per polar.
//   ninja -C build vpp_bench && build/bin/vpp_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "lib/rules/rules.h"
#include "lib/vpp/vpp_solve.h"
#include "tests/support/sample_stages.h"

namespace {

using namespace orc;

void BM_Polar(benchmark::State& state, const std::string& name) {
  const testing::SampleStages& s = testing::SampleBoatStages(name);
  const vpp::VppSolveInputs inputs{&s.lpp, &s.rig, &s.boat, "lpp.pb", "rig.pb"};
  const v1::Rules& rules = rules::DefaultRules().rules;
  solver::PolarSummary summary;
  for (auto _ : state) {
    vpp::VppSolveResult result = vpp::RunVppSolve({}, inputs, rules);
    benchmark::DoNotOptimize(result.polar);
    summary = result.summary;
  }
  state.counters["evaluations"] = static_cast<double>(summary.evaluations);
  state.counters["sqp_runs"] = static_cast<double>(summary.sqp_runs);
  state.counters["points"] = static_cast<double>(summary.points);
  state.counters["not_converged"] = static_cast<double>(summary.not_converged);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> boats;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ORC_SOURCE_DIR) +
                                                               "/pipelines/sample-fleet")) {
    if (std::filesystem::exists(entry.path() / "boat.txtpb"))
      boats.push_back(entry.path().filename());
  }
  std::sort(boats.begin(), boats.end());
  for (const std::string& boat : boats) {
    benchmark::RegisterBenchmark(("BM_Polar/" + boat).c_str(), BM_Polar, boat)
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
