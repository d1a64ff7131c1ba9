// Cost of a sample boat's whole polar (RunVppSolve: every sail configuration
// and run, TWS 2-24 kt every 2 kt, the 2-degree grid, the certificate's
// angles and the VMG optima), the job of one vpp-solve process without its
// file reading and writing. The stages before it (off2hull, lpp, riganal)
// are computed once per boat outside the timing. Counters: model
// evaluations and SQP solves per polar.
//   ninja -C build vpp_bench && build/bin/vpp_bench
#include <benchmark/benchmark.h>

#include "lib/rules/rules.h"
#include "lib/vpp/vpp_solve.h"
#include "tests/support/sample_stages.h"

namespace {

using namespace orc;

void BM_Polar(benchmark::State& state, const char* name) {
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

BENCHMARK_CAPTURE(BM_Polar, cb11, "cb11")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_Polar, ck15, "ck15")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_Polar, cr10, "cr10")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_Polar, maxi20, "maxi20")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_Polar, rc12, "rc12")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_Polar, sb8, "sb8")->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

BENCHMARK_MAIN();
