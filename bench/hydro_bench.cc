// Cost of one HydroModel::Evaluate (chapter 6) on the Sysser-1-like test
// yacht (tests/hydro/sysser_boat.h), over a sweep of states like a
// solver's, and of building the model:
//   ninja -C build hydro_bench && build/bin/hydro_bench
#include <benchmark/benchmark.h>

#include <vector>

#include "lib/core/units.h"
#include "lib/hydro/hydro_model.h"
#include "lib/rules/rules.h"
#include "tests/hydro/sysser_boat.h"

namespace {

using namespace orc;

// 400 states: speeds 1-8 m/s, heels 0-28 degrees, side force and TWA
// varying with them (no rail-under: the heel stays below 30 degrees).
std::vector<hydro::HydroState> States(double max_heel_deg) {
  std::vector<hydro::HydroState> states;
  for (int i = 0; i < 400; ++i) {
    hydro::HydroState s;
    s.speed_ms = 1 + 7.0 * (i % 20) / 19.0;
    s.heel_rad = units::Radians(max_heel_deg * (i / 20) / 19.0);
    s.side_force_n = 4000 * (i / 20) / 19.0;
    s.drive_force_n = 0.3 * s.side_force_n;
    s.tws_ms = units::KnotsToMs(6 + (i % 7) * 3);
    s.twa_rad = units::Radians(40 + (i % 9) * 15);
    s.upwind = s.twa_rad < units::Radians(90);
    states.push_back(s);
  }
  return states;
}

void Sweep(benchmark::State& state, const hydro::HydroParameters& p, double max_heel_deg,
           double cl) {
  const hydro::HydroModel model(p, rules::DefaultRules().rules);
  std::vector<hydro::HydroState> states = States(max_heel_deg);
  for (auto& s : states) s.foil_cl = cl;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.Evaluate(states[i]));
    i = (i + 1) % states.size();
  }
}

void BM_Evaluate(benchmark::State& state) { Sweep(state, hydro::testing::SysserLike(), 28, 0); }
BENCHMARK(BM_Evaluate);

// Above 30 degrees the rail-under drag evaluates the upright residuary
// resistance too.
void BM_EvaluateRailUnder(benchmark::State& state) {
  Sweep(state, hydro::testing::SysserLike(), 40, 0);
}
BENCHMARK(BM_EvaluateRailUnder);

// A yacht with a foil: foil loads, and conditions blended over heel and
// buoyancy.
void BM_EvaluateFoiling(benchmark::State& state) {
  Sweep(state, hydro::testing::SysserLikeWithFoil(), 28, 0.3);
}
BENCHMARK(BM_EvaluateFoiling);

void BM_Build(benchmark::State& state) {
  const hydro::HydroParameters p = hydro::testing::SysserLike();
  for (auto _ : state) benchmark::DoNotOptimize(hydro::HydroModel(p, rules::DefaultRules().rules));
}
BENCHMARK(BM_Build)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
